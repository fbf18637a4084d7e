# Test scenario: the LEOP spacecraft after the dual-spin turn and deployment (mass set `deployed`)
# at 116 deg E: MWA1 at 5000 rpm along the orbit normal, the body 10 deg from nadir in pitch and
# turning about the orbit normal 0.05 deg/s faster than the orbit: the start of the Earth
# acquisition (tests/aocs/test_aocs_acq.c).
name: acq_geo
description: Deployed, wheel at 5000 rpm, scanning in pitch at 0.05 deg/s, June 2027
spacecraft: artss-geo
epoch: 2027-06-11T09:00:00Z
ut1_utc: 0.0
seed: 7
speed: max
autostart: false
initial:
  fdm:
    orbit: geo
    lon_deg: 116.0
    attitude: nadir
    rpy_deg: [0.0, 10.0, 0.0]
    spin_axis: [0.0, -1.0, 0.0]
    spin_rpm: 0.0090293         # orbit rate 0.0006963 rpm plus 0.05 deg/s (0.0083330 rpm)
    wheel_rpm: [5000.0, 0.0]
    mass_set: deployed
    akm_propellant_kg: 0.0
  eps:
    soc: 1.0
    stowed: false

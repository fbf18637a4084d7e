# The last phase of the launch and early orbit phase (docs/leop.md), for rehearsing the Earth
# acquisition on its own: the artss-geo spacecraft after the dual-spin turn and the solar array
# deployment (mass set `deployed`) in a near-synchronous orbit at 116 deg E, MWA1 at 5218 rpm
# along the orbit normal, the body 60 deg from nadir in pitch and turning about the orbit normal
# 0.05 deg/s faster than the orbit (the scan the nominal procedure sets by the wheel), ACE in
# normal mode with the Earth not yet in view.
name: leop_acquisition
description: LEOP after deployment, before the Earth acquisition, 116 deg E, June 2027
spacecraft: artss-geo
epoch: 2027-06-11T21:00:00Z
ut1_utc: 0.0
seed: 21
speed: max
autostart: false
network:
  control: 127.0.0.1:5100
  tm: 127.0.0.1:5101
  tc: 127.0.0.1:5102
  console: 127.0.0.1:8080
initial:
  fdm:
    orbit: geo
    lon_deg: 116.0
    attitude: nadir
    rpy_deg: [0.0, 60.0, 0.0]
    spin_axis: [0.0, -1.0, 0.0]
    spin_rpm: 0.0090293         # orbit rate 0.0006963 rpm plus 0.05 deg/s (0.0083330 rpm)
    wheel_rpm: [5218.0, 0.0]
    mass_set: deployed
    akm_propellant_kg: 0.0
  eps:
    soc: 1.0
    stowed: false
    sada_hold: true

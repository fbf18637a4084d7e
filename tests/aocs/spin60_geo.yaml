# Test scenario: the LEOP spacecraft after AKM burn-out (mass set `burnout`, case separated) in a
# near-synchronous orbit at 116 deg E, spinning at 60 rpm about its pitch axis, spin axis to the
# north: the start of the despin (tests/aocs/test_aocs_spinctl.c).
name: spin60_geo
description: After burn-out, 60 rpm about pitch, June 2027
spacecraft: artss-geo
epoch: 2027-06-11T09:00:00Z
ut1_utc: 0.0
seed: 5
speed: max
autostart: false
initial:
  fdm:
    orbit: geo
    lon_deg: 116.0
    attitude: spin_radec
    spin_axis: [0.0, 1.0, 0.0]
    spin_radec_deg: [0.0, 89.0]
    spin_rpm: 60.0
    wheel_rpm: [0.0, 0.0]
    mass_set: burnout
    akm_propellant_kg: 0.0
  eps:
    soc: 1.0
    stowed: true

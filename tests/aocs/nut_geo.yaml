# Test scenario: on station at 116 deg E (the default scenario's state) with a nutation: 0.005
# deg/s of roll rate added at the start, about 0.14 deg of nutation at the momentum-bias
# nutation frequency (tests/aocs/test_aocs_nutation.c).
name: nut_geo
description: On station with 0.14 deg of nutation at the start, March 2027
spacecraft: artss-geo
epoch: 2027-03-15T00:00:00Z
ut1_utc: 0.0
seed: 3
speed: max
autostart: false
initial:
  fdm:
    orbit: geo
    lon_deg: 116.0
    attitude: nadir
    rpy_deg: [0.0, 0.0, 0.0]
    w_body_dps: [0.005, 0.0, 0.0]
    wheel_rpm: [5000.0, 0.0]
  eps:
    soc: 1.0
    stowed: false
    sada_hold: false

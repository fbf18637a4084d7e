# Test scenario: the default spacecraft spinning at 5 rpm about its pitch axis on station (the
# paper's post-AKM spin before the dual-spin turn), for the spin-phase sensors SSA and HSA.
name: spin5
description: 5 rpm about pitch at 116 E, March 2027
spacecraft: artss-geo
epoch: 2027-03-15T06:00:00Z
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
    spin_rpm: 5.0
    spin_axis: [0.0, 1.0, 0.0]
    wheel_rpm: [0.0, 0.0]

# Test scenario: the LEOP spacecraft (data/scenarios/leop.yaml) 1.4 deg of true anomaly before
# its first apogee, so that the AKM tests reach an apogee pass within minutes.
name: gto_apogee
description: GTO just before the first apogee, AKM loaded, 50 rpm about pitch
spacecraft: artss-geo
epoch: 2027-06-10T21:30:00Z
ut1_utc: 0.0
seed: 12
speed: max
autostart: false
initial:
  fdm:
    orbit: kepler
    sma_km: 24371.137
    ecc: 0.730085
    inc_deg: 7.0
    raan_deg: 300.0
    aop_deg: 178.0
    ta_deg: 178.6
    attitude: spin_radec
    spin_axis: [0.0, 1.0, 0.0]
    spin_radec_deg: [27.705, -7.578]
    spin_rpm: 50.0
    wheel_rpm: [0.0, 0.0]
    mass_set: transfer
    akm_propellant_kg: 1075.0
  eps:
    soc: 1.0
    stowed: true

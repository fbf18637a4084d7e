# Launcher under-performance (docs/leop.md, procedures/leop/contingency_low_apogee.evt): the
# LEOP scenario (data/scenarios/leop.yaml) with the transfer orbit's apogee 1786 km low
# (200 x 34000 km, the same perigee, inclination and attitude): the AKM burn at apogee then
# leaves a sub-synchronous orbit drifting east.
name: leop_low_apogee
description: GTO with the launcher 1786 km short in apogee (200 x 34000 km), June 2027
spacecraft: artss-geo
epoch: 2027-06-10T21:30:00Z
ut1_utc: 0.0
seed: 12
speed: max
autostart: false
network:
  control: 127.0.0.1:5100
  tm: 127.0.0.1:5101
  tc: 127.0.0.1:5102
  console: 127.0.0.1:8080
initial:
  fdm:
    orbit: kepler             # true equator and equinox of date
    sma_km: 23478.137         # perigee 200 km, apogee 34000 km altitude
    ecc: 0.719818
    inc_deg: 7.0
    raan_deg: 300.0
    aop_deg: 178.0
    ta_deg: 10.0              # just after injection
    attitude: spin_radec      # spin axis (body pitch) 0.4 deg north of the AKM firing attitude
    spin_axis: [0.0, 1.0, 0.0] # RA 27.705, Dec -7.578 (GCRS): the direction of the velocity
    spin_radec_deg: [27.705, -7.178] # change from the apogee velocity to a circular equatorial
                              # one (28.047, -7.443 of date)
    spin_rpm: 50.0
    wheel_rpm: [0.0, 0.0]
    mass_set: transfer
    akm_propellant_kg: 1075.0     # off-loaded for this mission (full: 1091 kg)
  eps:
    soc: 1.0
    stowed: true
    sada_hold: true

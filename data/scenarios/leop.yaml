# Launch and early orbit phase (docs/leop.md): the artss-geo spacecraft just separated from an
# Ariane-class launcher in a standard geostationary transfer orbit from Kourou (200 x 35786 km,
# 7 deg, perigee argument 178 deg so that apogee falls at the equator), spinning at 50 rpm about
# its pitch axis (the major axis while stowed), arrays stowed, AKM loaded, the spin axis 0.4 deg
# north of the AKM firing attitude (the launcher's pointing error, which the nominal procedure
# trims by precession). Target slot: 116 deg E (procedures/leop/nominal.evt flies the drift to it
# and ends in its box).
name: leop
description: GTO injection to near-synchronous orbit, target slot 116 deg E, June 2027
spacecraft: artss-geo
# The injection time is chosen so that the second apogee, where the AKM fires, falls 2 deg east
# of the slot: the drift to 116 deg E then takes about two days (docs/leop.md, "Station
# acquisition"); at 21:30 UTC it fell at 201 deg E, 85 deg away.
epoch: 2027-06-11T03:02:40Z
ut1_utc: 0.0
seed: 12
speed: max
autostart: false
network:
  control: 127.0.0.1:5100
  tm: 127.0.0.1:5101
  tc: 127.0.0.1:5102
  console: 127.0.0.1:8080
# The box procedures/leop/nominal.evt ends in (its step 15): the console's station-keeping view
# and its LEOP phase bar judge station acquisition against it.
station:
  lon_deg: 116.0
  half_width_deg: 0.1         # +- this in longitude and latitude
  inc_max_deg: 0.25           # the AKM's 0.19 deg is left to N/S stationkeeping (docs/leop.md)
  ecc_max: 0.0005
initial:
  fdm:
    orbit: kepler             # true equator and equinox of date
    sma_km: 24371.137         # perigee 200 km, apogee 35786 km altitude
    ecc: 0.730085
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

# The equinox scenario: the default spacecraft on station on the day of the March 2027 equinox, when
# the eclipse is longest. Used by the power and thermal system tests.
name: shed_eclipse
description: On station at 116 deg E, the March 2027 equinox (longest eclipse, about 72 min)
spacecraft: artss-geo
epoch: 2027-03-20T15:40:00Z
ut1_utc: 0.0          # UT1-UTC [s]
seed: 1               # seeds every model's noise generator: same seed, same telemetry
speed: max
autostart: false
network:
  control: 127.0.0.1:5100
  tm: 127.0.0.1:5101
  tc: 127.0.0.1:5102
  console: 127.0.0.1:8080
initial:
  fdm:
    orbit: geo                # geo (lon_deg), kepler (sma_km ecc inc_deg raan_deg aop_deg ta_deg),
    lon_deg: 116.0            # or state (r_gcrs_km, v_gcrs_kms)
    attitude: nadir           # nadir (rpy_deg offsets) or quaternion (q_gcrs2body)
    rpy_deg: [0.0, 0.0, 0.0]
    wheel_rpm: [5000.0, 0.0]
  eps:
    soc: 0.35                 # low: the eclipse 8 minutes away takes it down the knee
    stowed: false             # solar array deployed (on station)
    sada_hold: false          # solar array drive tracking the Sun
  payload:
    operational: true         # RX1 and all four TWTAs on at the top gain step
    link:                     # serial link to the transponder's M&C port (docs/transponder-link.md)
      enabled: false          # true: payload telemetry from the hardware (or artss-xpdsim)
      device: /dev/ttyUSB0    # artss --xpd-device PATH overrides this and enables the link
      baud: 9600
      parity: none            # none | even | odd
      stop_bits: 1

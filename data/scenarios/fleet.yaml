# A fleet: four spacecraft co-located in the 116 deg E slot, kept apart by their eccentricity and
# inclination vectors (docs/fleet.md), and four more across the geostationary arc. One clock for
# all; each spacecraft has its own seed and its own TTC ports.
name: fleet
description: Four spacecraft co-located at 116 deg E (e/i-vector separation) and four across the arc
spacecraft: artss-geo
epoch: 2027-03-15T00:00:00Z
ut1_utc: 0.0
seed: 1
speed: "1"
autostart: true
network:
  control: 127.0.0.1:5100
  tm: 127.0.0.1:5101          # the first spacecraft's link (as for one spacecraft alone)
  tc: 127.0.0.1:5102
  console: 127.0.0.1:8080
initial:                      # what every member starts from unless it gives its own section
  eps:
    soc: 1.0
    stowed: false
    sada_hold: false
  payload:
    operational: true
    link:
      enabled: false
      device: /dev/ttyUSB0
      baud: 9600
      parity: none
      stop_bits: 1
  fdm:
    orbit: geo
    lon_deg: 116.0
    attitude: nadir
    rpy_deg: [0.0, 0.0, 0.0]
    wheel_rpm: [5000.0, 0.0]
# The station-keeping box of every member unless it gives its own (the console's station-keeping
# view judges each spacecraft against its box): the co-located four share the 116 deg E slot.
station:
  lon_deg: 116.0
  half_width_deg: 0.05        # +- this in longitude and latitude
  inc_max_deg: 0.05
  ecc_max: 0.0005
# Co-location: a = 42164.17 km, e = 2e-4 (a*e = 8.4 km) and i = 0.02 deg (14.7 km), the e- and
# i-vectors parallel and turned by 90 deg from one spacecraft to the next. Elements are true of
# date; raan + aop + ta = 116 + 172.374 deg (Greenwich sidereal time at the epoch) puts each in the
# slot, to within the 2e (0.023 deg) between true and mean anomaly.
fleet:
  - name: C1
    seed: 1
    initial:
      fdm:
        orbit: kepler
        sma_km: 42164.17
        ecc: 0.0002
        inc_deg: 0.02
        raan_deg: 0.0
        aop_deg: 0.0
        ta_deg: 288.374
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]
  - name: C2
    seed: 2
    tm: 127.0.0.1:5111
    tc: 127.0.0.1:5112
    initial:
      fdm:
        orbit: kepler
        sma_km: 42164.17
        ecc: 0.0002
        inc_deg: 0.02
        raan_deg: 90.0
        aop_deg: 0.0
        ta_deg: 198.374
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]
  - name: C3
    seed: 3
    tm: 127.0.0.1:5121
    tc: 127.0.0.1:5122
    initial:
      fdm:
        orbit: kepler
        sma_km: 42164.17
        ecc: 0.0002
        inc_deg: 0.02
        raan_deg: 180.0
        aop_deg: 0.0
        ta_deg: 108.374
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]
  - name: C4
    seed: 4
    tm: 127.0.0.1:5131
    tc: 127.0.0.1:5132
    initial:
      fdm:
        orbit: kepler
        sma_km: 42164.17
        ecc: 0.0002
        inc_deg: 0.02
        raan_deg: 270.0
        aop_deg: 0.0
        ta_deg: 18.374
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]
  - name: A1
    seed: 11
    tm: 127.0.0.1:5141
    tc: 127.0.0.1:5142
    station: {lon_deg: 10.0, half_width_deg: 0.05, inc_max_deg: 0.05, ecc_max: 0.0005}
    initial:
      fdm:
        orbit: geo
        lon_deg: 10.0
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]
  - name: A2
    seed: 12
    tm: 127.0.0.1:5151
    tc: 127.0.0.1:5152
    station: {lon_deg: 75.0, half_width_deg: 0.05, inc_max_deg: 0.05, ecc_max: 0.0005}
    initial:
      fdm:
        orbit: geo
        lon_deg: 75.0
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]
  - name: A3
    seed: 13
    tm: 127.0.0.1:5161
    tc: 127.0.0.1:5162
    station: {lon_deg: 160.0, half_width_deg: 0.05, inc_max_deg: 0.05, ecc_max: 0.0005}
    initial:
      fdm:
        orbit: geo
        lon_deg: 160.0
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]
  - name: A4
    seed: 14
    tm: 127.0.0.1:5171
    tc: 127.0.0.1:5172
    station: {lon_deg: -30.0, half_width_deg: 0.05, inc_max_deg: 0.05, ecc_max: 0.0005}
    initial:
      fdm:
        orbit: geo
        lon_deg: -30.0
        attitude: nadir
        rpy_deg: [0.0, 0.0, 0.0]
        wheel_rpm: [5000.0, 0.0]

# Test database for the XTCE export: one parameter of every encoding, calibration and limit kind,
# prime, every-N and listed commutation, a field that starts mid-word.
spacecraft: xtce-test
parameters:
  - name: COUNT
    source: T.COUNT
    word: 6
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: ANGLE
    description: "A signed angle with <, > and & in its description"
    source: T.ANGLE
    word: 8
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.0054931640625]}
    limits: {soft: [-1, 1], hard: [-5, 5]}
  - name: QUAD
    source: T.QUAD
    word: 10
    bits: 8
    type: unsigned
    calibration: {poly: [10, 0.5, 0.001]}
    limits: {hard: [12, 200]}
  - name: THERM
    source: T.THERM
    word: 11
    bits: 8
    type: unsigned
    unit: degC
    commutation: {every: 5, start: 2}
    calibration: {table: [{raw: 0, eng: 100}, {raw: 100, eng: 50}, {raw: 255, eng: -10}]}
    limits: {soft: [0, 60]}
  - name: SWITCH
    source: T.SWITCH
    word: 12
    bit: 3
    bits: 2
    type: unsigned
    commutation: {frames: [0, 24]}
    calibration: {states: [{raw: 0, state: OFF}, {raw: 1, state: ON}]}
  - name: RANGE
    source: T.RANGE
    word: 16
    bits: 32
    type: float32
    unit: km
    calibration: {poly: [0, 0.001]}

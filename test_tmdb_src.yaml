spacecraft: t
parameters:
  - name: A
    source: X.A
    word: 6
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: B
    source: X.NOPE
    word: 9
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}

spacecraft: t
parameters:
  - name: A
    source: X.A
    word: 6
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
    commutation: {every: 5, start: 7}

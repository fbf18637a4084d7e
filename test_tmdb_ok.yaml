spacecraft: t
parameters:
  - name: A
    source: X.A
    word: 6
    bits: 8
    type: unsigned
    commutation: {every: 2, start: 0}
    calibration: {poly: [0, 1]}
  - name: B
    source: X.B
    word: 6
    bits: 8
    type: unsigned
    commutation: {frames: [1, 3, 5]}
    calibration: {poly: [0, 1]}

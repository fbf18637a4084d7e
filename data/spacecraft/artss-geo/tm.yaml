# ARTSS-GEO telemetry database (docs/tmtc.md describes every field).
#
# Minor frame: 256 words of 8 bits every 2 s; 25 minor frames (IDs 0-24) make the 50 s major frame.
# Words 0-2 sync (0xFA 0xF3 0x20), word 3 minor frame ID, words 4-5 frame counter (big-endian).
# Parameters start at word 6. Positions: `word` (first word), `bit` (first bit, 0 = MSB, default
# 0), `bits` (1-32, may span words, big-endian). `commutation` absent = prime (every minor frame);
# `{every: N, start: S}` = frames S, S+N, ...; `{frames: [..]}` = an explicit list.
# Calibration (raw -> engineering): `poly` [c0, c1, ...] (eng = c0 + c1 raw + ...), `table` of
# {raw, eng} points (linear interpolation), or `states` for status words. Limits apply to the
# engineering value: soft [low, high] inside hard [low, high].
#
# The parameter number used by TM_DWELL_ON is the position in this list, from 0 (artss-tmdump
# --list prints them). Append new parameters at the end to keep the numbers stable.
#
# Word map (prime): 6-21 TC/TM verification, 22-46 attitude, rates, wheels, quaternion,
# illumination; 47 spare. Words 48-71 are shared by the subcommutated orbit, environment and
# simulator points (below). Words 72-255 are free for AOCS, EPS, thermal and payload points.
spacecraft: artss-geo
parameters:
  # --- telecommand verification (TC.* and TM.* entries written by the TM/TC handling) -------
  - name: TC_ACC_COUNT
    description: Telecommands accepted since start or TC_CNT_RESET
    source: TC.ACC_COUNT
    word: 6
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: TC_REJ_COUNT
    description: Telecommands rejected since start or TC_CNT_RESET
    source: TC.REJ_COUNT
    word: 8
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
    limits: {soft: [-0.5, 0.5]}
  - name: TC_LAST_OPCODE
    description: Opcode of the last intact telecommand packet
    source: TC.LAST_OPCODE
    word: 10
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: TC_LAST_DATA
    description: Data word of the last intact telecommand packet
    source: TC.LAST_DATA
    word: 12
    bits: 32
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: TC_LAST_REJECT
    description: Reason of the last telecommand rejection
    source: TC.LAST_REJECT
    word: 16
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NONE}
        - {raw: 1, state: SHORT}
        - {raw: 2, state: LENGTH}
        - {raw: 3, state: LONG}
        - {raw: 4, state: CRC}
        - {raw: 5, state: VERSION}
        - {raw: 6, state: APID}
        - {raw: 7, state: SECHDR}
        - {raw: 8, state: OPCODE}
        - {raw: 9, state: DATA}
        - {raw: 10, state: NOT_ARMED}
        - {raw: 11, state: ARM_EXPIRED}
        - {raw: 12, state: SIM_STATE}
  - name: TC_ARMED
    description: Opcode of the critical command currently armed (0 none)
    source: TC.ARMED
    word: 17
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: TM_MODE
    description: Telemetry mode
    source: TM.MODE
    word: 19
    bit: 0
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NORMAL}
        - {raw: 1, state: DWELL}
  - name: TM_DWELL_PARAM
    description: First parameter of the dwell selection (65535 none)
    source: TM.DWELL_PARAM
    word: 20
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  # --- attitude and body rates -------------------------------------------------------------
  # Angles: signed 16 bits over +-180 deg (0.0055 deg per count).
  - name: FDM_ROLL
    description: Roll angle, orbit reference frame
    source: FDM.ROLL
    word: 22
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.0054931640625]}
    limits: {soft: [-0.1, 0.1], hard: [-0.5, 0.5]}
  - name: FDM_PITCH
    description: Pitch angle, orbit reference frame
    source: FDM.PITCH
    word: 24
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.0054931640625]}
    limits: {soft: [-0.1, 0.1], hard: [-0.5, 0.5]}
  - name: FDM_YAW
    description: Yaw angle, orbit reference frame
    source: FDM.YAW
    word: 26
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.0054931640625]}
    limits: {soft: [-0.5, 0.5], hard: [-2, 2]}
  # Rates: signed 16 bits over +-2 deg/s (6.1e-5 deg/s per count).
  - name: FDM_W_B_X
    description: Body rate about X
    source: FDM.W_B_X
    word: 28
    bits: 16
    type: signed
    unit: deg/s
    calibration: {poly: [0, 6.103515625e-05]}
    limits: {soft: [-0.1, 0.1], hard: [-1, 1]}
  - name: FDM_W_B_Y
    description: Body rate about Y
    source: FDM.W_B_Y
    word: 30
    bits: 16
    type: signed
    unit: deg/s
    calibration: {poly: [0, 6.103515625e-05]}
    limits: {soft: [-0.1, 0.1], hard: [-1, 1]}
  - name: FDM_W_B_Z
    description: Body rate about Z
    source: FDM.W_B_Z
    word: 32
    bits: 16
    type: signed
    unit: deg/s
    calibration: {poly: [0, 6.103515625e-05]}
    limits: {soft: [-0.1, 0.1], hard: [-1, 1]}
  # --- momentum wheels: signed 16 bits, 0.25 rpm per count (+-8192 rpm) -------------------
  - name: FDM_MWA1_SPEED
    description: Momentum wheel 1 speed
    source: FDM.MWA1_SPEED
    word: 34
    bits: 16
    type: signed
    unit: rpm
    calibration: {poly: [0, 0.25]}
    limits: {hard: [-7500, 7500]}
  - name: FDM_MWA2_SPEED
    description: Momentum wheel 2 speed
    source: FDM.MWA2_SPEED
    word: 36
    bits: 16
    type: signed
    unit: rpm
    calibration: {poly: [0, 0.25]}
    limits: {hard: [-7500, 7500]}
  # --- attitude quaternion, signed 16 bits, 1/32768 per count -----------------------------
  - name: FDM_Q0
    source: FDM.Q0
    description: Attitude quaternion, scalar part
    word: 38
    bits: 16
    type: signed
    calibration: {poly: [0, 3.0517578125e-05]}
  - name: FDM_Q1
    source: FDM.Q1
    description: Attitude quaternion, x
    word: 40
    bits: 16
    type: signed
    calibration: {poly: [0, 3.0517578125e-05]}
  - name: FDM_Q2
    source: FDM.Q2
    description: Attitude quaternion, y
    word: 42
    bits: 16
    type: signed
    calibration: {poly: [0, 3.0517578125e-05]}
  - name: FDM_Q3
    source: FDM.Q3
    description: Attitude quaternion, z
    word: 44
    bits: 16
    type: signed
    calibration: {poly: [0, 3.0517578125e-05]}
  # --- illumination fraction, 8 bits over 0-1 ------------------------------------------------
  - name: FDM_ILLUM
    description: Fraction of the solar disc visible (0 umbra, 1 full Sun)
    source: FDM.ILLUM
    word: 46
    bits: 8
    type: unsigned
    calibration: {poly: [0, 0.00392156862745098]}
  # --- orbit state, IEEE float32, minor frames 0, 5, 10, 15, 20, words 48-71 ----------------
  - name: FDM_R_ECI_X
    description: Position, ECI X
    source: FDM.R_ECI_X
    word: 48
    bits: 32
    type: float32
    unit: km
    commutation: {every: 5, start: 0}
    calibration: {poly: [0, 1]}
  - name: FDM_R_ECI_Y
    description: Position, ECI Y
    source: FDM.R_ECI_Y
    word: 52
    bits: 32
    type: float32
    unit: km
    commutation: {every: 5, start: 0}
    calibration: {poly: [0, 1]}
  - name: FDM_R_ECI_Z
    description: Position, ECI Z
    source: FDM.R_ECI_Z
    word: 56
    bits: 32
    type: float32
    unit: km
    commutation: {every: 5, start: 0}
    calibration: {poly: [0, 1]}
  - name: FDM_V_ECI_X
    description: Velocity, ECI X
    source: FDM.V_ECI_X
    word: 60
    bits: 32
    type: float32
    unit: km/s
    commutation: {every: 5, start: 0}
    calibration: {poly: [0, 1]}
  - name: FDM_V_ECI_Y
    description: Velocity, ECI Y
    source: FDM.V_ECI_Y
    word: 64
    bits: 32
    type: float32
    unit: km/s
    commutation: {every: 5, start: 0}
    calibration: {poly: [0, 1]}
  - name: FDM_V_ECI_Z
    description: Velocity, ECI Z
    source: FDM.V_ECI_Z
    word: 68
    bits: 32
    type: float32
    unit: km/s
    commutation: {every: 5, start: 0}
    calibration: {poly: [0, 1]}
  # --- orbital elements and sub-satellite point, minor frames 1, 6, 11, 16, 21 -------------
  - name: FDM_SMA
    description: Semi-major axis
    source: FDM.SMA
    word: 48
    bits: 32
    type: float32
    unit: km
    commutation: {every: 5, start: 1}
    calibration: {poly: [0, 1]}
    limits: {soft: [42150, 42180], hard: [42000, 42330]}
  - name: FDM_ECC
    description: Eccentricity (1e-6 per count)
    source: FDM.ECC
    word: 52
    bits: 16
    type: unsigned
    commutation: {every: 5, start: 1}
    calibration: {poly: [0, 1.0e-6]}
    limits: {soft: [-1, 0.001], hard: [-1, 0.01]}
  - name: FDM_INC
    description: Inclination (0.001 deg per count)
    source: FDM.INC
    word: 54
    bits: 16
    type: unsigned
    unit: deg
    commutation: {every: 5, start: 1}
    calibration: {poly: [0, 0.001]}
    limits: {soft: [-1, 0.1], hard: [-1, 1]}
  - name: FDM_LON
    description: Sub-satellite longitude (east positive)
    source: FDM.LON
    word: 56
    bits: 16
    type: signed
    unit: deg
    commutation: {every: 5, start: 1}
    calibration: {poly: [0, 0.0054931640625]}
  - name: FDM_LAT
    description: Sub-satellite latitude
    source: FDM.LAT
    word: 58
    bits: 16
    type: signed
    unit: deg
    commutation: {every: 5, start: 1}
    calibration: {poly: [0, 0.00274658203125]}
    limits: {soft: [-0.1, 0.1], hard: [-1, 1]}
  # --- environment in body axes, minor frames 2, 7, 12, 17, 22 -----------------------------
  - name: FDM_SUN_B_X
    description: Sun direction, body X (unit vector)
    source: FDM.SUN_B_X
    word: 50
    bits: 16
    type: signed
    commutation: {every: 5, start: 2}
    calibration: {poly: [0, 3.0517578125e-05]}
  - name: FDM_SUN_B_Y
    description: Sun direction, body Y (unit vector)
    source: FDM.SUN_B_Y
    word: 52
    bits: 16
    type: signed
    commutation: {every: 5, start: 2}
    calibration: {poly: [0, 3.0517578125e-05]}
  - name: FDM_SUN_B_Z
    description: Sun direction, body Z (unit vector)
    source: FDM.SUN_B_Z
    word: 54
    bits: 16
    type: signed
    commutation: {every: 5, start: 2}
    calibration: {poly: [0, 3.0517578125e-05]}
  # Magnetic field: signed 16 bits, 0.02 nT per count (+-655 nT; about 100 nT at GEO).
  - name: FDM_MAG_B_X
    description: Geomagnetic field, body X
    source: FDM.MAG_B_X
    word: 56
    bits: 16
    type: signed
    unit: nT
    commutation: {every: 5, start: 2}
    calibration: {poly: [0, 0.02]}
  - name: FDM_MAG_B_Y
    description: Geomagnetic field, body Y
    source: FDM.MAG_B_Y
    word: 58
    bits: 16
    type: signed
    unit: nT
    commutation: {every: 5, start: 2}
    calibration: {poly: [0, 0.02]}
  - name: FDM_MAG_B_Z
    description: Geomagnetic field, body Z
    source: FDM.MAG_B_Z
    word: 60
    bits: 16
    type: signed
    unit: nT
    commutation: {every: 5, start: 2}
    calibration: {poly: [0, 0.02]}
  # --- slow points ------------------------------------------------------------------------
  - name: FDM_H_TOTAL
    description: Total angular momentum magnitude (0.01 N m s per count)
    source: FDM.H_TOTAL
    word: 48
    bits: 16
    type: unsigned
    unit: N m s
    commutation: {every: 5, start: 3}
    calibration: {poly: [0, 0.01]}
  - name: FDM_MASS
    description: Spacecraft mass (0.1 kg per count)
    source: FDM.MASS
    word: 50
    bits: 16
    type: unsigned
    unit: kg
    commutation: {frames: [3, 13]}
    calibration: {poly: [0, 0.1]}
  # float32 keeps 24 bits: SIM_TIME resolves 1 s up to 194 days, 0.25 s up to 48 days.
  - name: SIM_TIME
    description: Simulation time since the scenario epoch
    source: SIM.TIME
    word: 48
    bits: 32
    type: float32
    unit: s
    commutation: {every: 5, start: 4}
    calibration: {poly: [0, 1]}
  # --- AOCS (docs/models/aocs.md): words 72-95 -------------------------------------------
  - name: ESA_ROLL
    description: "ESA roll error (0.001 deg per count)"
    source: ESA.ROLL
    word: 72
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: ESA_PITCH
    description: "ESA pitch error (0.001 deg per count)"
    source: ESA.PITCH
    word: 74
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: ESA_VALID
    description: "ESA output valid (Earth present, no Sun or Moon intrusion)"
    source: ESA.VALID
    word: 76
    bit: 0
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: ESA_SUN_INTR
    description: "ESA Sun intrusion"
    source: ESA.SUN_INTRUSION
    word: 76
    bit: 1
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: RMA_ROLL_ON
    description: "Roll RMA power"
    source: RMA.ROLL_ON
    word: 76
    bit: 2
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: RMA_YAW_ON
    description: "Yaw RMA power"
    source: RMA.YAW_ON
    word: 76
    bit: 3
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: CPS_ECA_ODD
    description: "EHT odd pair (13/15) enabled"
    source: CPS.ECA_ODD
    word: 76
    bit: 4
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: CPS_ECA_EVEN
    description: "EHT even pair (14/16) enabled"
    source: CPS.ECA_EVEN
    word: 76
    bit: 5
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: RYT_ON
    description: "Roll/yaw torquer power"
    source: RYT.ON
    word: 76
    bit: 6
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: MWA1_ON
    description: "MWA1 power"
    source: MWA.MWA1_ON
    word: 76
    bit: 7
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: ACE_MODE
    description: "ACE mode: 0 normal, 1 stationkeeping N/S, 2 stationkeeping E/W"
    source: ACE.MODE
    word: 77
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: ACE_CAL_STATE
    description: "RMA calibration: 0 idle, 1 running, 2 done"
    source: ACE.CAL_STATE
    word: 78
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: ACE_WHEEL_DEMAND
    description: "ACE wheel speed demand (0.1 rpm per count)"
    source: ACE.WHEEL_DEMAND
    word: 79
    bits: 16
    type: unsigned
    unit: rpm
    calibration: {poly: [0, 0.1]}
  - name: RYT_POLARITY
    description: "Roll/yaw torquer polarity (-1, 0, +1)"
    source: RYT.POLARITY
    word: 81
    bits: 8
    type: signed
    calibration: {poly: [0, 1]}
  - name: CPS_REA_MASK
    description: "REAs firing (bit n-1 = REA n)"
    source: CPS.REA_MASK
    word: 82
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: CPS_EHT_MASK
    description: "EHTs firing (bit 0 = EHT 13 .. bit 3 = EHT 16)"
    source: CPS.EHT_MASK
    word: 84
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: CPS_TIMER
    description: "Eleven-second timer remaining (0.1 s per count)"
    source: CPS.TIMER
    word: 85
    bits: 8
    type: unsigned
    unit: s
    calibration: {poly: [0, 0.1]}
  - name: MWA1_CURRENT
    description: "MWA1 motor current (0.001 A per count)"
    source: MWA.MWA1_CURRENT
    word: 86
    bits: 16
    type: signed
    unit: A
    calibration: {poly: [0, 0.001]}
  - name: MWA1_PIVOT
    description: "MWA1 pivot angle (0.001 deg per count)"
    source: MWA.MWA1_PIVOT
    word: 88
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: ACE_ROLL_EST
    description: "ACE roll estimate from the RMA (0.001 deg per count)"
    source: ACE.ROLL_EST
    word: 90
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: ACE_YAW_EST
    description: "ACE yaw estimate from the RMA (0.001 deg per count)"
    source: ACE.YAW_EST
    word: 92
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: CPS_EHT_REJECTS
    description: "EHT firings refused (pair not enabled)"
    source: CPS.EHT_REJECTS
    word: 94
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}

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
        - {raw: 13, state: QUEUE_FULL}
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
    limits:
      soft: [-0.1, 0.1]
      hard: [-0.5, 0.5]
      # Only while the ACE holds the attitude: not spinning in the transfer orbit (transfer
      # and burn-out mass sets), not in Earth acquisition or pitch capture, not with it off.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
        - {param: ACE_MODE, op: "<=", value: 2}
        - {param: ACE_POWER, op: ">", value: 0}
  - name: FDM_PITCH
    description: Pitch angle, orbit reference frame
    source: FDM.PITCH
    word: 24
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.0054931640625]}
    limits:
      soft: [-0.1, 0.1]
      hard: [-0.5, 0.5]
      # Only while the ACE holds the attitude: not spinning in the transfer orbit (transfer
      # and burn-out mass sets), not in Earth acquisition or pitch capture, not with it off.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
        - {param: ACE_MODE, op: "<=", value: 2}
        - {param: ACE_POWER, op: ">", value: 0}
  - name: FDM_YAW
    description: Yaw angle, orbit reference frame
    source: FDM.YAW
    word: 26
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.0054931640625]}
    limits:
      soft: [-0.5, 0.5]
      hard: [-2, 2]
      # Only while the ACE holds the attitude: not spinning in the transfer orbit (transfer
      # and burn-out mass sets), not in Earth acquisition or pitch capture, not with it off.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
        - {param: ACE_MODE, op: "<=", value: 2}
        - {param: ACE_POWER, op: ">", value: 0}
  # Rates: signed 16 bits over +-2 deg/s (6.1e-5 deg/s per count).
  - name: FDM_W_B_X
    description: Body rate about X
    source: FDM.W_B_X
    word: 28
    bits: 16
    type: signed
    unit: deg/s
    calibration: {poly: [0, 6.103515625e-05]}
    limits:
      soft: [-0.1, 0.1]
      hard: [-1, 1]
      # Only while the ACE holds the attitude: not spinning in the transfer orbit (transfer
      # and burn-out mass sets), not in Earth acquisition or pitch capture, not with it off.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
        - {param: ACE_MODE, op: "<=", value: 2}
        - {param: ACE_POWER, op: ">", value: 0}
  - name: FDM_W_B_Y
    description: Body rate about Y
    source: FDM.W_B_Y
    word: 30
    bits: 16
    type: signed
    unit: deg/s
    calibration: {poly: [0, 6.103515625e-05]}
    limits:
      soft: [-0.1, 0.1]
      hard: [-1, 1]
      # Only while the ACE holds the attitude: not spinning in the transfer orbit (transfer
      # and burn-out mass sets), not in Earth acquisition or pitch capture, not with it off.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
        - {param: ACE_MODE, op: "<=", value: 2}
        - {param: ACE_POWER, op: ">", value: 0}
  - name: FDM_W_B_Z
    description: Body rate about Z
    source: FDM.W_B_Z
    word: 32
    bits: 16
    type: signed
    unit: deg/s
    calibration: {poly: [0, 6.103515625e-05]}
    limits:
      soft: [-0.1, 0.1]
      hard: [-1, 1]
      # Only while the ACE holds the attitude: not spinning in the transfer orbit (transfer
      # and burn-out mass sets), not in Earth acquisition or pitch capture, not with it off.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
        - {param: ACE_MODE, op: "<=", value: 2}
        - {param: ACE_POWER, op: ">", value: 0}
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
    limits:
      soft: [42150, 42180]
      hard: [42000, 42330]
      # On station only: the transfer orbit is far from the slot by design.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
  - name: FDM_ECC
    description: Eccentricity (1e-6 per count)
    source: FDM.ECC
    word: 52
    bits: 16
    type: unsigned
    commutation: {every: 5, start: 1}
    calibration: {poly: [0, 1.0e-6]}
    limits:
      soft: [-1, 0.001]
      hard: [-1, 0.01]
      # On station only: the transfer orbit is meant to be eccentric.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
  - name: FDM_INC
    description: Inclination (0.001 deg per count)
    source: FDM.INC
    word: 54
    bits: 16
    type: unsigned
    unit: deg
    commutation: {every: 5, start: 1}
    calibration: {poly: [0, 0.001]}
    limits:
      soft: [-1, 0.1]
      hard: [-1, 1]
      # On station only: the transfer orbit is far from the slot by design.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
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
    limits:
      soft: [-0.1, 0.1]
      hard: [-1, 1]
      # On station only: the transfer orbit is far from the slot by design.
      when:
        - {param: FDM_MASS_SET, op: "!=", value: 0}
        - {param: FDM_MASS_SET, op: "!=", value: 1}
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
    description: "EHT odd pair (17/19) enabled"
    source: CPS.ECA_ODD
    word: 76
    bit: 4
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: CPS_ECA_EVEN
    description: "EHT even pair (18/20) enabled"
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
    description: "ACE mode: normal, stationkeeping N/S or E/W, Earth acquisition, pitch capture"
    source: ACE.MODE
    word: 77
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NORMAL}
        - {raw: 1, state: SK_NS}
        - {raw: 2, state: SK_EW}
        - {raw: 3, state: EARTH_ACQ}
        - {raw: 4, state: PITCH_CAPTURE}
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
    description: "EHTs firing (bit 0 = EHT 17 .. bit 3 = EHT 20)"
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
  # --- EPS, thermal, TC&R, payload ---------------------------------------------------------
  # EPS, thermal, TC&R, payload (issue 7): words 160-220, all prime (every 2 s minor frame).
  - name: EPS_MODE
    description: Power mode of the charge regulator and power supply electronics
    source: EPS.MODE
    word: 160
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISCHARGE}
        - {raw: 1, state: CHARGE}
        - {raw: 2, state: TRICKLE}
        - {raw: 3, state: EHT}
        - {raw: 4, state: RECOND}
        - {raw: 5, state: PULLUP}
  - name: EPS_SA_DEPLOYED
    description: Solar array deployed
    source: EPS.SA.DEPLOYED
    word: 161
    bit: 0
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: STOWED}
        - {raw: 1, state: DEPLOYED}
  - name: EPS_SA_DRIVE_TRACK
    description: Solar array drive mode
    source: EPS.SA.DRIVE_TRACK
    word: 161
    bit: 1
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: HOLD}
        - {raw: 1, state: TRACK}
  - name: EPS_EHT_ENABLED
    description: EHT power mode commanded
    source: EPS.EHT.ENABLED
    word: 161
    bit: 2
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: EPS_BUS_UNDERVOLT
    description: Bus undervoltage (array or battery cannot carry the load)
    source: EPS.BUS.UNDERVOLT
    word: 161
    bit: 3
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NO}
        - {raw: 1, state: YES}
  - name: EPS_SA_CURRENT
    description: Solar array current (1 mA per count)
    source: EPS.SA.CURRENT
    word: 162
    bits: 16
    type: unsigned
    unit: A
    calibration: {poly: [0, 0.001]}
  - name: EPS_SA_POWER
    description: Solar array power available at the bus (0.1 W per count)
    source: EPS.SA.POWER
    word: 164
    bits: 16
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.1]}
  - name: EPS_SA_DRIVE_ANGLE
    description: Solar array drive angle (0.01 deg per count)
    source: EPS.SA.DRIVE_ANGLE
    word: 166
    bits: 16
    type: signed
    unit: deg
    calibration: {poly: [0, 0.01]}
  - name: EPS_BATT_VOLTAGE
    description: Battery voltage (1 mV per count)
    source: EPS.BATT.VOLTAGE
    word: 168
    bits: 16
    type: unsigned
    unit: V
    calibration: {poly: [0, 0.001]}
    limits: {soft: [31.0, 40.0], hard: [29.0, 41.0]}
  - name: EPS_BATT_CURRENT
    description: Battery current, positive charging (1 mA per count)
    source: EPS.BATT.CURRENT
    word: 170
    bits: 16
    type: signed
    unit: A
    calibration: {poly: [0, 0.001]}
  - name: EPS_BATT_SOC
    description: Battery state of charge (fraction, 1e-4 per count)
    source: EPS.BATT.SOC
    word: 172
    bits: 16
    type: unsigned
    calibration: {poly: [0, 0.0001]}
    limits: {soft: [0.35, 1.01], hard: [0.2, 1.01]}
  - name: EPS_BATT_DOD_LAST
    description: Depth of discharge of the last discharge (fraction, 1e-4 per count)
    source: EPS.BATT.DOD_LAST
    word: 174
    bits: 16
    type: unsigned
    calibration: {poly: [0, 0.0001]}
  - name: EPS_BATT_TEMP
    description: Battery temperature (0.01 degC per count)
    source: EPS.BATT.TEMP
    word: 176
    bits: 16
    type: signed
    unit: degC
    calibration: {poly: [0, 0.01]}
    limits: {soft: [-2.0, 20.0], hard: [-10.0, 30.0]}
  - name: EPS_BUS_VOLTAGE
    description: Bus voltage (1 mV per count)
    source: EPS.BUS.VOLTAGE
    word: 178
    bits: 16
    type: unsigned
    unit: V
    calibration: {poly: [0, 0.001]}
    limits: {soft: [30.0, 43.0], hard: [28.0, 44.0]}
  - name: EPS_BUS_LOAD
    description: Bus load (0.1 W per count)
    source: EPS.BUS.LOAD
    word: 180
    bits: 16
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.1]}
  - name: EPS_SHUNT_POWER
    description: Power dissipated in the shunt regulator (0.1 W per count)
    source: EPS.SHUNT.POWER
    word: 182
    bits: 16
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.1]}
  - name: EPS_SA_STRINGS
    description: Solar array strings working
    source: EPS.SA.STRINGS
    word: 184
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: EPS_BATT_CELLS
    description: Battery cells working
    source: EPS.BATT.CELLS
    word: 185
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: THM_SOLAR_ARRAY_TEMP
    description: Solar Array thermistor (0.01 degC per count)
    source: THM.SOLAR_ARRAY.TEMP
    word: 186
    bits: 16
    type: signed
    unit: degC
    calibration: {poly: [0, 0.01]}
  - name: THM_NORTH_PANEL_TEMP
    description: North Panel thermistor (0.01 degC per count)
    source: THM.NORTH_PANEL.TEMP
    word: 188
    bits: 16
    type: signed
    unit: degC
    calibration: {poly: [0, 0.01]}
  - name: THM_SOUTH_PANEL_TEMP
    description: South Panel thermistor (0.01 degC per count)
    source: THM.SOUTH_PANEL.TEMP
    word: 190
    bits: 16
    type: signed
    unit: degC
    calibration: {poly: [0, 0.01]}
  - name: THM_BATTERY_TEMP
    description: Battery thermistor (0.01 degC per count)
    source: THM.BATTERY.TEMP
    word: 192
    bits: 16
    type: signed
    unit: degC
    calibration: {poly: [0, 0.01]}
  - name: THM_PROP_TANK_TEMP
    description: Prop Tank thermistor (0.01 degC per count)
    source: THM.PROP_TANK.TEMP
    word: 194
    bits: 16
    type: signed
    unit: degC
    calibration: {poly: [0, 0.01]}
  - name: THM_EARTH_DECK_TEMP
    description: Earth Deck thermistor (0.01 degC per count)
    source: THM.EARTH_DECK.TEMP
    word: 196
    bits: 16
    type: signed
    unit: degC
    calibration: {poly: [0, 0.01]}
  - name: THM_HTR_BATT_A
    description: Heater BATT_A switch
    source: THM.HTR.BATT_A.ON
    word: 198
    bit: 0
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: THM_HTR_BATT_B
    description: Heater BATT_B switch
    source: THM.HTR.BATT_B.ON
    word: 198
    bit: 1
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: THM_HTR_TANK
    description: Heater TANK switch
    source: THM.HTR.TANK.ON
    word: 198
    bit: 2
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: THM_HTR_SOUTH
    description: Heater SOUTH switch
    source: THM.HTR.SOUTH.ON
    word: 198
    bit: 3
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: THM_HTR_EARTH
    description: Heater EARTH switch
    source: THM.HTR.EARTH.ON
    word: 198
    bit: 4
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: THM_HTR_BATT_A_ENA
    description: Heater BATT_A enabled
    source: THM.HTR.BATT_A.ENABLED
    word: 199
    bit: 0
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: ENABLED}
  - name: THM_HTR_BATT_B_ENA
    description: Heater BATT_B enabled
    source: THM.HTR.BATT_B.ENABLED
    word: 199
    bit: 1
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: ENABLED}
  - name: THM_HTR_TANK_ENA
    description: Heater TANK enabled
    source: THM.HTR.TANK.ENABLED
    word: 199
    bit: 2
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: ENABLED}
  - name: THM_HTR_SOUTH_ENA
    description: Heater SOUTH enabled
    source: THM.HTR.SOUTH.ENABLED
    word: 199
    bit: 3
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: ENABLED}
  - name: THM_HTR_EARTH_ENA
    description: Heater EARTH enabled
    source: THM.HTR.EARTH.ENABLED
    word: 199
    bit: 4
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: ENABLED}
  - name: THM_HCU1_ENA
    description: Heater control unit 1 enabled
    source: THM.HCU1.ENABLED
    word: 200
    bit: 0
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: ENABLED}
  - name: THM_HCU2_ENA
    description: Heater control unit 2 enabled
    source: THM.HCU2.ENABLED
    word: 200
    bit: 1
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: ENABLED}
  - name: THM_HEATER_POWER
    description: Heater power drawn (0.1 W per count)
    source: THM.HEATER_POWER
    word: 201
    bits: 16
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.1]}
  - name: TCRS_RX1
    description: TC&R unit RX1
    source: TCRS.RX1.ON
    word: 203
    bit: 0
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_RX2
    description: TC&R unit RX2
    source: TCRS.RX2.ON
    word: 203
    bit: 1
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_CMD_DEC1
    description: TC&R unit CMD_DEC1
    source: TCRS.CMD_DEC1.ON
    word: 203
    bit: 2
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_CMD_DEC2
    description: TC&R unit CMD_DEC2
    source: TCRS.CMD_DEC2.ON
    word: 203
    bit: 3
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_TX1
    description: TC&R unit TX1
    source: TCRS.TX1.ON
    word: 203
    bit: 4
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_TX2
    description: TC&R unit TX2
    source: TCRS.TX2.ON
    word: 203
    bit: 5
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_BEACON1
    description: TC&R unit BEACON1
    source: TCRS.BEACON1.ON
    word: 203
    bit: 6
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_BEACON2
    description: TC&R unit BEACON2
    source: TCRS.BEACON2.ON
    word: 203
    bit: 7
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: TCRS_POWER
    description: TC&R power drawn (0.01 W per count)
    source: TCRS.POWER
    word: 204
    bits: 16
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.01]}
  - name: PLD_RX1
    description: Payload receiver 1
    source: PLD.RX1.ON
    word: 206
    bit: 0
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: PLD_RX2
    description: Payload receiver 2
    source: PLD.RX2.ON
    word: 206
    bit: 1
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
  - name: PLD_SOURCE
    description: Where the payload telemetry comes from
    source: PLD.SOURCE
    word: 206
    bit: 2
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: MODEL}
        - {raw: 1, state: HARDWARE}
  - name: PLD_LINK
    description: Transponder serial link
    source: PLD.LINK
    word: 207
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: DISABLED}
        - {raw: 1, state: OK}
        - {raw: 2, state: LOST}
  - name: PLD_CH1_TWTA
    description: Channel 1 TWTA
    source: PLD.CH1.TWTA
    word: 208
    bit: 0
    bits: 2
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
        - {raw: 2, state: TRIPPED}
  - name: PLD_CH2_TWTA
    description: Channel 2 TWTA
    source: PLD.CH2.TWTA
    word: 208
    bit: 2
    bits: 2
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
        - {raw: 2, state: TRIPPED}
  - name: PLD_CH3_TWTA
    description: Channel 3 TWTA
    source: PLD.CH3.TWTA
    word: 208
    bit: 4
    bits: 2
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
        - {raw: 2, state: TRIPPED}
  - name: PLD_CH4_TWTA
    description: Channel 4 TWTA
    source: PLD.CH4.TWTA
    word: 208
    bit: 6
    bits: 2
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: OFF}
        - {raw: 1, state: ON}
        - {raw: 2, state: TRIPPED}
  - name: PLD_CH1_GAIN
    description: Channel 1 gain step
    source: PLD.CH1.GAIN_STEP
    word: 209
    bit: 0
    bits: 4
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: PLD_CH2_GAIN
    description: Channel 2 gain step
    source: PLD.CH2.GAIN_STEP
    word: 209
    bit: 4
    bits: 4
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: PLD_CH3_GAIN
    description: Channel 3 gain step
    source: PLD.CH3.GAIN_STEP
    word: 210
    bit: 0
    bits: 4
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: PLD_CH4_GAIN
    description: Channel 4 gain step
    source: PLD.CH4.GAIN_STEP
    word: 210
    bit: 4
    bits: 4
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: PLD_CH1_RF_POWER
    description: Channel 1 TWTA RF output (0.5 W per count)
    source: PLD.CH1.RF_POWER
    word: 211
    bits: 8
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.5]}
  - name: PLD_CH2_RF_POWER
    description: Channel 2 TWTA RF output (0.5 W per count)
    source: PLD.CH2.RF_POWER
    word: 212
    bits: 8
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.5]}
  - name: PLD_CH3_RF_POWER
    description: Channel 3 TWTA RF output (0.5 W per count)
    source: PLD.CH3.RF_POWER
    word: 213
    bits: 8
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.5]}
  - name: PLD_CH4_RF_POWER
    description: Channel 4 TWTA RF output (0.5 W per count)
    source: PLD.CH4.RF_POWER
    word: 214
    bits: 8
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.5]}
  - name: PLD_CH1_TEMP
    description: Channel 1 TWTA temperature (0.5 degC per count from -40)
    source: PLD.CH1.TEMP
    word: 215
    bits: 8
    type: unsigned
    unit: degC
    calibration: {poly: [-40, 0.5]}
    limits: {soft: [-10.0, 75.0], hard: [-20.0, 85.0]}
  - name: PLD_CH2_TEMP
    description: Channel 2 TWTA temperature (0.5 degC per count from -40)
    source: PLD.CH2.TEMP
    word: 216
    bits: 8
    type: unsigned
    unit: degC
    calibration: {poly: [-40, 0.5]}
    limits: {soft: [-10.0, 75.0], hard: [-20.0, 85.0]}
  - name: PLD_CH3_TEMP
    description: Channel 3 TWTA temperature (0.5 degC per count from -40)
    source: PLD.CH3.TEMP
    word: 217
    bits: 8
    type: unsigned
    unit: degC
    calibration: {poly: [-40, 0.5]}
    limits: {soft: [-10.0, 75.0], hard: [-20.0, 85.0]}
  - name: PLD_CH4_TEMP
    description: Channel 4 TWTA temperature (0.5 degC per count from -40)
    source: PLD.CH4.TEMP
    word: 218
    bits: 8
    type: unsigned
    unit: degC
    calibration: {poly: [-40, 0.5]}
    limits: {soft: [-10.0, 75.0], hard: [-20.0, 85.0]}
  - name: PLD_POWER
    description: Payload DC power (0.1 W per count)
    source: PLD.POWER
    word: 219
    bits: 16
    type: unsigned
    unit: W
    calibration: {poly: [0, 0.1]}
  # The space link (docs/link.md): what the spacecraft's receiver made of the uplink. Counters
  # wrap at 65536; in the packet profile only LINK_TC_SKIPPED moves.
  - name: LINK_CLTU_OK
    description: CLTUs received whole (tail sequence or last good codeblock)
    source: LINK.CLTU_OK
    word: 222
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: LINK_CLTU_REJ
    description: CLTUs abandoned (no decodable codeblock, too long)
    source: LINK.CLTU_REJ
    word: 224
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: LINK_FRAME_OK
    description: TC frames accepted by the FARM (AD, BD and BC)
    source: LINK.FRAME_OK
    word: 226
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: LINK_FRAME_REJ
    description: TC frames refused (frame checks or FARM discards)
    source: LINK.FRAME_REJ
    word: 228
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: LINK_LAST_REJECT
    description: Reason of the last CLTU or TC frame refusal
    source: LINK.LAST_REJECT
    word: 230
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
        - {raw: 6, state: SCID}
        - {raw: 7, state: VCID}
        - {raw: 8, state: SEGMENT}
        - {raw: 20, state: CLTU_BCH}
        - {raw: 21, state: CLTU_LONG}
        - {raw: 30, state: FARM_WAIT}
        - {raw: 31, state: FARM_AHEAD}
        - {raw: 32, state: FARM_BEHIND}
        - {raw: 33, state: FARM_LOCKOUT}
        - {raw: 34, state: FARM_DISCARD}
        - {raw: 35, state: FARM_BC}
        - {raw: 40, state: NOT_PACKETS}
  - name: LINK_FARM_STATE
    description: FARM-1 state of the TC virtual channel
    source: LINK.FARM_STATE
    word: 231
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 1, state: OPEN}
        - {raw: 2, state: WAIT}
        - {raw: 3, state: LOCKOUT}
  - name: LINK_FARM_VR
    description: FARM-1 receiver frame sequence number V(R)
    source: LINK.FARM_VR
    word: 232
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: LINK_TC_SKIPPED
    description: Octets of the TC streams skipped while looking for a packet or a CLTU
    source: LINK.TC_SKIPPED
    word: 233
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  # --- launch and early orbit phase (docs/leop.md), words 120-159, every minor frame ---------
  # Spin-phase sensors for the ground's attitude determination, the AKM, the spin and mass
  # properties. Times are simulation seconds from the epoch.
  - name: SSA_SUN_ANGLE
    description: "SSA sun angle from the spin axis (0 while invalid)"
    source: SSA.SUN_ANGLE
    word: 120
    bits: 32
    type: float32
    unit: deg
    calibration: {poly: [0, 1]}
  - name: SSA_PULSE_TIME
    description: "SSA time of the last sun pulse (0.1 ms per count)"
    source: SSA.PULSE_TIME
    word: 124
    bits: 32
    type: unsigned
    unit: s
    calibration: {poly: [0, 1.0e-4]}
  - name: SSA_SPIN_PERIOD
    description: "Spin period between sun pulses (1 us per count)"
    source: SSA.SPIN_PERIOD
    word: 128
    bits: 24
    type: unsigned
    unit: s
    calibration: {poly: [0, 1.0e-6]}
  - name: SSA_VALID
    description: "SSA sun angle and pulse valid"
    source: SSA.VALID
    word: 131
    bit: 0
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: SSA_HEAD
    description: "SSA head in use"
    source: SSA.HEAD
    word: 131
    bit: 1
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: A}
        - {raw: 1, state: B}
  - name: HSA_EARTH1
    description: "HSA telescope 1 sees the Earth in this spin"
    source: HSA.EARTH1
    word: 131
    bit: 2
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: HSA_EARTH2
    description: "HSA telescope 2 sees the Earth in this spin"
    source: HSA.EARTH2
    word: 131
    bit: 3
    bits: 1
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: HSA_T1_IN
    description: "HSA 1 Earth-in after the sun pulse (0.2 ms per count)"
    source: HSA.T1_IN
    word: 132
    bits: 16
    type: unsigned
    unit: s
    calibration: {poly: [0, 2.0e-4]}
  - name: HSA_T1_OUT
    description: "HSA 1 Earth-out after the sun pulse"
    source: HSA.T1_OUT
    word: 134
    bits: 16
    type: unsigned
    unit: s
    calibration: {poly: [0, 2.0e-4]}
  - name: HSA_T2_IN
    description: "HSA 2 Earth-in after the sun pulse"
    source: HSA.T2_IN
    word: 136
    bits: 16
    type: unsigned
    unit: s
    calibration: {poly: [0, 2.0e-4]}
  - name: HSA_T2_OUT
    description: "HSA 2 Earth-out after the sun pulse"
    source: HSA.T2_OUT
    word: 138
    bits: 16
    type: unsigned
    unit: s
    calibration: {poly: [0, 2.0e-4]}
  - name: FDM_SPIN_RATE
    description: "Body rate about the angular momentum (0.002 rpm per count)"
    source: FDM.SPIN_RATE
    word: 140
    bits: 16
    type: unsigned
    unit: rpm
    calibration: {poly: [0, 0.002]}
  - name: FDM_NUTATION
    description: "Angle of the angular momentum from the pitch axis"
    source: FDM.NUTATION
    word: 142
    bits: 16
    type: unsigned
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: AKM_STATE
    description: "AKM state"
    source: AKM.STATE
    word: 144
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: SAFE}
        - {raw: 1, state: ARMED}
        - {raw: 2, state: BURNING}
        - {raw: 3, state: SPENT}
  - name: AKM_APOGEE_PASS
    description: "Apogee pass the spacecraft is in (passes done, +1 inside the window)"
    source: AKM.APOGEE_PASS
    word: 145
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: AKM_APOGEE_AUTH
    description: "First apogee pass at which the AKM may fire (0 none)"
    source: AKM.APOGEE_AUTH
    word: 146
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: FDM_MASS_SET
    description: "Mass-property set (-1 fixed, 0 transfer, 1 burnout, 2 deployed)"
    source: FDM.MASS_SET
    word: 147
    bits: 8
    type: unsigned
    calibration: {poly: [-1, 1]}
  - name: AKM_BURN_TIME
    description: "AKM burn time since ignition (0.01 s per count)"
    source: AKM.BURN_TIME
    word: 148
    bits: 16
    type: unsigned
    unit: s
    calibration: {poly: [0, 0.01]}
  - name: AKM_THRUST
    description: "AKM thrust (1 N per count)"
    source: AKM.THRUST
    word: 150
    bits: 16
    type: unsigned
    unit: N
    calibration: {poly: [0, 1]}
  - name: AKM_PROPELLANT
    description: "AKM grain left (0.02 kg per count)"
    source: AKM.PROPELLANT
    word: 152
    bits: 16
    type: unsigned
    unit: kg
    calibration: {poly: [0, 0.02]}
  - name: FDM_TA
    description: "True anomaly (0.01 deg per count)"
    source: FDM.TA
    word: 158
    bits: 16
    type: unsigned
    unit: deg
    calibration: {poly: [0, 0.01]}
  - name: TOC_MODE
    description: "Transfer-orbit control mode"
    source: TOC.MODE
    word: 95
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: IDLE}
        - {raw: 1, state: PRECESSION}
        - {raw: 2, state: SPIN_RATE}
  - name: TOC_REA
    description: "REA of the precession pulses"
    source: TOC.REA
    word: 96
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: TOC_PULSES_LEFT
    description: "Precession pulses still to fire"
    source: TOC.PULSES_LEFT
    word: 97
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: TOC_PULSES_DONE
    description: "Precession pulses fired in this manoeuvre"
    source: TOC.PULSES_DONE
    word: 99
    bits: 16
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: TOC_PHASE
    description: "Precession pulse centre after the sun pulse (0.01 deg per count)"
    source: TOC.PHASE
    word: 101
    bits: 16
    type: unsigned
    unit: deg
    calibration: {poly: [0, 0.01]}
  - name: TOC_WIDTH
    description: "Precession pulse width"
    source: TOC.WIDTH
    word: 103
    bits: 16
    type: unsigned
    unit: ms
    calibration: {poly: [0, 1]}
  # --- LEOP spin-rate control (docs/leop.md), words 105-109 -----------------------------------
  - name: TOC_SPIN_TARGET
    description: "Target of the spin-rate control (0.01 rpm per count)"
    source: TOC.SPIN_TARGET
    word: 105
    bits: 16
    type: unsigned
    unit: rpm
    calibration: {poly: [0, 0.01]}
  - name: TOC_SPIN_REA
    description: "Spin couple thrusters in use"
    source: TOC.SPIN_SEL
    word: 107
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: PAIR}
        - {raw: 1, state: FIRST}
        - {raw: 2, state: SECOND}
  - name: TOC_SPIN_MEAS
    description: "Spin rate the spin-rate control measured last (SSA period; 0.01 rpm per count)"
    source: TOC.SPIN_MEAS
    word: 108
    bits: 16
    type: unsigned
    unit: rpm
    calibration: {poly: [0, 0.01]}
  - name: MWA1_SOURCE
    description: "MWA1 speed demand from the ACE, the ground, or the spin-up ramp"
    source: MWA.MWA1_SOURCE
    word: 110
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: ACE}
        - {raw: 1, state: GROUND}
        - {raw: 2, state: SPINUP}
  - name: MWA1_DEMAND
    description: "MWA1 speed demand in use"
    source: MWA.MWA1_DEMAND
    word: 111
    bits: 16
    type: signed
    unit: rpm
    calibration: {poly: [0, 1]}
  - name: FDM_H_NORMAL
    description: "Truth: angle of the angular momentum from the orbit normal (0.001 deg)"
    source: FDM.H_NORMAL
    word: 113
    bits: 32
    type: unsigned
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: FDM_WHEEL_NORMAL
    description: "Truth: angle of MWA1's momentum direction (positive speed) from the orbit normal"
    source: FDM.WHEEL_NORMAL
    word: 235
    bits: 32
    type: unsigned
    unit: deg
    calibration: {poly: [0, 0.001]}
  - name: ACE_ACQ_STATE
    description: "Earth acquisition and pitch capture"
    source: ACE.ACQ_STATE
    word: 239
    bits: 8
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NONE}
        - {raw: 1, state: SEARCHING}
        - {raw: 2, state: CAPTURING}
        - {raw: 3, state: DONE}
        - {raw: 4, state: FAILED}
  - name: ACE_ACQ_TIME
    description: "Time since the Earth acquisition was commanded"
    source: ACE.ACQ_TIME
    word: 240
    bits: 16
    type: unsigned
    unit: s
    calibration: {poly: [0, 1]}
  # --- AOCS units' power draw (EPS loads, docs/models/eps.md): word 252-253, subcommutated,
  # one unit per minor frame 0-8 of the major frame (every 50 s) -------------------------------
  - name: ESA_POWER
    description: "Earth sensor power draw (0.01 W per count)"
    source: ESA.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 0}
    calibration: {poly: [0, 0.01]}
  - name: RMA_POWER
    description: "Gyros (both RMAs) power draw (0.01 W per count)"
    source: RMA.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 1}
    calibration: {poly: [0, 0.01]}
  - name: SSA_POWER
    description: "Sun sensor power draw (0.01 W per count)"
    source: SSA.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 2}
    calibration: {poly: [0, 0.01]}
  - name: HSA_POWER
    description: "Horizon sensor power draw (0.01 W per count)"
    source: HSA.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 3}
    calibration: {poly: [0, 0.01]}
  - name: ACE_POWER
    description: "Attitude control electronics power draw (0.01 W per count)"
    source: ACE.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 4}
    calibration: {poly: [0, 0.01]}
  - name: RYT_POWER
    description: "Roll/yaw torquer power draw (electronics + coil) (0.01 W per count)"
    source: RYT.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 5}
    calibration: {poly: [0, 0.01]}
  - name: MWA1_POWER
    description: "Momentum wheel 1 power draw (electronics + motor) (0.01 W per count)"
    source: MWA.MWA1_POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 6}
    calibration: {poly: [0, 0.01]}
  - name: MWA2_POWER
    description: "Momentum wheel 2 power draw (electronics + motor) (0.01 W per count)"
    source: MWA.MWA2_POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 7}
    calibration: {poly: [0, 0.01]}
  - name: CPS_POWER
    description: "REA valve drive power (open valves) (0.01 W per count)"
    source: CPS.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 8}
    calibration: {poly: [0, 0.01]}
  # --- EPS undervoltage protection and transfer-orbit latches (docs/models/eps.md) ----------
  - name: EPS_SHED_PAYLOAD
    description: Payload line shed by the undervoltage protection (EPS_SHED_RESTORE 1)
    source: EPS.SHED.PAYLOAD
    word: 161
    bit: 4
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NO}
        - {raw: 1, state: SHED}
    limits: {soft: [-0.5, 0.5]}
  - name: EPS_SHED_HEATERS
    description: Non-essential heater line shed by the undervoltage protection (EPS_SHED_RESTORE 2)
    source: EPS.SHED.HEATERS
    word: 161
    bit: 5
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NO}
        - {raw: 1, state: SHED}
    limits: {soft: [-0.5, 0.5]}
  - name: EPS_SHED_TCR
    description: Redundant TC&R line shed by the undervoltage protection (EPS_SHED_RESTORE 3)
    source: EPS.SHED.TCR
    word: 161
    bit: 6
    bits: 1
    type: unsigned
    calibration:
      states:
        - {raw: 0, state: NO}
        - {raw: 1, state: SHED}
    limits: {soft: [-0.5, 0.5]}
  - name: EPS_SHED_COUNT
    description: Lines shed by the undervoltage protection since start
    source: EPS.SHED.COUNT
    word: 154
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: EPS_BATT_SOC_MIN
    description: Lowest battery state of charge since start (0.0001 per count)
    source: EPS.BATT.SOC_MIN
    word: 155
    bits: 16
    type: unsigned
    calibration: {poly: [0, 0.0001]}
  - name: EPS_BUS_UV_COUNT
    description: Bus undervoltage onsets since start
    source: EPS.BUS.UV_COUNT
    word: 157
    bits: 8
    type: unsigned
    calibration: {poly: [0, 1]}
  - name: PLD_EQUIPMENT_POWER
    description: "Payload equipment power, on with the payload (0.01 W per count)"
    source: PLD.EQUIPMENT.POWER
    word: 252
    bits: 16
    type: unsigned
    unit: W
    commutation: {every: 25, start: 9}
    calibration: {poly: [0, 0.01]}

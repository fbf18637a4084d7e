# ARTSS-GEO telecommand database (docs/tmtc.md describes every field).
#
# Each command: mnemonic, opcode (1-65535, unique), target (a model name, or `tmtc` for the TM/TC
# handling itself) and handler (one of the target's command handlers), the meaning of the 32-bit
# data word (`data` absent = none, must be 0; `states` = enumerated; `range` [min, max] in
# engineering units with `poly` [c0, c1]: value = c0 + c1 * raw), criticality (a critical command
# needs TC_ARM naming it first, at most arm_window_s seconds before), and how execution shows in
# telemetry (`verify`: a TM parameter and what it should show: a number, a state name, `data` =
# the command's value, or `increment`).
#
# Model commands (AOCS, EPS, thermal, payload) are added here as their models provide handlers.
spacecraft: artss-geo
apid: 16
commands:
  - mnemonic: TC_NOOP
    opcode: 1
    description: No operation; proves the uplink and the TC chain
    target: tmtc
    handler: noop
    verify: {param: TC_ACC_COUNT, expect: increment}
  - mnemonic: TC_ARM
    opcode: 2
    description: Arm a critical command (data word = its opcode)
    target: tmtc
    handler: arm
    data: {range: [1, 65535]}
    verify: {param: TC_ARMED, expect: data}
  - mnemonic: TM_DWELL_ON
    opcode: 16
    description: Add a parameter (by number) to the dwell selection and enter dwell mode
    target: tmtc
    handler: dwell_on
    data: {range: [0, 511]}
    verify: {param: TM_MODE, expect: DWELL}
  - mnemonic: TM_DWELL_OFF
    opcode: 17
    description: Clear the dwell selection and return to normal mode
    target: tmtc
    handler: dwell_off
    verify: {param: TM_MODE, expect: NORMAL}
  - mnemonic: TM_MODE
    opcode: 18
    description: Select the telemetry mode
    target: tmtc
    handler: tm_mode
    data:
      states:
        - {raw: 0, state: NORMAL}
        - {raw: 1, state: DWELL}
    verify: {param: TM_MODE, expect: data}
  - mnemonic: TC_CNT_RESET
    opcode: 32
    description: Reset the telecommand accepted and rejected counters
    target: tmtc
    handler: cnt_reset
    critical: true
    arm_window_s: 30
    verify: {param: TC_REJ_COUNT, expect: 0}
  - mnemonic: TM_FRAME_RESET
    opcode: 33
    description: Restart the minor frame ID and frame counter at 0 (ground loses frame lock)
    target: tmtc
    handler: frame_reset
    critical: true
    arm_window_s: 30
  # --- AOCS (docs/models/aocs.md): opcodes 0x0100-0x01FF ----------------------------------
  - mnemonic: ESA_POWER
    opcode: 0x0100
    description: "Earth sensor on/off"
    target: esa
    handler: power
    data: {states: [{raw: 0, state: 'OFF'}, {raw: 1, state: 'ON'}]}
  - mnemonic: RMA_ROLL_POWER
    opcode: 0x0101
    description: "Roll RMA on/off (warm-up 180 s, drift settles in ~1 h)"
    target: rma
    handler: roll_power
    data: {states: [{raw: 0, state: 'OFF'}, {raw: 1, state: 'ON'}]}
    verify: {param: RMA_ROLL_ON, expect: data}
  - mnemonic: RMA_YAW_POWER
    opcode: 0x0102
    description: "Yaw RMA on/off"
    target: rma
    handler: yaw_power
    data: {states: [{raw: 0, state: 'OFF'}, {raw: 1, state: 'ON'}]}
    verify: {param: RMA_YAW_ON, expect: data}
  - mnemonic: ACE_POWER
    opcode: 0x0110
    description: "ACE on/off (switch-on defaults: normal mode, 256 s update)"
    target: ace
    handler: power
    data: {states: [{raw: 0, state: 'OFF'}, {raw: 1, state: 'ON'}]}
  - mnemonic: ACE_MODE
    opcode: 0x0111
    description: "ACE mode: 0 normal, 1 stationkeeping N/S, 2 stationkeeping E/W, 3 Earth acquisition"
    target: ace
    handler: mode
    data: {range: [0, 3], poly: [0, 1]}
    verify: {param: ACE_MODE, expect: data}
  - mnemonic: ACE_CAL_START
    opcode: 0x0112
    description: "Start the RMA bias calibration and estimate initialisation"
    target: ace
    handler: cal_start
  - mnemonic: ACE_UPD_INTERVAL
    opcode: 0x0113
    description: "Roll gyro update interval from the ESA: 64, 128, 256 or 8192 s"
    target: ace
    handler: interval
    data: {range: [64, 8192], poly: [0, 1]}
  - mnemonic: ACE_EHT_PAIR
    opcode: 0x0114
    description: "EHT pair for N/S burns: 1 odd (17/19), 2 even (18/20)"
    target: ace
    handler: eht_pair
    data: {range: [1, 2], poly: [0, 1]}
  - mnemonic: ACE_NS_BURN
    opcode: 0x0115
    description: "N/S burn of the selected EHT pair for the given seconds"
    target: ace
    handler: ns_burn
    data: {range: [0, 20000], poly: [0, 1]}
  - mnemonic: RYT_POWER
    opcode: 0x0120
    description: "Roll/yaw torquer on/off"
    target: ryt
    handler: power
    data: {states: [{raw: 0, state: 'OFF'}, {raw: 1, state: 'ON'}]}
    verify: {param: RYT_ON, expect: data}
  - mnemonic: RYT_MODE
    opcode: 0x0121
    description: "Roll/yaw torquer polarity source: 0 ACE, 1 ground"
    target: ryt
    handler: mode
    data: {range: [0, 1], poly: [0, 1]}
  - mnemonic: RYT_POLARITY
    opcode: 0x0122
    description: "Ground polarity of the roll/yaw torquer: -1, 0, +1"
    target: ryt
    handler: polarity
    data: {range: [-1, 1], poly: [-1, 1]}
    verify: {param: RYT_POLARITY, expect: data}
  - mnemonic: MWA1_POWER
    opcode: 0x0130
    description: "MWA1 drive on/off"
    target: mwa
    handler: power1
    data: {states: [{raw: 0, state: 'OFF'}, {raw: 1, state: 'ON'}]}
    verify: {param: MWA1_ON, expect: data}
  - mnemonic: MWA2_POWER
    opcode: 0x0131
    description: "MWA2 drive on/off"
    target: mwa
    handler: power2
    data: {states: [{raw: 0, state: 'OFF'}, {raw: 1, state: 'ON'}]}
  - mnemonic: MWA1_SPEED_GND
    opcode: 0x0132
    description: "MWA1 ground speed demand [rpm]"
    target: mwa
    handler: speed_gnd1
    data: {range: [-6500, 6500], poly: [-6500, 1]}
  - mnemonic: MWA1_SPEED_ACE
    opcode: 0x0133
    description: "MWA1 speed demand from the ACE"
    target: mwa
    handler: speed_ace1
  - mnemonic: MWA1_PIVOT
    opcode: 0x0134
    description: "MWA1 pivot angle [deg] (limited to +-2.3)"
    target: mwa
    handler: pivot1
    data: {range: [-3, 3], poly: [-3, 0.001]}
  - mnemonic: MWA1_PIVOT_ZERO
    opcode: 0x0135
    description: "Drive the MWA1 pivot to zero"
    target: mwa
    handler: pivot_zero1
  - mnemonic: MWA1_SPINUP
    opcode: 0x0136
    description: "MWA1 spin-up mode: ramp the speed demand to this target [rpm] (dual-spin turn)"
    target: mwa
    handler: spinup1
    data: {range: [-6500, 6500], poly: [-6500, 1]}
    verify: {param: MWA1_SOURCE, expect: SPINUP}
  - mnemonic: REA_FIRE
    opcode: 0x0140
    description: "Manual steady-state firing of one REA (1-16); sets the 11 s timer"
    target: cps
    handler: rea_fire
    data: {range: [1, 16], poly: [0, 1]}
  - mnemonic: REA_STOP
    opcode: 0x0141
    description: "Stop a manual REA firing (0 = all)"
    target: cps
    handler: rea_stop
    data: {range: [0, 16], poly: [0, 1]}
  - mnemonic: REA_TIMER_START
    opcode: 0x0142
    description: "Start (reset) the eleven-second timer"
    target: cps
    handler: timer_start
  - mnemonic: ECA_ENABLE
    opcode: 0x0150
    description: "EHT control assembly: enable pair 1 odd (17/19) or 2 even (18/20)"
    target: cps
    handler: eca_enable
    data: {range: [1, 2], poly: [0, 1]}
  - mnemonic: ECA_DISABLE
    opcode: 0x0151
    description: "EHT control assembly: disable a pair"
    target: cps
    handler: eca_disable
    data: {range: [1, 2], poly: [0, 1]}
  - mnemonic: EHT_FIRE
    opcode: 0x0152
    description: "Ground firing of an EHT pair (1 odd, 2 even), steady state"
    target: cps
    handler: eht_fire
    data: {range: [1, 2], poly: [0, 1]}
  - mnemonic: EHT_STOP
    opcode: 0x0153
    description: "Stop a ground EHT firing"
    target: cps
    handler: eht_stop
  # --- launch and early orbit phase (docs/leop.md): AKM and spin-phase sensors -------------
  - mnemonic: AKM_ARM
    opcode: 0x0160
    description: "AKM arm (ARMED) or safe (SAFE: also cancels a timed fire)"
    target: akm
    handler: arm
    data: {states: [{raw: 0, state: 'SAFE'}, {raw: 1, state: 'ARMED'}]}
    critical: true
    arm_window_s: 60
    verify: {param: AKM_STATE, expect: data}
  - mnemonic: AKM_APOGEE
    opcode: 0x0161
    description: "Authorise AKM firing from this apogee pass on (1 = the first after injection)"
    target: akm
    handler: apogee
    data: {range: [1, 99], poly: [0, 1]}
    verify: {param: AKM_APOGEE_AUTH, expect: data}
  - mnemonic: AKM_FIRE
    opcode: 0x0162
    description: "AKM ignition now (refused and logged before the authorised apogee pass)"
    target: akm
    handler: fire
    critical: true
    arm_window_s: 60
    verify: {param: AKM_STATE, expect: BURNING}
  - mnemonic: AKM_FIRE_TIME
    opcode: 0x0163
    description: "AKM ignition at this simulation time [s from the epoch]; 0 cancels"
    target: akm
    handler: fire_time
    data: {range: [0, 4000000000], poly: [0, 1]}
    critical: true
    arm_window_s: 60
  - mnemonic: ACE_PREC_PHASE
    opcode: 0x0171
    description: "Precession pulse centre after the sun pulse [deg of spin]"
    target: toc
    handler: prec_phase
    data: {range: [0, 360], poly: [0, 0.01]}
    verify: {param: TOC_PHASE, expect: data}
  - mnemonic: ACE_PREC_WIDTH
    opcode: 0x0172
    description: "Precession pulse width [ms]"
    target: toc
    handler: prec_width
    data: {range: [10, 500], poly: [0, 1]}
    verify: {param: TOC_WIDTH, expect: data}
  - mnemonic: ACE_PREC_COUNT
    opcode: 0x0173
    description: "Number of precession pulses (one per spin)"
    target: toc
    handler: prec_count
    data: {range: [1, 2000], poly: [0, 1]}
  - mnemonic: ACE_PREC_REA
    opcode: 0x0174
    description: "REA (1-16) that gives the precession pulses"
    target: toc
    handler: prec_rea
    data: {range: [1, 16], poly: [0, 1]}
    verify: {param: TOC_REA, expect: data}
  - mnemonic: ACE_PREC_START
    opcode: 0x0175
    description: "Start (START) or stop (STOP) the sun-synchronous precession"
    target: toc
    handler: prec_start
    data: {states: [{raw: 0, state: 'STOP'}, {raw: 1, state: 'START'}]}
    critical: true
    arm_window_s: 60
    verify: {param: TOC_MODE, expect: data}
  - mnemonic: ACE_SPIN_RATE
    opcode: 0x0176
    description: "Target spin rate of the spin-rate control [rpm]"
    target: toc
    handler: spin_rate
    data: {range: [0.4, 120], poly: [0, 0.01]}
    verify: {param: TOC_SPIN_TARGET, expect: data}
  - mnemonic: ACE_SPIN_REA
    opcode: 0x0177
    description: "Spin couple thrusters: PAIR (both), FIRST or SECOND (13/15 or 14/16 alone)"
    target: toc
    handler: spin_sel
    data: {states: [{raw: 0, state: 'PAIR'}, {raw: 1, state: 'FIRST'}, {raw: 2, state: 'SECOND'}]}
    verify: {param: TOC_SPIN_REA, expect: data}
  - mnemonic: ACE_SPIN_START
    opcode: 0x0178
    description: "Start (START) or stop (STOP) the spin-rate control to the target rate"
    target: toc
    handler: spin_start
    data: {states: [{raw: 0, state: 'STOP'}, {raw: 1, state: 'START'}]}
    critical: true
    arm_window_s: 60
  - mnemonic: SSA_SELECT
    opcode: 0x0170
    description: "Select the sun sensor head (A or B)"
    target: ssa
    handler: select
    data: {states: [{raw: 0, state: 'A'}, {raw: 1, state: 'B'}]}
    verify: {param: SSA_HEAD, expect: data}
  # --- EPS, thermal, TC&R, payload (opcodes 0x0200-0x02FF) ----------------------------------
  - mnemonic: EPS_SA_DEPLOY
    opcode: 0x0200
    description: Deploy the solar array (transfer orbit to station)
    target: eps
    handler: deploy
    critical: true
    arm_window_s: 30
    verify: {param: EPS_SA_DEPLOYED, expect: DEPLOYED}
  - mnemonic: EPS_SADA
    opcode: 0x0201
    description: "Solar array drive: hold the angle or track the Sun"
    target: eps
    handler: drive
    data: {states: [{raw: 0, state: HOLD}, {raw: 1, state: TRACK}]}
    verify: {param: EPS_SA_DRIVE_TRACK, expect: data}
  - mnemonic: EPS_EHT_MODE
    opcode: 0x0202
    description: "EHT power mode: battery off the array and onto the EHTs (before N/S station keeping)"
    target: eps
    handler: eht_mode
    data: {states: [{raw: 0, state: OFF}, {raw: 1, state: ON}]}
    verify: {param: EPS_EHT_ENABLED, expect: data}
  - mnemonic: EPS_RECOND
    opcode: 0x0203
    description: "Battery reconditioning: deep discharge then pull-up (before the eclipse season)"
    target: eps
    handler: recondition
    data: {states: [{raw: 0, state: STOP}, {raw: 1, state: START}]}
    critical: true
    arm_window_s: 30
  - mnemonic: EPS_SHED_RESTORE
    opcode: 0x0204
    description: "Reconnect a line the undervoltage protection shed (data word = group from 1)"
    target: eps
    handler: shed_restore
    data: {range: [1, 4]}
  - mnemonic: THM_HTR_ENA
    opcode: 0x0210
    description: Enable a heater (data word = heater number from 1)
    target: thermal
    handler: heater_enable
    data: {range: [1, 16]}
  - mnemonic: THM_HTR_DIS
    opcode: 0x0211
    description: Disable a heater (data word = heater number from 1)
    target: thermal
    handler: heater_disable
    data: {range: [1, 16]}
  - mnemonic: THM_HCU_ENA
    opcode: 0x0212
    description: Enable a heater control unit (data word = HCU number from 1)
    target: thermal
    handler: hcu_enable
    data: {range: [1, 4]}
  - mnemonic: THM_HCU_DIS
    opcode: 0x0213
    description: Disable a heater control unit (data word = HCU number from 1)
    target: thermal
    handler: hcu_disable
    data: {range: [1, 4]}
  - mnemonic: TCRS_ON
    opcode: 0x0220
    description: Switch a TC&R unit on (data word = unit number from 1)
    target: tcrs
    handler: unit_on
    data: {range: [1, 16]}
  - mnemonic: TCRS_OFF
    opcode: 0x0221
    description: Switch a TC&R unit off (data word = unit number from 1)
    target: tcrs
    handler: unit_off
    data: {range: [1, 16]}
  - mnemonic: PLD_RX_ON
    opcode: 0x0230
    description: Switch a payload receiver on (data word = receiver number)
    target: payload
    handler: rx_on
    data: {range: [1, 4]}
  - mnemonic: PLD_RX_OFF
    opcode: 0x0231
    description: Switch a payload receiver off (data word = receiver number)
    target: payload
    handler: rx_off
    data: {range: [1, 4]}
  - mnemonic: PLD_TWTA_ON
    opcode: 0x0232
    description: Switch a channel's TWTA on (data word = channel number)
    target: payload
    handler: twta_on
    data: {range: [1, 12]}
  - mnemonic: PLD_TWTA_OFF
    opcode: 0x0233
    description: Switch a channel's TWTA off; resets a trip (data word = channel number)
    target: payload
    handler: twta_off
    data: {range: [1, 12]}
  - mnemonic: PLD_GAIN
    opcode: 0x0234
    description: Set a channel's gain step (data word = 16 x channel + step)
    target: payload
    handler: gain
    data: {range: [16, 207]}

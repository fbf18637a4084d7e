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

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

# Test database for the XTCE export: every data word kind and a critical command.
spacecraft: xtce-test
apid: 1000
commands:
  - mnemonic: PING
    opcode: 1
    target: tmtc
    handler: noop
  - mnemonic: ARM
    opcode: 2
    target: tmtc
    handler: arm
    data: {range: [1, 65535]}
  - mnemonic: SET_ANGLE
    opcode: 0x100
    description: Set an angle & check its "escaping"
    target: aocs
    handler: set_angle
    data: {range: [-10, 10], poly: [-10, 0.001], unit: deg}
    verify: {param: ANGLE, expect: data}
  - mnemonic: SWITCH_SET
    opcode: 0x101
    target: eps
    handler: switch
    data: {states: [{raw: 0, state: OFF}, {raw: 1, state: ON}]}
    critical: true
    arm_window_s: 10
    verify: {param: SWITCH, expect: ON}

# The default recording profile of artss-geo: what an analyst needs from a pass or a batch run,
# at a small fraction of the full rate (docs/operations.md, "Recording profiles").
# Rules are tried in order; the first whose pattern matches an entry decides.
#   record: model   every write of the entry (its model's rate)
#   record: every   its value at every multiple of period_s of simulation time
#   record: change  its value when it differs from the last one recorded by more than deadband
#                   (0: any change), checked at every write, or every period_s when given
#   record: off     not recorded
# Every TM packet, telecommand and event is recorded whatever the profile says.
name: default
description: >-
  Every TM packet; attitude, rates, wheel speeds and momentum at 1 Hz; orbit at 0.1 Hz; every
  other entry at its model's own period, stored when it changes (lossless at that rate).
rules:
  # Simulation time is the row's time already.
  - {match: "SIM.TIME", record: "off"}
  - {match: "SIM.TICKS", record: "off"}
  - {match: "SIM.*", record: change, period_s: 0.25}
  # The TM/TC service's counters change on telecommands and frames; checked at the 4 Hz
  # subsystem tick, when telecommands execute.
  - {match: "TC.*", record: change, period_s: 0.25}
  - {match: "TM.*", record: change, period_s: 0.25}
  # Flight dynamics (100 Hz attitude, 10 Hz orbit): discrete states when they change,
  - {match: "FDM.MWA?_PIVOT", record: change}
  - {match: "FDM.ILLUM", record: change}
  - {match: "FDM.ECLIPSE", record: change}
  - {match: "FDM.MASS", record: change}
  - {match: "FDM.PROPELLANT", record: change}
  # the orbit every 10 s,
  - {match: "FDM.[RV]_ECI_?", record: every, period_s: 10}
  - {match: "FDM.SMA", record: every, period_s: 10}
  - {match: "FDM.ECC", record: every, period_s: 10}
  - {match: "FDM.INC", record: every, period_s: 10}
  - {match: "FDM.RAAN", record: every, period_s: 10}
  - {match: "FDM.AOP", record: every, period_s: 10}
  - {match: "FDM.TA", record: every, period_s: 10}
  - {match: "FDM.LON", record: every, period_s: 10}
  - {match: "FDM.LAT", record: every, period_s: 10}
  - {match: "FDM.ALT", record: every, period_s: 10}
  # and attitude, body rates, wheel speeds, momentum and the sensor-frame vectors at 1 Hz.
  - {match: "FDM.*", record: every, period_s: 1}
  # The sun sensor's output follows the spin (100 Hz): once a second, when it changed.
  - {match: "SSA.*", record: change, period_s: 1}
  # Everything else (sensors, control electronics, actuators, power, thermal, TC&R, payload):
  # at its model's own period (0.25 s or 2 s), stored when it changes.
  - {match: "*", record: change}

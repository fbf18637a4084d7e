# An example campaign (docs/campaigns.md): two procedures against the AOCS anomalies that matter
# on station, over five scenario seeds, with Earth-sensor bias and initial-roll dispersions.
name: aocs-anomalies
seed: 2027                 # the campaign seed: every dispersion sample follows from it and the run id
seeds: {from: 1, count: 5} # scenario seeds 1..5 (each model's noise)
until: 150                 # simulated seconds per run
timeout: 120               # wall-clock seconds before a run is killed as hung
scenarios: [default]
procedures:
  - procedures/attitude-hold.evt
  - procedures/noop.evt
anomalies:
  - name: nominal
  - name: esa-bias
    inject:
      - {at: 20, anomaly: esa.bias, args: [roll_deg=0.5]}
  - name: wheel-friction
    inject:
      - {at: 5, anomaly: mwa.friction_increase, args: [wheel=1, factor=20]}
dispersions:
  - {path: "spacecraft:esa.bias_roll_deg", dist: normal, mean: 0.0, sigma: 0.01}
  - {path: "spacecraft:esa.bias_pitch_deg", dist: uniform, min: -0.02, max: 0.02}
  - {path: "scenario:initial.fdm.rpy_deg[0]", dist: normal, mean: 0.0, sigma: 0.02}
collect:
  - {name: roll_end, pool: ESA.ROLL, at: end}
  - {name: roll_max, pool: ESA.ROLL, stat: max}
  - {name: pitch_min, pool: ESA.PITCH, stat: min}
  - {name: wheel_60s, pool: FDM.MWA1_SPEED, at: 60}

"""Shared helpers of the campaign system tests: a small campaign written into a temporary folder,
artss campaign run as a user runs it, and the reports read back."""
import csv
import os
import subprocess
import xml.etree.ElementTree as ET

BUILD = os.environ.get("ARTSS_BUILD", "../../build")
ARTSS = os.path.join(BUILD, "artss")

PASSING = """+1 tc TC_NOOP
wait until TC.ACC_COUNT >= 1 timeout 5
expect TC.REJ_COUNT == 0
"""
# Fails whenever the Earth-sensor bias anomaly is on (0.5 deg of roll).
ROLL = """T+30 expect ESA.ROLL > -0.2 and ESA.ROLL < 0.2
"""
# Never ends by itself: with no `until` the run goes on until its time budget kills it.
HANG = """wait until SIM.TIME < 0
"""

CAMPAIGN = """name: t
seed: 99
seeds: {{from: 1, count: {seeds}}}
{until}
timeout: {timeout}
scenarios: [default]
procedures: [{procs}]
anomalies:
  - name: nominal
  - name: esa-bias
    inject:
      - {{at: 10, anomaly: esa.bias, args: [roll_deg=0.5]}}
dispersions:
  - {{path: "spacecraft:esa.bias_roll_deg", dist: normal, mean: 0.0, sigma: 0.01}}
  - {{path: "scenario:initial.fdm.rpy_deg[0]", dist: uniform, min: -0.05, max: 0.05}}
collect:
  - {{name: roll_end, pool: ESA.ROLL, at: end}}
  - {{name: roll_max, pool: ESA.ROLL, stat: max}}
  - {{name: wheel_20s, pool: FDM.MWA1_SPEED, at: 20}}
"""


def write_campaign(d, procs=("pass", "roll"), seeds=3, until="until: 40", timeout=60):
    texts = {"pass": PASSING, "roll": ROLL, "hang": HANG}
    for p in procs:
        with open(os.path.join(d, p + ".evt"), "w") as f:
            f.write(texts[p])
    path = os.path.join(d, "c.yaml")
    with open(path, "w") as f:
        f.write(CAMPAIGN.format(seeds=seeds, until=until, timeout=timeout,
                                procs=", ".join(p + ".evt" for p in procs)))
    return path


def campaign(*args, **kw):
    return subprocess.run([ARTSS, "campaign", *args], capture_output=True, text=True,
                          timeout=kw.get("timeout", 300))


def rows(out):
    with open(os.path.join(out, "results.csv")) as f:
        return {r["id"]: r for r in csv.DictReader(f)}


def values(out):
    """Per run: status and the collected values, as text (each %.17g: the same double)."""
    keep = ("status", "roll_end", "roll_max", "wheel_20s",
            "spacecraft:esa.bias_roll_deg", "scenario:initial.fdm.rpy_deg[0]")
    return {k: tuple(r[c] for c in keep) for k, r in rows(out).items()}


def junit(out):
    return ET.parse(os.path.join(out, "junit.xml")).getroot()

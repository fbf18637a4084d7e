#!/usr/bin/env python3
"""LEOP benchmark: `artss run` of the nominal procedure (procedures/leop/nominal.evt on
data/scenarios/leop.yaml) at maximum speed, and the spinning transfer orbit alone (--until, no
event file work beyond the separation configuration), each ROUNDS times alternated so both see the
same machine load. Prints wall time, simulated days per wall second and the load average.

usage: bench/bench_leop.py [BUILD] [ROUNDS]"""
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
ROUNDS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
ARTSS = os.path.join(BUILD, "artss")
SCEN = os.path.join(ROOT, "data/scenarios/leop.yaml")
LINE = re.compile(r"simulated ([0-9.]+) s in ([0-9.]+) s of wall time")


def run(args):
    t0 = time.monotonic()
    r = subprocess.run([ARTSS, "run", "--data-dir", os.path.join(ROOT, "data"), "--scenario", SCEN]
                       + args, capture_output=True, text=True)
    wall = time.monotonic() - t0
    m = LINE.search(r.stdout)
    if r.returncode != 0 or not m:
        sys.exit("artss run failed: %s%s" % (r.stdout[-2000:], r.stderr))
    return float(m.group(1)), wall


def main():
    with tempfile.NamedTemporaryFile("w", suffix=".evt", delete=False) as f:
        f.write("T+5 tc ACE_POWER OFF\n+1 tc MWA1_POWER OFF\n+1 tc RYT_POWER OFF\n")
        spin_evt = f.name
    cases = [("nominal LEOP (injection to the 116 deg E slot)",
              ["--events", os.path.join(ROOT, "procedures/leop/nominal.evt")]),
             ("spinning transfer orbit, 12 h", ["--events", spin_evt, "--until", "43200"])]
    res = {name: [] for name, _ in cases}
    for _ in range(ROUNDS):
        for name, args in cases:
            res[name].append(run(args))
    os.unlink(spin_evt)
    for name, runs in res.items():
        for sim, wall in runs:
            print("%-46s %9.0f s simulated in %6.2f s wall: %6.3f simulated days per wall s"
                  % (name, sim, wall, sim / 86400.0 / wall))
    print("load average:", " ".join("%.2f" % x for x in os.getloadavg()))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""bench_campaign: artss campaign's parallel efficiency and its overhead per run.

(a) Runs per hour of a one-day on-station procedure (the default scenario, 86,400 simulated
    seconds, the attitude-hold checks), N runs with 1 and then 2 local workers in one
    invocation: parallel efficiency = (rate with 2) / (2 x rate with 1).
(b) Overhead per run: a campaign of M one-tick runs with 1 worker; the campaign's wall time per
    run minus each run's own wall time (as the run measured it: building the simulator, the
    run, the result file) is what the campaign adds (process start, loading the campaign file,
    scheduling). The same one-tick run through `artss run` is shown beside it.
Usage: bench_campaign.py BUILD [N_DAY_RUNS] [M_SHORT_RUNS]"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build"
NDAY = int(sys.argv[2]) if len(sys.argv) > 2 else 4
NSHORT = int(sys.argv[3]) if len(sys.argv) > 3 else 100
ARTSS = os.path.join(BUILD, "artss")
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")

PROC = """T+10 expect ESA.VALID == 1
T+86000 expect ESA.ROLL > -0.2 and ESA.ROLL < 0.2
"""


def campaign(d, name, seeds, until, jobs):
    path = os.path.join(d, name + ".yaml")
    with open(path, "w") as f:
        f.write("name: %s\nseeds: {from: 1, count: %d}\nuntil: %s\ntimeout: 3600\n"
                "scenarios: [default]\nprocedures: [p.evt]\n"
                "dispersions:\n  - {path: \"spacecraft:esa.bias_roll_deg\", dist: normal, "
                "mean: 0, sigma: 0.01}\n" % (name, seeds, until))
    out = os.path.join(d, name + "-out")
    t0 = time.monotonic()
    r = subprocess.run([ARTSS, "campaign", path, "-j", str(jobs), "-o", out, "--data-dir", DATA],
                       capture_output=True, text=True)
    wall = time.monotonic() - t0
    if r.returncode not in (0, 1):
        sys.exit("campaign failed: " + r.stderr)
    own = 0.0
    for f in os.listdir(os.path.join(out, "runs")):
        if f.endswith(".result"):
            for line in open(os.path.join(out, "runs", f)):
                if line.startswith("wall_s "):
                    own += float(line.split()[1])
    return wall, own


def main():
    d = tempfile.mkdtemp(prefix="artss-bench-camp-")
    try:
        with open(os.path.join(d, "p.evt"), "w") as f:
            f.write(PROC)
        print("load before: " + open("/proc/loadavg").read().strip())
        w1, _ = campaign(d, "day1", NDAY, 86400, 1)
        w2, _ = campaign(d, "day2", NDAY, 86400, 2)
        r1, r2 = NDAY / w1 * 3600, NDAY / w2 * 3600
        print("(a) %d one-day runs: 1 worker %.1f s (%.0f runs/h), 2 workers %.1f s (%.0f runs/h)"
              % (NDAY, w1, r1, w2, r2))
        print("    parallel efficiency 1 -> 2 workers: %.1f %% (target above 90 %%)"
              % (100 * r2 / (2 * r1)))
        ws, own = campaign(d, "short", NSHORT, 0.01, 1)
        print("(b) %d one-tick runs, 1 worker: %.2f s, %.1f ms per run, of which the runs' own "
              "%.1f ms: overhead %.1f ms per run (target under 50 ms)"
              % (NSHORT, ws, 1000 * ws / NSHORT, 1000 * own / NSHORT,
                 1000 * (ws - own) / NSHORT))
        t0 = time.monotonic()
        for _ in range(10):
            subprocess.run([ARTSS, "run", "--events", os.path.join(d, "p.evt"), "--until", "0.01",
                            "--data-dir", DATA], capture_output=True)
        print("    the same run through artss run: %.1f ms each (10 runs)"
              % (100 * (time.monotonic() - t0)))
        print("load after: " + open("/proc/loadavg").read().strip())
    finally:
        shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    main()

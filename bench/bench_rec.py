#!/usr/bin/env python3
"""Recording benchmark (issue 14), on the real binaries.

(a) `artss run --until SPAN` at max speed without recording and with `--record` (default
    profile), alternated ROUNDS times in one run: wall and CPU time of each, the slowdown ratio
    (target: at most 10 %), and that nothing was lost (the recording holds FDM.ROLL at every whole
    second and every TM packet, seq 1..N, one per 2 s);
(b) bytes per simulated day of the default profile (and of the full profile, from a shorter run);
(c) the interactive simulator at 1x recording every entry at its model's rate (profile `full`)
    for SECONDS, against the same without recording: late ticks and CPU load from `status`, the
    recorder's waits, and that every FDM.ROLL write (100 Hz) was recorded without a gap.
Prints the load average: these figures are measured on a shared machine.

usage: bench/bench_rec.py [BUILD] [SPAN_S] [ROUNDS] [SECONDS]"""
import os
import resource
import sqlite3
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "../build")
SPAN = int(sys.argv[2]) if len(sys.argv) > 2 else 36000
ROUNDS = int(sys.argv[3]) if len(sys.argv) > 3 else 5
SECONDS = int(sys.argv[4]) if len(sys.argv) > 4 else 30
ARTSS = os.path.join(BUILD, "artss")
DATA = os.path.join(HERE, "../data")
sys.path.insert(0, os.path.join(HERE, "../tests/system"))
os.environ["ARTSS_BUILD"] = BUILD
os.environ["ARTSS_DATA_DIR"] = DATA
from artss_harness import Artss  # noqa: E402

tmp = tempfile.mkdtemp(prefix="bench-rec-")


def timed(args):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    subprocess.run([ARTSS, "run", "--data-dir", DATA] + args, check=True,
                   stdout=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def size(db):
    con = sqlite3.connect(db)
    n = con.execute("PRAGMA page_count").fetchone()[0] * con.execute("PRAGMA page_size").fetchone()[0]
    con.close()
    return n


def check_complete(db, span):
    con = sqlite3.connect(db)
    roll = [r[0] for r in con.execute("SELECT t_ns FROM sample WHERE name='FDM.ROLL' ORDER BY t_ns")]
    seqs = [r[0] for r in con.execute("SELECT seq FROM tm ORDER BY seq")]
    n = con.execute("SELECT sum(n) FROM block").fetchone()[0]
    con.close()
    assert roll == [k * 10**9 for k in range(span + 1)], "FDM.ROLL samples missing"
    assert seqs == list(range(1, span // 2 + 1)), "TM packets missing"
    return n


print("load average before: %.2f %.2f %.2f" % os.getloadavg())
plain, rec = [], []
for k in range(ROUNDS):
    plain.append(timed(["--until", str(SPAN)]))
    db = os.path.join(tmp, "r%d.db" % k)
    rec.append(timed(["--until", str(SPAN), "--record", db]))
    nsamples = check_complete(db, SPAN)
    nbytes = size(db)
    os.remove(db)
best = lambda xs, i: min(x[i] for x in xs)  # noqa: E731
print("(a) %d s simulated, best of %d alternated runs:" % (SPAN, ROUNDS))
print("    without recording: %.2f s wall (%.0fx), %.2f s CPU" %
      (best(plain, 0), SPAN / best(plain, 0), best(plain, 1)))
print("    with --record:     %.2f s wall (%.0fx), %.2f s CPU" %
      (best(rec, 0), SPAN / best(rec, 0), best(rec, 1)))
print("    slowdown (wall, best against best): %+.1f %%; every run complete (FDM.ROLL every "
      "second, every TM packet)" % (100 * (best(rec, 0) / best(plain, 0) - 1)))
print("    medians: %.2f s against %.2f s wall" %
      (sorted(x[0] for x in rec)[ROUNDS // 2], sorted(x[0] for x in plain)[ROUNDS // 2]))
print("(b) default profile: %d samples, %.1f MB for %d s: %.1f MB per simulated day "
      "(%.1f bytes per sample with the TM packets)" %
      (nsamples, nbytes / 1e6, SPAN, nbytes / 1e6 * 86400 / SPAN, nbytes / nsamples))
full = os.path.join(tmp, "full.db")
timed(["--until", "600", "--record", full, "--profile", "full"])
print("    full profile: %.1f MB for 600 s: %.0f MB per simulated day" %
      (size(full) / 1e6, size(full) / 1e6 * 144))


def interactive(record):
    a = Artss("--speed", "1")
    c = a.client()
    db = os.path.join(tmp, "i.db")
    if record:
        c.ok("record start --profile full --file " + db)
    t0 = c.value("SIM.TIME")
    time.sleep(SECONDS)
    st = c.ok("status")
    rec_line = st.field("recording") if record else ""
    if record:
        c.ok("record stop")
    c.close()
    a.stop()
    out = {"late": st.field("late_ticks"), "load": st.field("cpu_load_pct"), "rec": rec_line,
           "t0": t0}
    if record:
        con = sqlite3.connect(db)
        t = [r[0] for r in con.execute("SELECT t_ns FROM sample WHERE name='FDM.ROLL' "
                                       "ORDER BY t_ns")]
        out["roll"] = (len(t), all(b - a == 10**7 for a, b in zip(t, t[1:])))
        con.close()
        os.remove(db)
    return out


print("(c) interactive at 1x for %d s, every entry at its model's rate:" % SECONDS)
for k in range(2):
    for record in (False, True):
        r = interactive(record)
        print("    %s: late_ticks %s, cpu_load_pct %s%s" %
              ("recording" if record else "no recording", r["late"], r["load"],
               "\n      " + r["rec"] if record else ""))
        if record:
            print("      FDM.ROLL: %d samples, every 10 ms without a gap: %s" % r["roll"])
print("load average after: %.2f %.2f %.2f" % os.getloadavg())

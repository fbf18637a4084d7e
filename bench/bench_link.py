#!/usr/bin/env python3
"""TTC link benchmark: the real artss at max speed with N ground clients (default 10) reading the
telemetry port. Prints minor frames per wall second delivered to each client, packets lost to
slow clients, the simulation speed and the simulation thread's CPU load.
    bench/bench_link.py [BUILD_DIR] [CLIENTS] [SECONDS]"""
import os
import re
import selectors
import socket
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../tests/system"))
os.environ.setdefault("ARTSS_BUILD", sys.argv[1] if len(sys.argv) > 1 else "build")
from artss_harness import Artss  # noqa: E402

clients = int(sys.argv[2]) if len(sys.argv) > 2 else 10
seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0

sim = Artss("--speed", "max")
try:
    ctl = sim.client()
    sel = selectors.DefaultSelector()
    got = {}
    for _ in range(clients):
        s = socket.create_connection(("127.0.0.1", sim.tm_port))
        s.setblocking(False)
        sel.register(s, selectors.EVENT_READ)
        got[s] = 0
    t0 = float(ctl.ok("status").field("elapsed_s"))
    w0 = time.monotonic()
    while time.monotonic() - w0 < seconds:
        for key, _ in sel.select(timeout=0.1):
            try:
                got[key.fileobj] += len(key.fileobj.recv(1 << 20))
            except BlockingIOError:
                pass
    w1 = time.monotonic()
    st = ctl.ok("status")
    t1 = float(st.field("elapsed_s"))
    load = st.field("cpu_load_pct").split()[0]
    log = ctl.ok("log --last 4000 --severity warning").lines
    drops = [int(m.group(1)) for l in log for m in [re.search(r"(\d+) telemetry packets dropped", l)] if m]
    frames = [b / 270.0 / (w1 - w0) for b in got.values()]
    print("TTC link at max speed, %d telemetry clients, %.1f s:" % (clients, w1 - w0))
    print("  simulation speed %.0f simulated s per wall s (sim thread CPU %s %%)"
          % ((t1 - t0) / (w1 - w0), load))
    print("  minor frames generated %.0f per wall s" % ((t1 - t0) / 2.0 / (w1 - w0)))
    print("  delivered per client: min %.0f, max %.0f frames per wall s" % (min(frames), max(frames)))
    print("  drop warnings logged: %d (largest count %d)" % (len(drops), max(drops) if drops else 0))
    for s in got:
        s.close()
    ctl.close()
finally:
    sim.stop()

#!/usr/bin/env python3
"""TTC link benchmark: the real artss at max speed with N ground clients (default 10) reading the
telemetry port, for the packet profile (scenario default) and the CCSDS frame profile (scenario
ccsds: 1115-octet TM frames, PUS reports), alternated in one run so that both see the same
machine load. Prints per profile the simulation speed, the simulation thread's CPU load, what
each client received, drops, and the ratio of the two speeds.
    bench/bench_link.py [BUILD_DIR] [CLIENTS] [SECONDS] [ROUNDS]"""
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
rounds = int(sys.argv[4]) if len(sys.argv) > 4 else 2


def run(scenario):
    sim = Artss("--speed", "max", scenario=scenario)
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
        drops = [int(m.group(1)) for l in log
                 for m in [re.search(r"(\d+) telemetry (?:packets|frames) dropped", l)] if m]
        for s in got:
            s.close()
        ctl.close()
        mbs = [b / 1e6 / (w1 - w0) for b in got.values()]
        return (t1 - t0) / (w1 - w0), load, min(mbs), max(mbs), max(drops) if drops else 0
    finally:
        sim.stop()


print("TTC link at max speed, %d telemetry clients, %.0f s a run, %d rounds (load %s):"
      % (clients, seconds, rounds, open("/proc/loadavg").read().split()[0]))
speeds = {"default": [], "ccsds": []}
for r in range(rounds):
    for scen in ("default", "ccsds"):
        speed, load, lo, hi, drop = run(scen)
        speeds[scen].append(speed)
        print("  %-8s %8.0f simulated s per wall s (sim thread CPU %s %%), each client %.2f to "
              "%.2f MB/s, largest drop count %d" % (scen, speed, load, lo, hi, drop))
ratio = sum(speeds["ccsds"]) / sum(speeds["default"])
print("  framed link (ccsds) / packet link: %.2f of the packet link's speed" % ratio)

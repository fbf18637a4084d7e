"""Helpers for the EPS/thermal/payload system tests: the shared harness (tests/system) plus
running the real artss at max speed to a simulation time."""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "system"))
from artss_harness import Artss, BUILD, Client, DATA, status  # noqa: E402,F401


def values(client, *names):
    r = client.ok("get " + " ".join(names))
    out = {}
    for line in r.lines:
        parts = line.split()
        out[parts[0]] = float(parts[1])
    return out


def sim_time(client):
    return values(client, "SIM.TIME")["SIM.TIME"]


def command(client, *tcs):
    """Sends telecommands (they need a running simulator) and runs ~3.5 s of simulation at 10x
    so that they execute (next 250 ms subsystem tick) and the 2 s models publish their effect,
    then pauses. Starts the simulation if it is not yet."""
    client.ok("speed 10")
    st = status(client).field("state")
    if st != "running":
        client.ok("continue" if st == "paused" else "start")
    for t in tcs:
        client.ok("tc " + t)
    time.sleep(0.35)
    client.ok("pause")


start_with = command


def run_until(client, t_s, sample=None, names=(), timeout=120, speed="max"):
    """Runs at SPEED (default max) until SIM.TIME >= t_s, then pauses. sample(dict) sees every
    poll; how many polls fall in a span depends on the speed, so a test that needs many samples
    runs that span slower."""
    client.ok("speed " + speed)
    st = status(client).field("state")
    if st != "running":
        client.ok("continue" if st == "paused" else "start")
    # A hang guard, not a speed bound: how fast simulated time goes depends on the build and on
    # what else the machine runs (bench/ measures it), so the test fails only when simulated
    # time stands still for TIMEOUT seconds of wall time.
    last_t, last_progress = -1.0, time.time()
    while True:
        v = values(client, "SIM.TIME", *names)
        if sample is not None:
            sample(v)
        if v["SIM.TIME"] >= t_s:
            client.ok("pause")
            return values(client, "SIM.TIME", *names)
        if v["SIM.TIME"] > last_t:
            last_t, last_progress = v["SIM.TIME"], time.time()
        assert time.time() - last_progress < timeout, \
            "simulated time stood still at %g s for %g s (wanted %g s)" % (last_t, timeout, t_s)
        time.sleep(0.002)

"""AOCS system tests: the real artss binary with the real spacecraft files, driven over its
control port. 24 simulated hours of normal-mode control on station at max speed (SRP, sensor
noise, the March eclipse season), the eleven-second timer and the EHT enable logic through real
telecommands, and anomalies through `anomaly inject`."""
import os
import sys
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "system"))
from artss_harness import Artss, run_batch  # noqa: E402


def values(c, *names):
    r = c.ok("get " + " ".join(names))
    out = {}
    for line in r.lines:
        parts = line.split()
        out[parts[0]] = float(parts[1])
    return out


# 24 simulated hours in the optimised build. Under the sanitizers, where every instruction costs
# several times more, 6 hours: the same checks (they hold at every sample after the 30-minute
# capture), a quarter of the work, so the test fits its timeout on a loaded machine. No wall-time
# bound here: ctest's TIMEOUT guards against a hang, bench/ measures the speed.
SPAN_S = 6 * 3600.0 if os.environ.get("ARTSS_SANITIZED") == "1" else 86400.0


class NormalMode24h(unittest.TestCase):
    def test_24h_on_station(self):
        sim = Artss()
        c = sim.client()
        try:
            c.ok("speed max")
            names = ("SIM.TIME", "FDM.ROLL", "FDM.PITCH", "FDM.YAW", "FDM.MWA1_SPEED")
            ext = {n: [1e9, -1e9] for n in names[1:]}
            n = 0
            t0 = time.time()
            while True:
                v = values(c, *names)
                if v["SIM.TIME"] >= SPAN_S:
                    break
                # Convergence: the first 30 minutes are the capture from the initial attitude.
                if v["SIM.TIME"] >= 1800.0:
                    n += 1
                    for k in ext:
                        ext[k][0] = min(ext[k][0], v[k])
                        ext[k][1] = max(ext[k][1], v[k])
                time.sleep(0.001)  # leave the simulator its lock most of the time
            c.ok("pause")
            wall = time.time() - t0
            print("\n%.0f h in %.1f s wall (%.0fx), %d samples: roll %.4f..%.4f pitch %.4f..%.4f "
                  "yaw %.4f..%.4f deg, wheel %.1f..%.1f rpm"
                  % (SPAN_S / 3600, wall, SPAN_S / wall, n, *ext["FDM.ROLL"], *ext["FDM.PITCH"], *ext["FDM.YAW"],
                     *ext["FDM.MWA1_SPEED"]))
            # Samples are wherever the control port's `get` lands (thousands over the day), not
            # every tick; the C test of the same loop (test_aocs_units setup) is continuous.
            self.assertGreater(n, 500)
            for k in ("FDM.ROLL", "FDM.PITCH"):
                self.assertLess(max(abs(x) for x in ext[k]), 0.05, k)
            self.assertLess(max(abs(x) for x in ext["FDM.YAW"]), 0.3)
            # The ACE's demand range (ace.wheel_min_rpm .. wheel_max_rpm).
            self.assertGreater(ext["FDM.MWA1_SPEED"][0], 4000.0)
            self.assertLess(ext["FDM.MWA1_SPEED"][1], 6000.0)
        finally:
            c.close()
            sim.stop()


class Propulsion(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss()
        cls.c = cls.sim.client()
        cls.c.ok("speed 2")  # fine enough polling in simulated time, even on a busy machine

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def fire_and_time(self, wait_s):
        """REA 5 fired by telecommand; returns (first sample seen off, last sample seen on) in
        simulated seconds after the command, or (None, ...) if it did not end."""
        t_cmd = values(self.c, "SIM.TIME")["SIM.TIME"]
        self.c.ok("tc REA_FIRE 5")
        seen_on = last_on = None
        deadline = time.time() + wait_s / 2.0 + 5
        while time.time() < deadline:
            v = values(self.c, "SIM.TIME", "CPS.REA_MASK")
            if int(v["CPS.REA_MASK"]) & 16:
                seen_on = seen_on or v["SIM.TIME"]
                last_on = v["SIM.TIME"]
            elif seen_on is not None:
                return v["SIM.TIME"] - t_cmd, last_on - t_cmd
            if v["SIM.TIME"] - t_cmd > wait_s:
                break
            time.sleep(0.02)
        return None, seen_on

    def test_eleven_second_timer_ends_ground_firing(self):
        stop, seen = self.fire_and_time(30.0)
        self.assertIsNotNone(seen, "REA 5 never fired")
        # Executed on the next 250 ms tick (<= 0.25 s after the command), ended 11 s later.
        # SIM.TIME is written every 250 ms, so each reading (t_cmd included) lags the true time
        # by up to 0.25 s: firing seen at most 11.25 + 0.25 s after t_cmd, off at least
        # 11 - 0.25 s after it; the port is polled every ~0.2-0.5 s of simulated time.
        self.assertIsNotNone(stop, "firing not ended")
        self.assertLessEqual(seen, 11.51)
        self.assertGreaterEqual(stop, 10.75)
        self.assertLess(stop - seen, 1.0)

    def test_timer_failure_keeps_firing(self):
        self.c.ok("anomaly inject cps.timer_failure")
        self.assertIn("cps.timer_failure", "\n".join(self.c.ok("status").lines))
        try:
            stop, seen = self.fire_and_time(20.0)
            self.assertIsNotNone(seen)
            self.assertIsNone(stop, "a failed timer ended the firing")
        finally:
            self.c.ok("anomaly clear cps.timer_failure")
            self.c.ok("tc REA_STOP 0")

    def test_eht_pair_not_enabled_does_nothing(self):
        before = values(self.c, "CPS.EHT_REJECTS")["CPS.EHT_REJECTS"]
        self.c.ok("tc EHT_FIRE 1")
        time.sleep(0.5)  # 5 s of simulation
        v = values(self.c, "CPS.EHT_MASK", "CPS.EHT_REJECTS", "CPS.FORCE_B_Y")
        self.c.ok("tc EHT_STOP")
        self.assertEqual(v["CPS.EHT_MASK"], 0.0)
        self.assertEqual(v["CPS.FORCE_B_Y"], 0.0)
        self.assertEqual(v["CPS.EHT_REJECTS"], before + 1)
        with open(self.sim.log) as f:
            self.assertIn("not enabled by the ECA", f.read())


class ScheduledAnomaly(unittest.TestCase):
    """An anomaly scheduled in an event file takes effect at its time (docs/event-files.md)."""

    def test_esa_loss_of_earth_at_its_time(self):
        events = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "esa_loss.evt")
        p = run_batch("--scenario", "default", "--events", events, "--until", "240")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        # Every expectation held: the sensor valid before, invalid within 0.5 s of the injection
        # at 100 s and still at 160 s, valid again within 0.5 s of the clear at 200 s.
        self.assertRegex(p.stdout, r"5 passed, 0 failed")


if __name__ == "__main__":
    unittest.main()

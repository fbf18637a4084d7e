"""System tests of the launch and early orbit phase on the real artss, headless: the nominal
procedure (procedures/leop/nominal.evt, injection to normal mode and on to the 116 deg E slot)
and the contingency procedures pass on data/scenarios/leop.yaml; two runs of it give the same
telemetry byte for byte; runs restored from snapshots taken in the spinning transfer orbit, in
the middle of the AKM burn and in the drift to the slot continue exactly as the uninterrupted
ones; an AKM fire before the authorised apogee is accepted by the telecommand chain but not
executed by the motor, and logged."""
import math
import os
import re
import sqlite3
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../system"))
from artss_harness import ScratchCase, run_batch  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../..")
SCENARIO = os.path.join(ROOT, "data/scenarios/leop.yaml")
NOMINAL = os.path.join(ROOT, "procedures/leop/nominal.evt")


class LeopSystem(ScratchCase):
    prefix = "artss-leop-"

    def test_nominal_passes_twice_identically_and_restores_in_the_drift(self):
        # Run 0 saves a snapshot in the drift to the slot (between the burns A2 and B1, which
        # changes no telemetry), run 1 is the procedure as it is, run 2 restores the snapshot
        # and flies the rest of the procedure from there.
        with open(NOMINAL) as f:
            lines = f.read().split("\n")
        lines = [("include " + os.path.join(os.path.dirname(NOMINAL), ln.split()[1]))
                 if ln.startswith("include ") else ln for ln in lines]
        cal = [i for i, ln in enumerate(lines) if ln.endswith(" tc ACE_CAL_START")]
        self.assertEqual(len(cal), 4, "four E/W burns, each after a calibration")
        snap = self.path("drift.snap")
        t_save = 180000
        saving = lines[:cal[2]] + ["T+%d save %s" % (t_save, snap)] + lines[cal[2]:]
        events = [self.write("nominal_save.evt", "\n".join(saving)), NOMINAL,
                  self.write("rest.evt", "\n".join(["restore " + snap] + lines[cal[2]:]))]
        dbs = []
        for k, ev in enumerate(events):
            dbs.append(self.path("nominal%d.db" % k))
            r = run_batch("--scenario", SCENARIO, "--events", ev, "--record", dbs[-1],
                          timeout=1200)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn(" 0 failed", r.stdout)
            self.assertIn("PASS", r.stdout)
            # The procedure's end: in the box it states, on the slot in normal mode.
            self.assertIn("expect FDM.LON > 115.9 and FDM.LON < 116.1", r.stdout)
            self.assertIn("expect ACE.MODE == 0 and ESA.VALID == 1", r.stdout)
            if k < 2:
                # The ACE handed over to normal mode by itself, and normal mode holds the Earth.
                self.assertIn("expect ACE.ACQ_STATE == 3", r.stdout)
                self.assertIn("expect FDM.PITCH > -0.3 and FDM.PITCH < 0.3", r.stdout)
            if k == 1:
                self.check_drift_physics(r.stdout, "\n".join(lines))
        a, b = self.tm(dbs[0]), self.tm(dbs[1])
        # A minor frame every 2 s over the 300,000 s from injection to the end on the slot.
        self.assertGreaterEqual(len(a), 149000)
        self.assertEqual(a, b)
        c = self.tm(dbs[2])
        self.assertGreaterEqual(len(c), 59000)
        self.assertEqual(self.tm(dbs[1], t_save * 10**9), c)

    def check_drift_physics(self, out, proc):
        """The station acquisition's telemetry against the theory, independently of the
        planner: each E/W burn's change of semi-major axis against 2 dv / n with dv = F t / m
        (the pair's 20 N, the firing time the procedure commands, the mass from telemetry less
        the hydrazine at 220 s), and the drift rate measured between the burns A2 and B1 against
        -1.5 n (a - a_s) / a_s with a from telemetry."""
        n, a_s, f, mdot = 7.2921150e-5, 42166.26, 20.0, 20.0 / (220.0 * 9.80665)
        checks = []  # (the first entry the expectation names, time, the values it read)
        for name, t, vals in re.findall(r"PASS  \S*nominal\.evt:\d+: expect (\S+) .*?"
                                        r"\(t=([0-9.]+) s: (.*)\)$", out, re.M):
            checks.append((name, float(t), dict(re.findall(r"(\S+?)=([-0-9.e]+)", vals))))
        sma = [(t, float(v["FDM.SMA"]), v.get("FDM.MASS")) for name, t, v in checks
               if name == "FDM.SMA"]
        lon = [(t, float(v["FDM.LON"])) for name, t, v in checks if name == "FDM.LON"]
        stops = [float(x) for x in re.findall(r"^T\+([0-9.]+) tc REA_STOP 0$", proc, re.M)]
        self.assertEqual(len(stops), 4)
        t_state = max(t for t, _, m in sma if m)
        mass = [float(m) for t, _, m in sma if m][0]
        a_before = [v for t, v, _ in sma if t == t_state][0]
        starts = [t for t, _ in lon if t_state < t < stops[-1]]
        self.assertEqual(len(starts), 4)
        signs = [1, 1, -1, -1]  # east pair twice, then the west pair
        for k in range(4):
            dur = stops[k] - starts[k]
            dv = f * dur / (mass - mdot * dur / 2.0)
            mass -= mdot * dur
            a_after = [v for t, v, _ in sma if stops[k] < t < stops[k] + 120][0]
            # 2 km: the Moon's and the Sun's short-period terms in each osculating value (~1 km),
            # the telecommands' 0.25 s steps and the ACE's pulses (< 0.1 km).
            self.assertAlmostEqual(a_after - a_before, signs[k] * 2.0 * dv / n * 1e-3, delta=2.0,
                                   msg="burn %d" % (k + 1))
            if k == 1:
                a_drift = a_after
            a_before = a_after
        # The drift between the starts of A2 and B1 (both half a burn before a perigee: the
        # true longitude is the mean one there within 2 e sin(n t / 2), e < 0.001, 0.0005 deg).
        # 2 %: ~1 km of short-period terms in the one osculating a of 106 km above synchronous
        # (1 %), A2's 100 s of burn inside the day (0.1 %), margin.
        (t0, l0), (t1, l1) = [x for x in lon if x[0] in (starts[1], starts[2])]
        measured = (l1 - l0) / (t1 - t0) * 86400.0
        theory = -1.5 * math.degrees(n) * 86400.0 * (a_drift - a_s) / a_s
        self.assertAlmostEqual(measured / theory, 1.0, delta=0.02)

    def test_contingencies_pass(self):
        for name, scen in (("contingency_ssa_head", "leop"),
                           ("contingency_akm_underperformance", "leop"),
                           ("contingency_rea_failure", "leop"),
                           ("contingency_low_apogee", "leop_low_apogee"),
                           ("contingency_earth_acquisition", "leop_acquisition")):
            ev = os.path.join(ROOT, "procedures/leop/%s.evt" % name)
            sc = os.path.join(ROOT, "data/scenarios/%s.yaml" % scen)
            r = run_batch("--scenario", sc, "--events", ev, timeout=1200)
            self.assertEqual(r.returncode, 0, name + ": " + r.stdout + r.stderr)
            self.assertIn(" 0 failed", r.stdout)

    def test_restore_in_transfer_orbit(self):
        snap = self.path("gto.snap")
        a_db, b_db = self.path("a.db"), self.path("b.db")
        ev_a = self.write("a.evt", "T+5 tc ACE_POWER OFF\nT+3000 save %s\n" % snap)
        r = run_batch("--scenario", SCENARIO, "--events", ev_a, "--until", "3600", "--record",
                      a_db, timeout=600)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        ev_b = self.write("b.evt", "restore %s\nexpect FDM.MASS_SET == 0\n" % snap)
        r = run_batch("--scenario", SCENARIO, "--events", ev_b, "--until", "3600", "--record",
                      b_db, timeout=600)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        a, b = self.tm(a_db, 3000 * 10**9), self.tm(b_db)
        self.assertGreaterEqual(len(a), 299)
        self.assertEqual(a, b)

    def test_restore_during_the_akm_burn(self):
        # Near apogee (tests/aocs/gto_apogee.yaml): saved 30 s into the burn, restored, the rest
        # of the burn, burn-out, the mass-set switch and the coast after it identical.
        scen = os.path.join(ROOT, "tests/aocs/gto_apogee.yaml")
        snap = self.path("burn.snap")
        a_db, b_db = self.path("a.db"), self.path("b.db")
        ev_a = self.write("a.evt", """T+1 tc ACE_POWER OFF
+1 tc AKM_APOGEE 1
+1 tc TC_ARM 352
tc AKM_ARM ARMED
wait until FDM.TA > 179.92 timeout 900
tc TC_ARM 354
tc AKM_FIRE
wait until AKM.STATE == 2 timeout 2
+30 save %s
""" % snap)
        r = run_batch("--scenario", scen, "--events", ev_a, "--until", "900", "--record", a_db,
                      timeout=600)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        ev_b = self.write("b.evt", "restore %s\nexpect AKM.STATE == 2\n"
                          "wait until AKM.STATE == 3 timeout 60\n"
                          "expect FDM.MASS_SET == 1 within 1\n" % snap)
        r = run_batch("--scenario", scen, "--events", ev_b, "--until", "900", "--record", b_db,
                      timeout=600)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        con = sqlite3.connect(b_db)
        t0 = con.execute("SELECT MIN(t_ns) FROM tm").fetchone()[0]
        con.close()
        a, b = self.tm(a_db, t0 - 1), self.tm(b_db)
        self.assertGreaterEqual(len(a), 50)
        self.assertEqual(a, b)

    def test_early_fire_refused_and_logged(self):
        log = self.path("artss.log")
        ev = self.write("early.evt", """T+5 tc ACE_POWER OFF
T+10 tc AKM_APOGEE 2
wait until AKM.APOGEE_PASS == 1 and FDM.TA > 179.9 timeout 06:00:00
tc TC_ARM 352
tc AKM_ARM ARMED
+5 tc TC_ARM 354
tc AKM_FIRE
+5 expect AKM.STATE == 1
expect AKM.PROPELLANT > 1000
""")
        r = run_batch("--scenario", SCENARIO, "--events", ev, "--log", log, timeout=600)
        # The refused command fails its line (and so the run), with the motor's reason; the
        # motor stayed armed with its grain: the run's expectations hold.
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        # (The time is the first apogee's, which the Sun and the Moon move with the injection
        # time: not the point here.)
        self.assertRegex(r.stdout, r"early\.evt:7: tc AKM_FIRE  \(t=18[0-9]{3}\.[0-9]{3} s: "
                         r"accepted but not executed: apogee pass 1 is before the authorised "
                         r"pass 2\)")
        self.assertIn("4 checks, 3 passed, 1 failed (1 of them rejected commands)", r.stdout)
        with open(log) as f:
            text = f.read()
        self.assertIn("AKM fire refused: apogee pass 1 is before the authorised pass 2", text)
        self.assertIn("AKM_FIRE accepted but not executed", text)
        self.assertNotIn("AKM ignition", text)


if __name__ == "__main__":
    unittest.main()

"""System tests of the operations features on the real artss: a procedure validated by
`artss run` (pass, a changed expectation failing with status 1, a malformed file refused),
determinism of two runs and of a run restored from a snapshot (TM packets compared byte for
byte), CSV export, and event files over the control port."""
import os
import re
import sqlite3
import sys
import time
import unittest
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../system"))
from artss_harness import Artss, ScratchCase, run_batch  # noqa: E402

PROC = """# Procedure: two no-op telecommands and the verification counters.
+1 tc TC_NOOP
wait until TC.ACC_COUNT >= 1 timeout 5
expect TC.REJ_COUNT == 0
+00:00:02 tc TC_NOOP
expect TC.ACC_COUNT == 2 within 1
T+10 expect SIM.TIME >= 10 and FDM.ALT > 35000
"""


class OpsSystem(ScratchCase):
    prefix = "artss-ops-"

    def test_procedure_passes(self):
        ev = self.write("proc.evt", PROC)
        r = run_batch("--events", ev, "--junit", self.path("j.xml"))
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("PASS  %s:6: expect TC.ACC_COUNT == 2 within 1  (t=3.000 s" % ev, r.stdout)
        self.assertIn("4 checks, 4 passed, 0 failed", r.stdout)
        suite = ET.parse(self.path("j.xml")).getroot().find("testsuite")
        self.assertEqual((suite.get("tests"), suite.get("failures")), ("4", "0"))

    def test_changed_expectation_fails(self):
        ev = self.write("bad.evt", PROC.replace("ACC_COUNT == 2 within 1", "ACC_COUNT == 3 within 1"))
        r = run_batch("--events", ev, "--junit", self.path("j.xml"))
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        # The report names the line, the time the window closed and the value seen.
        self.assertIn("FAIL  %s:6: expect TC.ACC_COUNT == 3 within 1  (t=4.000 s: not met within the "
                      "window: TC.ACC_COUNT=2)" % ev, r.stdout)
        self.assertIn("4 checks, 3 passed, 1 failed", r.stdout)
        suite = ET.parse(self.path("j.xml")).getroot().find("testsuite")
        self.assertEqual(suite.get("failures"), "1")
        failed = [c for c in suite.findall("testcase") if c.find("failure") is not None]
        self.assertEqual(len(failed), 1)
        self.assertIn("TC.ACC_COUNT=2", failed[0].find("failure").get("message"))

    def test_rejected_command_fails(self):
        ev = self.write("rej.evt", "+1 tc TC_CNT_RESET\nexpect TC.REJ_COUNT == 1\n")
        r = run_batch("--events", ev)
        self.assertEqual(r.returncode, 1, r.stdout)
        self.assertIn("FAIL  %s:1: tc TC_CNT_RESET" % ev, r.stdout)
        self.assertIn("not armed", r.stdout)

    def test_command_refused_by_spacecraft_fails(self):
        # Accepted by the TC chain, refused by the ACE when it executes (no RMA calibration):
        # the line fails when the verdict comes, a quarter second later, even as the last line.
        ev = self.write("ref.evt", "+1 tc ACE_MODE 1\n+2 expect ACE.MODE == 0\n+1 tc ACE_MODE 2\n")
        r = run_batch("--events", ev, "--junit", self.path("j.xml"))
        self.assertEqual(r.returncode, 1, r.stdout)
        why = "accepted but not executed: stationkeeping needs a completed RMA calibration"
        self.assertIn("FAIL  %s:1: tc ACE_MODE 1  (t=1.250 s: %s" % (ev, why), r.stdout)
        self.assertIn("FAIL  %s:3: tc ACE_MODE 2  (t=4.250 s: %s" % (ev, why), r.stdout)
        self.assertIn("3 checks, 1 passed, 2 failed (2 of them rejected commands)", r.stdout)
        suite = ET.parse(self.path("j.xml")).getroot().find("testsuite")
        self.assertEqual(suite.get("failures"), "2")
        # A command the spacecraft executes stays a command, not a check.
        ok = self.write("ok.evt", "+1 tc ACE_MODE 0\n+1 expect ACE.MODE == 0\n")
        r = run_batch("--events", ok)
        self.assertEqual(r.returncode, 0, r.stdout)
        self.assertIn("1 checks, 1 passed, 0 failed", r.stdout)

    def test_malformed_refused_before_start(self):
        ev = self.write("mal.evt", "+1 tc TC_NOOP\nwait until TC.ACC_CONT >= 1\n")
        rec = self.path("never.db")
        r = run_batch("--events", ev, "--record", rec)
        self.assertEqual(r.returncode, 2)
        self.assertIn("%s:2: wait until: no pool entry 'TC.ACC_CONT'" % ev, r.stderr)
        self.assertEqual(r.stdout, "")
        self.assertFalse(os.path.exists(rec))

    def test_two_runs_identical_telemetry(self):
        ev = self.write("p.evt", PROC + "+5 dwell FDM_ROLL\n")
        dbs = []
        for k in range(2):
            dbs.append(self.path("run%d.db" % k))
            r = run_batch("--events", ev, "--until", "40", "--record", dbs[-1])
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        a, b = self.tm(dbs[0]), self.tm(dbs[1])
        # A minor frame every 2 s; 4 Hz dwell packets from 15 s (5 s after the T+10 line) on.
        self.assertGreaterEqual(len(a), 20 + 25 * 4 - 1)
        self.assertEqual(a, b)

    def test_restored_run_identical_telemetry(self):
        snap = self.path("t30.snap")
        a_db, b_db = self.path("a.db"), self.path("b.db")
        ev_a = self.write("a.evt", PROC + "T+15 dwell FDM_ROLL FDM_PITCH\nT+20 save %s\n" % snap)
        r = run_batch("--events", ev_a, "--until", "50", "--record", a_db)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        ev_b = self.write("b.evt", "restore %s\nexpect SIM.TIME > 19.99 and SIM.TIME < 20.01\n" % snap)
        r = run_batch("--events", ev_b, "--until", "50", "--record", b_db)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        a, b = self.tm(a_db, 20 * 10**9), self.tm(b_db)
        self.assertGreaterEqual(len(a), 15 + 30 * 4)  # frames and 4 Hz dwell packets over 30 s
        self.assertEqual(a, b)
        # The engineering values too, sample for sample.
        q = ("SELECT s.t_ns, s.eng FROM sample s JOIN param p ON p.id = s.param "
             "WHERE p.name = 'FDM.ROLL' AND s.t_ns > 20010000000 ORDER BY s.t_ns")
        ca, cb = sqlite3.connect(a_db), sqlite3.connect(b_db)
        self.assertEqual(ca.execute(q).fetchall(), cb.execute(q).fetchall())

    def test_export_csv(self):
        db = self.path("e.db")
        ev = self.write("e.evt", PROC)
        self.assertEqual(run_batch("--events", ev, "--until", "21", "--record", db).returncode, 0)
        import subprocess
        from artss_harness import ARTSS
        out = subprocess.run([ARTSS, "export", db, "--params", "FDM.ROLL,TC.ACC_COUNT", "--from",
                              "10", "--to", "20", "--every", "5", "--csv"], capture_output=True,
                             text=True, check=True).stdout.splitlines()
        self.assertEqual(out[0], "t_s,utc,FDM.ROLL,TC.ACC_COUNT")
        self.assertEqual([l.split(",")[:2] for l in out[1:]],
                         [["10.000", "2027-03-15T00:00:10.000Z"],
                          ["15.000", "2027-03-15T00:00:15.000Z"],
                          ["20.000", "2027-03-15T00:00:20.000Z"]])
        con = sqlite3.connect(db)
        for line in out[1:]:
            t, _, roll, acc = line.split(",")
            want = con.execute(
                "SELECT s.eng FROM sample s JOIN param p ON p.id = s.param WHERE p.name = ? "
                "AND s.t_ns <= ? ORDER BY s.t_ns DESC LIMIT 1",
                ("FDM.ROLL", int(round(float(t) * 1e9)))).fetchone()[0]
            self.assertEqual(float(roll), want)  # %.17g round-trips a double exactly
            self.assertEqual(float(acc), 2.0)
        bad = subprocess.run([ARTSS, "export", db, "--params", "FDM.NOPE", "--csv"],
                             capture_output=True, text=True)
        self.assertEqual(bad.returncode, 2)  # nothing exported (docs/cli.md)
        self.assertIn("FDM.NOPE is not in recording", bad.stderr)
        # A refused export to a file leaves nothing behind, and an earlier export stays whole.
        out_csv = self.path("e.csv")
        self.assertEqual(subprocess.run([ARTSS, "export", db, "--params", "FDM.NOPE", "--csv",
                                         "-o", out_csv], capture_output=True).returncode, 2)
        self.assertEqual(os.listdir(os.path.dirname(out_csv)).count("e.csv"), 0)
        subprocess.run([ARTSS, "export", db, "--params", "FDM.ROLL", "--csv", "-o", out_csv],
                       check=True)
        good = open(out_csv).read()
        self.assertEqual(subprocess.run([ARTSS, "export", db, "--params", "FDM.NOPE", "--csv",
                                         "-o", out_csv], capture_output=True).returncode, 2)
        self.assertEqual(open(out_csv).read(), good)
        self.assertEqual([f for f in os.listdir(os.path.dirname(out_csv)) if "partial" in f], [])

    def test_init_keeps_command_line_overrides(self):
        # `init` alone resets to the configuration artss was started with, --set included; the
        # default scenario's own value (a full battery) would show if the override were dropped.
        # EPS.BATT.SOC is first computed by the EPS's first step (every 2 s), so each check runs
        # the simulation at 100x until it is valid; the state of charge moves by well under 0.01
        # in those seconds (tolerance).
        a = Artss("--set", "scenario:initial.eps.soc=0.5", "--paused")
        try:
            c = a.client()

            def soc_after_a_few_ticks():
                c.ok("speed 100")
                c.ok("start")
                deadline = time.time() + 30
                while not c.ok("get EPS.BATT.SOC").lines[0].endswith(" valid"):
                    self.assertLess(time.time(), deadline, "EPS.BATT.SOC never became valid")
                    time.sleep(0.02)
                c.ok("pause")
                return c.value("EPS.BATT.SOC")

            self.assertAlmostEqual(soc_after_a_few_ticks(), 0.5, delta=0.01)
            c.ok("init")
            self.assertAlmostEqual(soc_after_a_few_ticks(), 0.5, delta=0.01)
            c.ok("init default")  # named explicitly: the scenario as its file says
            self.assertAlmostEqual(soc_after_a_few_ticks(), 1.0, delta=0.01)
        finally:
            a.stop()

    def test_event_file_over_control_port(self):
        a = Artss("--speed", "max", "--paused")
        try:
            c = a.client()
            ev = self.write("c.evt", "+1 tc TC_NOOP\nexpect TC.ACC_COUNT == 1 within 1\n")
            bad = self.write("cbad.evt", "+1 tc TC_NOOP\n+2 frobnicate\n")
            r = c.cmd("event load " + bad)
            self.assertFalse(r.ok)
            self.assertIn("%s:2: " % bad, r.error)
            c.ok("start")
            c.ok("event load " + ev)
            deadline = time.time() + 10
            while "done" not in c.ok("status").field("event_file") and time.time() < deadline:
                time.sleep(0.05)
            self.assertIn("done line 2 of 2, 1 passed, 0 failed", c.ok("status").field("event_file"))
            lines = c.ok("event list").lines
            self.assertEqual(lines[1], "%s:2 pass expect TC.ACC_COUNT == 1 within 1" % ev)
            log = "\n".join(c.ok("log --last 50").lines)
            self.assertIn("%s:2: expect TC.ACC_COUNT == 1 within 1: passed" % ev, log)
            # Save, damage, restore refused, the simulation untouched.
            snap = self.path("x.snap")
            c.ok("pause")
            c.ok("save " + snap)
            with open(snap, "r+b") as f:
                f.seek(-10, 2)
                b = f.read(1)
                f.seek(-10, 2)
                f.write(bytes([b[0] ^ 1]))
            t = c.ok("status").field("elapsed_s")
            r = c.cmd("restore " + snap)
            self.assertFalse(r.ok)
            self.assertIn("damaged (checksum mismatch)", r.error)
            self.assertEqual(c.ok("status").field("elapsed_s"), t)
            # init still returns to the initial state, and ends what belonged to the old core.
            db = self.path("i.db")
            c.ok("continue")
            c.ok("event load " + self.write("w.evt", "wait until SIM.TIME < 0\n"))
            c.ok("record start FDM.* --file " + db)
            c.ok("init")
            st = c.ok("status")
            self.assertEqual(st.field("elapsed_s"), "0.000")
            self.assertTrue(st.field("event_file").endswith("aborted line 0 of 1, 0 passed, "
                                                            "1 failed, 0 command errors"))
            self.assertEqual(st.field("recording"), "off")
            self.assertEqual(st.field("anomalies"), "0")
            con = sqlite3.connect(db)
            self.assertEqual(con.execute("PRAGMA integrity_check").fetchone()[0], "ok")
            self.assertGreater(con.execute("SELECT count(*) FROM param").fetchone()[0], 40)
            c.close()
        finally:
            a.stop()


if __name__ == "__main__":
    unittest.main()

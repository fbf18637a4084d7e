"""System tests of artss campaign, run as a user runs it: the reports of a campaign with
dispersions and anomalies (JUnit parses, the counts are right, the failing runs are the ones the
anomaly breaks), identical results with 1 and 2 workers and from --only, a hanging run killed at
its budget and a crashing run recorded while the rest complete, and a restart that redoes
nothing done."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(__file__))
from campaign_util import ARTSS, campaign, junit, rows, values, write_campaign  # noqa: E402


class CampaignSystem(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="artss-camp-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def out(self, name):
        return os.path.join(self.dir, name)

    def test_reports_and_determinism(self):
        c = write_campaign(self.dir)
        r1 = campaign(c, "-j", "1", "-o", self.out("j1"))
        self.assertEqual(r1.returncode, 1, r1.stderr)  # the roll check fails under the bias
        r2 = campaign(c, "-j", "2", "-o", self.out("j2"))
        self.assertEqual(r2.returncode, 1, r2.stderr)
        v1, v2 = values(self.out("j1")), values(self.out("j2"))
        self.assertEqual(len(v1), 2 * 2 * 3)
        self.assertEqual(v1, v2)
        # Dispersions vary between runs: no two runs share the sampled bias.
        self.assertEqual(len({v[4] for v in v1.values()}), 12)
        failed = sorted(k for k, v in v1.items() if v[0] != "pass")
        self.assertEqual(failed, ["default.roll.esa-bias.%d" % s for s in (1, 2, 3)])
        root = junit(self.out("j1"))
        suites = root.findall("testsuite")
        self.assertEqual(len(suites), 12)
        cases = root.findall("testsuite/testcase")
        # pass.evt: a wait and an expectation; roll.evt: one expectation. 6 runs each.
        self.assertEqual(len(cases), 6 * 2 + 6 * 1)
        self.assertEqual(len(root.findall("testsuite/testcase/failure")), 3)
        for s in suites:
            self.assertEqual(int(s.get("tests")), len(s.findall("testcase")))
        # Each failed run leaves what replays it: its output, log and final snapshot.
        for k in failed:
            for ext in ("out", "log", "snap"):
                self.assertTrue(os.path.exists(self.out("j1/runs/%s.%s" % (k, ext))), ext)
        html = open(self.out("j1/report.html")).read()
        self.assertIn("<svg", html)
        self.assertIn('href="runs/default.roll.esa-bias.2.out"', html)
        summary = open(self.out("j1/summary.txt")).read()
        self.assertIn("12 runs: 9 passed, 3 failed", summary)
        # --only repeats a run exactly: the same values, to the last bit.
        only = campaign(c, "--only", "default.roll.esa-bias.2", "-o", self.out("only"))
        self.assertEqual(only.returncode, 1, only.stderr)
        self.assertEqual(values(self.out("j1"))["default.roll.esa-bias.2"][1:],
                         self._only_values(self.out("only"), "default.roll.esa-bias.2"))
        p = campaign(c, "--only", "default.pass.nominal.3", "--print")
        self.assertEqual(p.returncode, 0)
        self.assertIn("override   scenario:seed = 3", p.stdout)
        self.assertIn(v1["default.pass.nominal.3"][4], p.stdout)

    def _only_values(self, out, run):
        vals, disp = {}, {}
        with open(os.path.join(out, "runs", run + ".result")) as f:
            for line in f:
                w = line.split()
                if w[0] == "value":
                    vals[w[1]] = w[2]
        r = rows(self.out("j1"))[run]
        disp = (r["spacecraft:esa.bias_roll_deg"], r["scenario:initial.fdm.rpy_deg[0]"])
        return (vals["roll_end"], vals["roll_max"], vals["wheel_20s"]) + disp

    def test_restart_skips_done_runs(self):
        c = write_campaign(self.dir, seeds=4, until="until: 600")
        out = self.out("r")
        p = subprocess.Popen([ARTSS, "campaign", c, "-j", "1", "-o", out],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 120
        while time.time() < deadline:
            done = [f for f in os.listdir(os.path.join(out, "runs")) if f.endswith(".result")] \
                if os.path.isdir(os.path.join(out, "runs")) else []
            if len(done) >= 3:
                break
            time.sleep(0.05)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=60)
        self.assertEqual(p.returncode, 143, err)
        self.assertIn("run the same command again", err)
        done = {f: os.stat(os.path.join(out, "runs", f)).st_mtime_ns
                for f in os.listdir(os.path.join(out, "runs")) if f.endswith(".result")}
        self.assertGreaterEqual(len(done), 3)
        self.assertLess(len(done), 16)
        r = campaign(c, "-j", "2", "-o", out)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("%d of 16 runs already done" % len(done), r.stderr)
        self.assertIn("%d runs this time" % (16 - len(done)), r.stdout)
        for f, m in done.items():  # nothing done was done again
            self.assertEqual(os.stat(os.path.join(out, "runs", f)).st_mtime_ns, m, f)
        self.assertEqual(len(rows(out)), 16)
        again = campaign(c, "-o", out)
        self.assertIn("0 runs this time", again.stdout)

    def test_hanging_and_crashing_runs_recorded(self):
        c = write_campaign(self.dir, procs=("pass", "hang"), seeds=2, until="", timeout=4)
        out = self.out("h")
        p = subprocess.Popen([ARTSS, "campaign", c, "-j", "2", "-o", out],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # Crash one hanging run from outside (SIGABRT, as a failed assertion would; not SIGSEGV,
        # which the sanitizer build catches and turns into an exit status): the child
        # running it is the process whose standard output is the run's output file.
        victim = "default.hang.nominal.1"
        target = os.path.realpath(os.path.join(out, "runs", victim + ".out"))
        pid = None
        deadline = time.time() + 60
        while pid is None and time.time() < deadline:
            for d in os.listdir("/proc"):
                if not d.isdigit() or int(d) == p.pid:
                    continue
                try:
                    if os.readlink("/proc/%s/fd/1" % d) == target:
                        pid = int(d)
                except OSError:
                    continue
            time.sleep(0.02)
        self.assertIsNotNone(pid)
        os.kill(pid, signal.SIGABRT)
        so, se = p.communicate(timeout=300)
        self.assertEqual(p.returncode, 1, se)
        st = {k: v["status"] for k, v in rows(out).items()}
        self.assertEqual(st[victim], "crash")
        for k in ("default.hang.nominal.2", "default.hang.esa-bias.1", "default.hang.esa-bias.2"):
            self.assertEqual(st[k], "timeout")
        for k in ("default.pass.nominal.1", "default.pass.esa-bias.2"):
            self.assertEqual(st[k], "pass")
        self.assertIn("signal 6", rows(out)[victim]["error"])
        root = junit(out)
        self.assertEqual(len(root.findall("testsuite/testcase/error")), 4)

    def test_interactive_runs_the_same_configuration(self):
        c = write_campaign(self.dir)
        # --check after --: the simulator validates the run's configuration (its overrides
        # applied through --set) and exits instead of serving.
        r = campaign(c, "--only", "default.pass.esa-bias.2", "--interactive", "--",
                     "--check", "--control", "127.0.0.1:0")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("configuration ok", r.stdout)
        self.assertIn("event load", r.stdout)
        self.assertIn("anomaly inject esa.bias roll_deg=0.5", r.stdout)
        bad = subprocess.run([ARTSS, "--set", "spacecraft:esa.noise_deg=-1", "--check"],
                             capture_output=True, text=True, timeout=60)
        self.assertNotEqual(bad.returncode, 0)
        self.assertIn("esa.noise_deg", bad.stderr + bad.stdout)

    def test_bad_campaign_file_names_line_and_field(self):
        c = write_campaign(self.dir)
        text = open(c).read().replace("dist: uniform, min: -0.05, max: 0.05",
                                      "dist: uniform, min: 0.05, max: -0.05")
        open(c, "w").write(text)
        r = campaign(c)
        self.assertEqual(r.returncode, 2)
        line = text.splitlines().index(
            [x for x in text.splitlines() if "min: 0.05" in x][0]) + 1
        self.assertIn("c.yaml:%d: dispersions[1]: uniform: min" % line, r.stderr)
        # A dispersed value goes through the spacecraft file's own validation.
        text = open(c).read().replace("min: 0.05, max: -0.05", "min: -0.05, max: 0.05")
        text = text.replace('"spacecraft:esa.bias_roll_deg", dist: normal, mean: 0.0',
                            '"spacecraft:esa.noise_deg", dist: normal, mean: -5.0')
        open(c, "w").write(text)
        r = campaign(c)
        self.assertEqual(r.returncode, 2)
        self.assertIn("spacecraft.yaml:", r.stderr)
        self.assertIn("esa.noise_deg", r.stderr)
        self.assertIn("overridden", r.stderr)

    def test_fleet_injections_and_values_by_spacecraft(self):
        # On a fleet scenario, NAME: addresses one member: the bias goes into C2 only, and each
        # collected value is read from the member it names (C2's Earth sensor shows the 0.5 deg
        # bias as it is injected; C1's stays within its noise and control error, 0.1 deg).
        c = self.out("f.yaml")
        with open(self.out("p.evt"), "w") as f:
            f.write("+1 tc TC_NOOP\n")
        with open(c, "w") as f:
            f.write("name: f\nuntil: 20\nscenarios: [fleet]\nprocedures: [p.evt]\n"
                    "anomalies:\n  - name: c2-bias\n    inject:\n"
                    "      - {at: 5, anomaly: \"C2:esa.bias\", args: [roll_deg=0.5]}\n"
                    "collect:\n  - {name: c1, pool: \"C1:ESA.ROLL\", stat: max}\n"
                    "  - {name: c2, pool: \"C2:ESA.ROLL\", stat: max}\n")
        r = campaign(c, "-o", self.out("fo"))
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        (row,) = rows(self.out("fo")).values()
        self.assertLess(abs(float(row["c1"])), 0.1)
        self.assertGreater(float(row["c2"]), 0.4)
        # A member the fleet does not have is refused before any run, naming it.
        text = open(c).read().replace("C2:esa.bias", "C9:esa.bias")
        open(c, "w").write(text)
        r = campaign(c, "-o", self.out("fo2"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("C9:esa.bias: no such spacecraft in the fleet", r.stderr)


if __name__ == "__main__":
    unittest.main()

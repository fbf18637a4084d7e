"""System tests of the foundation: the real artss binary driven over its control port with raw
sockets and with artss-cli, as an operator or a ground system would."""
import os
import random
import re
import socket
import subprocess
import tempfile
import time
import unittest

from artss_harness import Artss, CLI, DATA, control_socket, late_ticks, status


def elapsed(client):
    return float(status(client).field("elapsed_s"))


def timed_elapsed(client):
    """Simulation time and the wall time it belongs to: the middle of the round trip, so that
    the test's own scheduling delays do not count."""
    w0 = time.monotonic()
    t = elapsed(client)
    return t, (w0 + time.monotonic()) / 2


class ControlPort(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss()
        cls.c = cls.sim.client()

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def setUp(self):
        st = status(self.c).field("state")
        if st == "paused":
            self.c.ok("continue")
        self.c.ok("speed 1")

    def test_banner_names_every_port(self):
        text = "".join(self.sim.banner)
        for word in ("control port", "telemetry", "telecommands", "console"):
            self.assertIn(word, text)

    def test_status_fields(self):
        r = status(self.c)
        self.assertEqual(r.field("state"), "running")
        self.assertRegex(r.field("sim_time"), r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z$")
        self.assertTrue(r.field("spacecraft").startswith("artss-geo"))
        self.assertRegex(r.field("lateness_us"), r"^p50 [\d.]+ p99 [\d.]+ max [\d.]+$")
        self.assertRegex(r.field("cpu_load_pct"), r"^[\d.]+ peak [\d.]+$")
        self.assertRegex(r.field("speed"), r"^asked 1 achieved [\d.]+$")

    def test_pause_stops_simulation_time(self):
        self.c.ok("pause")
        t0 = elapsed(self.c)
        time.sleep(0.5)
        self.assertEqual(elapsed(self.c), t0)
        self.assertEqual(status(self.c).field("state"), "paused")
        self.c.ok("continue")
        time.sleep(0.3)
        self.assertGreater(elapsed(self.c), t0)

    def test_speed_10_runs_ten_times_real_time(self):
        self.c.ok("speed 10")
        t0, w0 = timed_elapsed(self.c)
        time.sleep(3.0)
        t1, w1 = timed_elapsed(self.c)
        ratio = (t1 - t0) / (w1 - w0)
        # Paced by absolute deadlines, the ratio is exact up to one 10 ms tick at each end of the
        # 3 s window (0.1 s of simulation: 0.3%) and what is left of the round trips' jitter:
        # 5% covers that on a loaded machine.
        self.assertAlmostEqual(ratio, 10.0, delta=0.5)
        r = status(self.c)
        achieved = float(r.field("speed").split()[-1])
        self.assertAlmostEqual(achieved, 10.0, delta=0.5)
        self.c.ok("speed 1")

    def test_speed_max_is_not_paced(self):
        self.c.ok("speed max")
        t0, w0 = timed_elapsed(self.c)
        time.sleep(0.5)
        t1, w1 = timed_elapsed(self.c)
        # Not paced: far ahead of the wall clock. The optimised build on a quiet machine runs
        # this scenario at thousands of times real time (bench/ measures it); the test asks only
        # what holds under the sanitizers on a machine at load average 20 (some 30x): that the
        # clock is not held to real time, 5x at least.
        self.assertGreater((t1 - t0) / (w1 - w0), 5.0)
        self.c.ok("speed 1")

    def test_bad_commands_are_refused_and_change_nothing(self):
        before = status(self.c)
        cases = {
            "speed fast": "expected a number from 0.1 to 100 or 'max', got 'fast'",
            "speed 0": "0.1",
            "speed 1000": "100",
            "frobnicate": "unknown command",
            "paus": "pause",
            "get aocs.esa.roll": "not a pool name",
            "get NO.SUCH.ENTRY": "no pool entry 'NO.SUCH.ENTRY'",
            "set SIM.LOAD": "",
            "set SIM.LOAD abc": "abc",
            "set NO.SUCH 1": "no pool entry",
            "release SIM.LOAD": "not forced",
            "start": "already running",
            "continue": "not paused",
            "log --last zero": "zero",
            "log --severity loud": "loud",
            "help nothing": "nothing",
            "watch NO.SUCH": "no pool entry",
            'get "unterminated': "",
        }
        for line, expect in cases.items():
            r = self.c.cmd(line)
            self.assertFalse(r.ok, line)
            self.assertIn(expect, r.error, line)
        after = status(self.c)
        self.assertEqual(after.field("state"), before.field("state"))
        self.assertEqual(after.field("speed").split()[1], before.field("speed").split()[1])
        self.assertEqual(after.field("forced"), "0")

    def test_list_get_and_units(self):
        r = self.c.ok("list SIM.*")
        names = {line.split()[0]: line.split()[1] for line in r.lines}
        self.assertEqual(names.get("SIM.TIME"), "s")
        self.assertEqual(names.get("SIM.LOAD"), "%")
        g = self.c.ok("get SIM.TIME SIM.TICKS")
        self.assertEqual(len(g.lines), 2)
        self.assertRegex(g.lines[0], r"^SIM\.TIME [\d.e+]+ s t=[\d.]+ valid$")

    def test_telemetry_modification_is_flagged_and_released(self):
        self.c.ok("set SIM.LOAD 99.5")
        g = self.c.ok("get SIM.LOAD").lines[0]
        self.assertIn("SIM.LOAD 99.5 %", g)
        self.assertIn("forced true=", g)
        self.assertTrue(status(self.c).field("forced").startswith("1"))
        log = self.c.ok("log --last 5 --severity warning").lines
        self.assertTrue(any("SIM.LOAD forced to 99.5" in line for line in log), log)
        self.c.ok("release SIM.LOAD")
        self.assertNotIn("forced", self.c.ok("get SIM.LOAD").lines[0])
        self.c.ok("set SIM.LOAD 1")
        self.c.ok("release --all")
        self.assertEqual(status(self.c).field("forced"), "0")

    def test_events_are_asynchronous_and_logged(self):
        other = self.sim.client()
        self.c.ok("pause")
        self.c.ok("continue")
        other.ok("status")  # its reply comes after the events, which arrived first
        self.assertTrue(any("simulation paused" in a for a in other.asyncs), other.asyncs)
        self.assertTrue(all(a.startswith("* event ") for a in other.asyncs))
        other.close()
        log = self.c.ok("log --last 20").lines
        self.assertTrue(any("simulation continued" in line for line in log))

    def test_watch_reports_periodically(self):
        w = self.sim.client()
        r = w.ok("watch SIM.TIME SIM.TICKS --every 0.2")
        self.assertEqual(len(r.lines), 2)
        seen = []
        deadline = time.time() + 3
        while len(seen) < 4 and time.time() < deadline:
            line = w.readline()
            if line.startswith("* watch "):
                seen.append(line)
        self.assertGreaterEqual(len(seen), 4)
        self.assertRegex(seen[-1], r"^\* watch \S+Z SIM\.TIME=[\d.e+]+ s SIM\.TICKS=\d+ -$")
        w.ok("unwatch")
        w.close()

    def test_help_covers_every_command(self):
        words = [line.split()[0] for line in self.c.ok("help").lines]
        for w in ("status", "init", "start", "pause", "continue", "speed", "shutdown", "list",
                  "get", "watch", "set", "release", "log", "help"):
            self.assertIn(w, words)
        self.assertEqual(self.c.ok("help speed").lines[0], "usage: speed FACTOR|max")
        for w in ("tc", "dwell"):
            self.assertIn(w, words)


class Robustness(unittest.TestCase):
    """Clients that misbehave must neither crash the simulator nor delay its ticks."""

    def quiet(self, seconds=2.0):
        """A quiet baseline: what this machine, as loaded as it is now, costs the same instance
        in late ticks and in pace per second without the misbehaving client."""
        w0, (late0, _, _), t0 = time.monotonic(), late_ticks(self.c), elapsed(self.c)
        time.sleep(seconds)
        w1, (late1, _, _), t1 = time.monotonic(), late_ticks(self.c), elapsed(self.c)
        return (late1 - late0) / (w1 - w0), abs((t1 - t0) - (w1 - w0)) / (w1 - w0)

    def setUp(self):
        self.sim = Artss()
        self.c = self.sim.client()
        self.quiet_late_rate, self.quiet_drift_rate = self.quiet()
        self.w_start = time.monotonic()

    def tearDown(self):
        self.c.close()
        self.assertEqual(self.sim.stop(), 0)

    def assert_ticks_on_time(self, before, allowed_late):
        late, paced, slips = late_ticks(self.c)
        self.assertEqual(slips, before[2], "the pacer had to give up catching up")
        self.assertGreater(paced, before[1])
        # A late tick started more than one 10 ms period after its deadline. On an idle machine
        # there are none. The misbehaving client may cost ALLOWED_LATE more than the quiet
        # baseline measured on this instance before and after (three times its rate over the test's
        # duration: a busy machine's own lateness comes in bursts), never a fixed count that a
        # loaded machine exceeds by itself. Under the sanitizers every instruction costs several
        # times more and the figure says more about the instrumentation than about the clients:
        # the optimised build judges it.
        if os.environ.get("ARTSS_SANITIZED") != "1":
            spent = time.monotonic() - self.w_start
            # The baseline again after the test: the machine's load may have changed meanwhile.
            rate = max(self.quiet_late_rate, self.quiet()[0])
            self.assertLessEqual(late - before[0], allowed_late + 3 * rate * spent)

    def test_huge_line_and_garbage(self):
        before = late_ticks(self.c)
        bad = control_socket(self.sim.port)
        bad.sendall(b"x" * (10 << 20) + b"\n")
        rnd = random.Random(1)
        for _ in range(200):
            bad.sendall(bytes(rnd.randrange(256) for _ in range(rnd.randrange(1, 300))) + b"\n")
        bad.sendall(b"status\n")
        bad.settimeout(20)
        data = b""
        while b"\nok " not in data and not data.startswith(b"ok "):
            chunk = bad.recv(65536)
            self.assertTrue(chunk, "server closed the connection")
            data += chunk
        text = data.decode(errors="replace")
        self.assertEqual(text.count("line too long"), 1)
        bad.close()
        self.assertTrue(self.sim.alive())
        self.assert_ticks_on_time(before, 5)

    def test_client_that_never_reads(self):
        before = late_ticks(self.c)
        t0, w0 = timed_elapsed(self.c)
        mute = control_socket(self.sim.port)
        mute.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        mute.settimeout(2.0)
        # `help` answers with about 1 kB: the server's 8 MB limit for unread replies is reached
        # after some 8000 commands, and then it must drop this client.
        dropped = False
        deadline = time.monotonic() + 60
        while not dropped and time.monotonic() < deadline:
            try:
                mute.sendall(b"help\n" * 200)
            except socket.timeout:
                continue
            except OSError:
                dropped = True
        self.assertTrue(dropped, "the server kept a client that never reads")
        time.sleep(0.5)
        # Simulation time kept pace with wall time throughout: within a few ticks, plus what the
        # quiet baseline drifted at this machine's load over the same time.
        t1, w1 = timed_elapsed(self.c)
        self.assertAlmostEqual(t1 - t0, w1 - w0, delta=0.2 + 3 * self.quiet_drift_rate * (w1 - w0))
        log = self.c.ok("log --last 50 --severity warning").lines
        self.assertTrue(any("not reading" in line for line in log), log)
        mute.close()
        self.assert_ticks_on_time(before, 5)

    def test_many_connections(self):
        socks = [socket.create_connection(("127.0.0.1", self.sim.port)) for _ in range(40)]
        for s in socks:
            s.close()
        self.assertTrue(self.c.ok("status"))


class Lifecycle(unittest.TestCase):
    def test_init_rebuilds_and_bad_init_changes_nothing(self):
        sim = Artss()
        c = sim.client()
        try:
            time.sleep(0.3)
            r = c.cmd("init no-such-scenario")
            self.assertFalse(r.ok)
            self.assertIn("no-such-scenario", r.error)
            self.assertEqual(status(c).field("state"), "running")
            self.assertGreater(float(status(c).field("elapsed_s")), 0.2)
            c.ok("init")
            self.assertEqual(status(c).field("state"), "ready")
            self.assertEqual(float(status(c).field("elapsed_s")), 0.0)
            time.sleep(0.2)
            self.assertEqual(float(status(c).field("elapsed_s")), 0.0)
            c.ok("start")
            time.sleep(0.2)
            self.assertGreater(float(status(c).field("elapsed_s")), 0.0)
        finally:
            c.close()
            sim.stop()

    def test_paused_start_and_shutdown(self):
        sim = Artss("--paused")
        c = sim.client()
        self.assertEqual(status(c).field("state"), "ready")
        r = c.ok("shutdown")
        self.assertEqual(r.lines, ["shutting down"])
        bye = c.readline()
        while not bye.startswith("* bye"):
            bye = c.readline()
        self.assertEqual(sim.proc.wait(timeout=10), 0)
        c.close()
        sim.stop()

    def test_bad_scenario_is_refused_before_start(self):
        d = tempfile.mkdtemp()
        path = os.path.join(d, "bad.yaml")
        with open(path, "w") as f:
            f.write("name: bad\nspacecraft: artss-geo\nepoch: 2027-03-15T00:00:00Z\n"
                    "speed: warp\n")
        p = subprocess.run([os.path.join(os.path.dirname(CLI), "artss"), "--data-dir", DATA,
                            "--scenario", path, "--control", "127.0.0.1:0"],
                           capture_output=True, text=True, timeout=20)
        self.assertEqual(p.returncode, 2)  # could not start (docs/cli.md)
        self.assertIn(path + ":4: speed:", p.stderr)
        self.assertIn("'warp'", p.stderr)

    def test_help_lists_every_flag_with_default(self):
        p = subprocess.run([os.path.join(os.path.dirname(CLI), "artss"), "--help"],
                           capture_output=True, text=True, timeout=10)
        self.assertEqual(p.returncode, 0)
        for flag in ("--scenario", "--data-dir", "--control", "--tm", "--tc", "--console",
                     "--speed", "--paused", "--log", "--check", "--help"):
            self.assertIn(flag, p.stdout)
        self.assertIn("127.0.0.1:5100", p.stdout)


class Commander(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss()

    @classmethod
    def tearDownClass(cls):
        cls.sim.stop()

    def test_exit_codes(self):
        ok = self.sim.cli("status")
        self.assertEqual(ok.returncode, 0, ok.stderr)
        self.assertIn("state running", ok.stdout)
        local = self.sim.cli("speed", "fast")
        self.assertEqual(local.returncode, 1)
        self.assertIn("speed: expected a number from 0.1 to 100 or 'max', got 'fast'",
                      local.stderr)
        refused = self.sim.cli("get", "NO.SUCH")
        self.assertEqual(refused.returncode, 1)
        self.assertIn("no pool entry", refused.stderr)
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        closed_port = s.getsockname()[1]
        s.close()
        gone = subprocess.run([CLI, "--port", str(closed_port), "status"], capture_output=True,
                              text=True, timeout=20)
        self.assertEqual(gone.returncode, 2)

    def test_cli_help(self):
        p = subprocess.run([CLI, "--help"], capture_output=True, text=True, timeout=10)
        self.assertEqual(p.returncode, 0)
        for flag in ("--host", "--port", "--help"):
            self.assertIn(flag, p.stdout)

    def test_cli_pause_and_continue(self):
        self.assertEqual(self.sim.cli("pause").returncode, 0)
        self.assertIn("state paused", self.sim.cli("status").stdout)
        self.assertEqual(self.sim.cli("pause").returncode, 1)
        self.assertEqual(self.sim.cli("continue").returncode, 0)


if __name__ == "__main__":
    unittest.main()

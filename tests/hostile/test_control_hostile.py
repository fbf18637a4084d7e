"""The control port under hostile clients: fuzzed and malformed lines, connections without the
key or with a wrong one, stalled half lines that would lock the operator out, file names that
try to leave the file directory, FIFOs that would block a reader. Each test says which defect of
issue 18 it guards (it failed before the fix)."""
import os
import random
import socket
import subprocess
import tempfile
import time
import unittest

from hostile import (CLI, SANITIZED, Artss, Client, Window, control_socket, crashed, elapsed,
                     quiet_baseline, read_key, record)


def count_replies(data):
    return sum(1 for l in data.split(b"\n") if l.startswith(b"ok ") or l.startswith(b"error: "))


def read_replies(sock, n, timeout=60):
    """Reads until N replies ("ok K" or "error: ...") have arrived, or the timeout."""
    sock.settimeout(timeout)
    data = b""
    while count_replies(data) < n:
        chunk = sock.recv(65536)
        if not chunk:
            break
        data += chunk
    return data


def read_until(sock, marker, timeout=20):
    sock.settimeout(timeout)
    data = b""
    while marker not in data:
        chunk = sock.recv(65536)
        if not chunk:
            break
        data += chunk
    return data


class ControlHostile(unittest.TestCase):
    def setUp(self):
        self.files = tempfile.mkdtemp(prefix="artss-files-")
        self.sim = Artss("--files", self.files)
        self.c = self.sim.client()

    def tearDown(self):
        self.c.close()
        self.assertEqual(self.sim.stop(), 0)

    def test_fuzzed_lines(self):
        """Random bytes, grammar-shaped junk, NUL bytes and over-long lines: every line gets
        exactly one reply, nothing crashes, and ticks stay on time against a quiet baseline."""
        quiet = quiet_baseline(self.c, 3.0)
        rnd = random.Random(18)
        # No speed, pause, restore, init or shutdown: they move simulation time by design, and the
        # figures compare pacing with the quiet run.
        words = ["status", "get", "set", "tc", "watch", "log", "save", "restore-",
                 "event", "record", "anomaly", "dwell", "help", "list", "release"]
        junk = ["FDM.ROLL", "--every", "-1", "1e309", "nan", "'", '"', "\\", "*", "..", "/",
                "--file", "TC_NOOP", "\t", "9" * 400]
        lines = []
        for i in range(3000):
            k = i % 4
            if k == 0:
                lines.append(bytes(rnd.randrange(1, 256) for _ in range(rnd.randrange(1, 200)))
                             .replace(b"\n", b" "))
            elif k == 1:
                lines.append(" ".join(rnd.choice(words + junk) for _ in range(rnd.randrange(1, 8)))
                             .encode())
            elif k == 2:
                lines.append(rnd.choice(words).encode() + b" \x00" + rnd.choice(junk).encode())
            else:
                lines.append(rnd.choice(words).encode() + b" " + rnd.choice(junk).encode())
        lines.append(b"x" * 100000)
        s = control_socket(self.sim.port)
        w = Window(self.c)
        s.sendall(b"\n".join(lines) + b"\nstatus\n")
        data = read_replies(s, len(lines) + 1, timeout=120)
        hostile = w.close()
        s.close()
        replies = count_replies(data)
        self.assertTrue(self.sim.alive())
        self.assertGreaterEqual(replies, len(lines) + 1)
        self.assertIn(b"error: the line holds a NUL byte; ignored", data)
        record("control", "fuzzed lines", inputs=len(lines), crashes=crashed(self.sim),
               quiet_late=quiet["late"] / quiet["wall_s"], hostile_late=hostile["late"] /
               hostile["wall_s"], lost=0, note="late ticks per wall second")
        if not SANITIZED:
            # Simulation time kept pace with wall time through the flood, as in the quiet run.
            self.assertLess(abs(hostile["sim_s"] - hostile["wall_s"]),
                            0.25 + abs(quiet["sim_s"] - quiet["wall_s"]))

    def test_no_key_no_command(self):
        """Defect 5: without the key nothing runs, not even shutdown; a wrong key is refused and
        logged; the key file is readable by the simulator's user only."""
        tried = 0
        for first in (b"shutdown\n", b"set FDM.ROLL 1\n", b"auth " + b"0" * 64 + b"\n",
                      b"auth\n", b"save x.snap\n"):
            s = socket.create_connection(("127.0.0.1", self.sim.port))
            data = read_until(s, b"\n", timeout=10)
            s.sendall(first)
            data += read_until(s, b"connection closed", timeout=10)
            s.close()
            tried += 1
            self.assertIn(b"error: ", data)
            self.assertNotIn(b"\nok ", data)
        self.assertTrue(self.sim.alive())
        self.assertFalse(os.path.exists(os.path.join(self.files, "x.snap")))
        key_file = os.path.join(self.sim.dir, "control.key")
        self.assertEqual(os.stat(key_file).st_mode & 0o777, 0o600)
        log = self.c.ok("log --last 30 --severity warning").lines
        self.assertTrue(any("wrong key" in l for l in log), log)
        # artss-cli finds the key itself.
        r = subprocess.run([CLI, "--port", str(self.sim.port), "status"], capture_output=True,
                           text=True, timeout=20)
        self.assertEqual(r.returncode, 0, r.stderr)
        record("control", "connections without the key", inputs=tried, crashes=crashed(self.sim))

    def test_stalled_clients_cannot_lock_out(self):
        """Defect 7: 60 connections that send half a line and stall; the operator's artss-cli
        still gets in at once, and the stalled ones are closed after their deadline."""
        stalled = []
        for i in range(60):
            s = socket.create_connection(("127.0.0.1", self.sim.port))
            s.sendall(b"stat")
            stalled.append(s)
        t0 = time.monotonic()
        r = subprocess.run([CLI, "--port", str(self.sim.port), "status"], capture_output=True,
                           text=True, timeout=30)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertLess(time.monotonic() - t0, 10)
        # Authenticated clients that stall half-way through a line are closed too.
        half = [control_socket(self.sim.port) for _ in range(4)]
        for s in half:
            s.sendall(b"get FDM.")
        time.sleep(11)
        closed = 0
        for s in stalled + half:
            s.settimeout(2)
            try:
                data = b""
                while True:
                    chunk = s.recv(4096)
                    if not chunk:
                        closed += 1
                        break
                    data += chunk
            except (socket.timeout, ConnectionResetError):
                pass
            s.close()
        self.assertEqual(closed, len(stalled) + len(half))
        log = " ".join(self.c.ok("log --last 200 --severity warning").lines)
        self.assertIn("did not authenticate", log)
        self.assertIn("left a line unfinished", log)
        record("control", "stalled connections", inputs=len(stalled) + len(half),
               crashes=crashed(self.sim))

    def test_file_names_confined(self):
        """Defect 5: save, restore, event load and record cannot leave the file directory, follow a
        link out of it, or echo a foreign file's contents."""
        outside = tempfile.mkdtemp(prefix="artss-outside-")
        secret = os.path.join(outside, "secret.txt")
        with open(secret, "w") as f:
            f.write("TOPSECRET words\n")
        os.symlink(secret, os.path.join(self.files, "link.evt"))
        os.symlink(outside, os.path.join(self.files, "dirlink"))
        cases = ["save ../x.snap", "save " + os.path.join(outside, "x.snap"), "save /etc/passwd",
                 "save dirlink/x.snap", "restore " + secret, "restore link.evt",
                 "event load " + secret, "event load link.evt", "event load ../../etc/passwd",
                 "record start --file ../r.db", "record start --file dirlink/r.db",
                 "save .", "restore " + self.files]
        for line in cases:
            r = self.c.cmd(line)
            self.assertFalse(r.ok, line)
            self.assertNotIn("TOPSECRET", r.error)
        self.assertEqual(os.listdir(outside), ["secret.txt"])
        # Inside, all of it works.
        self.c.ok("save good.snap")
        self.c.ok("restore good.snap")
        self.assertTrue(self.sim.alive())
        record("files", "names outside the file directory", inputs=len(cases),
               crashes=crashed(self.sim))

    def test_fifo_refused_at_once(self):
        """Defect 6: restore and event load of a FIFO are refused at once; the simulation and the
        control port never wait for a writer."""
        fifo = os.path.join(self.files, "pipe")
        os.mkfifo(fifo)
        w = Window(self.c)
        for line in ("restore pipe", "event load pipe", "restore " + fifo):
            t0 = time.monotonic()
            r = self.c.cmd(line)
            self.assertLess(time.monotonic() - t0, 2.0, line)
            self.assertFalse(r.ok)
            self.assertIn("not a regular file", r.error)
        time.sleep(1.0)
        win = w.close()
        self.assertEqual(win["slips"], 0)
        if not SANITIZED:
            self.assertLess(abs(win["sim_s"] - win["wall_s"]), 0.5)
        record("files", "FIFOs", inputs=3, crashes=crashed(self.sim))


if __name__ == "__main__":
    unittest.main()

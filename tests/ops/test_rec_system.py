"""System tests of recording, export, replay and the batch runner's output, on the real artss:
the default profile's samples are exactly those its rules take from a full-rate run of the same
scenario (checked sample by sample); replay serves the recorded TM packets byte for byte;
Wireshark's tshark decodes every packet of a pcapng export; `artss run` prints each result while
the run goes on; no message of any length is cut; every line of an event file is checked when it
is loaded."""
import calendar
import os
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../system"))
from artss_harness import ARTSS, DATA, Artss, Client, run_batch, start_replay  # noqa: E402


def samples(db):
    """{name: [(t_ns, eng or None)]} from the documented one-row-per-sample view."""
    con = sqlite3.connect(db)
    out = {}
    for name, t, v in con.execute("SELECT name, t_ns, eng FROM sample ORDER BY name, t_ns"):
        out.setdefault(name, []).append((t, v))
    rules = dict(con.execute("SELECT name, rule FROM param"))
    con.close()
    return out, rules


def expected(full, rule):
    """What RULE (as stored in param.rule) keeps of an entry's every write FULL: an independent
    reading of docs/operations.md, "Recording profiles"."""
    w = rule.split()
    if w[0] == "model":
        return full
    held = lambda t: [v for (u, v) in full if u <= t][-1]  # noqa: E731
    end = full[-1][0]
    if w[0] == "every":
        step = round(float(w[1]) * 1e9)
        times = [full[0][0]] + list(range(step, end + 1, step))
        return [(t, held(t)) for t in times]
    assert w[0] == "change", rule
    dead = float(w[1])
    if len(w) > 2:  # checked every period_s
        step = round(float(w[3]) * 1e9)
        checks = [(t, held(t)) for t in [full[0][0]] + list(range(step, end + 1, step))]
    else:
        checks = full
    out = []
    for t, v in checks:
        if not out:
            out.append((t, v))
            continue
        last = out[-1][1]
        if (v is None) != (last is None) or (v is not None and not abs(v - last) <= dead):
            out.append((t, v))
    return out


def packets(blob):
    """Splits a TM stream into CCSDS space packets (length field + 7)."""
    out, i = [], 0
    while i < len(blob):
        n = ((blob[i + 4] << 8) | blob[i + 5]) + 7
        out.append(blob[i:i + n])
        i += n
    return out


class Recording(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="artss-rec-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def path(self, name):
        return os.path.join(self.dir, name)

    def record(self, name, *args, until="120"):
        db = self.path(name)
        r = run_batch("--until", until, "--record", db, *args)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        return db

    def test_default_profile_is_exactly_its_rules(self):
        full, _ = samples(self.record("full.db", "--profile", "full"))
        got, rules = samples(self.record("default.db"))
        self.assertGreater(len(rules), 200)
        n = 0
        for name, rule in rules.items():
            if name in ("SIM.SPEED", "SIM.LOAD"):
                # The kernel's measurements of the host (speed achieved, CPU load): two runs
                # differ, so these cannot be compared between them.
                continue
            want = expected(full[name], rule)
            self.assertEqual(got.get(name, []), want, "%s (%s)" % (name, rule))
            n += len(want)
        # Nothing else recorded, and what the profile leaves out is left out.
        self.assertEqual(set(got), set(rules))
        self.assertNotIn("SIM.TIME", rules)
        print("\ndefault profile: %d samples over 120 s, full rate %d" %
              (n, sum(len(v) for v in full.values())))

    def test_replay_serves_the_recorded_packets_byte_for_byte(self):
        db = self.record("r.db", until="40")
        con = sqlite3.connect(db)
        want = [bytes(r[0]) for r in con.execute("SELECT data FROM tm ORDER BY seq")]
        con.close()
        self.assertEqual(len(want), 20)
        p, port = start_replay(db, "20")
        try:
            s = socket.create_connection(("127.0.0.1", port), timeout=30)
            t0, got = time.monotonic(), b""
            while True:
                chunk = s.recv(65536)
                if not chunk:
                    break
                got += chunk
            elapsed = time.monotonic() - t0
            s.close()
            self.assertEqual(p.wait(timeout=30), 0)
        finally:
            if p.poll() is None:
                p.kill()
            p.stdout.close()
            p.stderr.close()
        self.assertEqual(packets(got), want)
        # 38 s of recorded time between the first and the last frame, at 20x: 1.9 s.
        self.assertGreater(elapsed, 1.9 * 0.9)

    @unittest.skipUnless(shutil.which("tshark"), "tshark (Debian package tshark) is not installed")
    def test_pcapng_export_decoded_by_tshark(self):
        db = self.record("p.db", until="60")
        cap = self.path("tm.pcapng")
        r = subprocess.run([ARTSS, "export", db, "--pcapng", "-o", cap], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        # No decoding options: the file itself names the CCSDS dissector.
        out = subprocess.run(["tshark", "-r", cap, "-T", "fields", "-e", "ccsds.apid", "-e",
                              "ccsds.seqnum", "-e", "ccsds.length", "-e", "frame.time_epoch"],
                             capture_output=True, text=True, timeout=60)
        rows = [l.split("\t") for l in out.stdout.splitlines() if l.strip()]
        con = sqlite3.connect(db)
        recorded = list(con.execute("SELECT t_ns, data FROM tm ORDER BY seq"))
        con.close()
        self.assertEqual(len(rows), len(recorded), out.stderr)
        epoch = calendar.timegm((2027, 3, 15, 0, 0, 0))  # the default scenario's epoch (UTC)
        for (apid, seq, length, t), (t_ns, data) in zip(rows, recorded):
            data = bytes(data)
            self.assertEqual(int(apid), ((data[0] & 7) << 8) | data[1])
            self.assertEqual(int(seq), ((data[2] & 0x3F) << 8) | data[3])
            self.assertEqual(int(length), len(data) - 7)
            self.assertAlmostEqual(float(t), epoch + t_ns / 1e9, places=3)
        raw = self.path("tm.bin")
        subprocess.run([ARTSS, "export", db, "--ccsds", "-o", raw], check=True,
                       capture_output=True)
        with open(raw, "rb") as f:
            self.assertEqual(packets(f.read()), [bytes(d) for _, d in recorded])

    def test_csv_rows_on_whole_multiples_from_the_start(self):
        db = self.record("c.db", until="30")
        out = subprocess.run([ARTSS, "export", db, "--params", "FDM.ROLL,EPS.BATT.CURRENT", "--every",
                              "7", "--csv"], capture_output=True, text=True,
                             check=True).stdout.splitlines()
        self.assertEqual(out[0], "t_s,utc,FDM.ROLL,EPS.BATT.CURRENT")
        self.assertEqual([l.split(",")[0] for l in out[1:]],
                         ["0.000", "7.000", "14.000", "21.000", "28.000"])

    def test_results_stream_while_the_run_goes_on(self):
        ev = self.path("s.evt")
        with open(ev, "w") as f:
            f.write("T+1 expect SIM.TIME >= 1\n")
        p = subprocess.Popen([ARTSS, "run", "--data-dir", DATA, "--events", ev, "--until", "3000",
                              "--speed", "50"], stdout=subprocess.PIPE, text=True)
        line = p.stdout.readline()
        running = p.poll() is None
        p.terminate()
        p.stdout.read()
        p.stdout.close()
        p.wait(timeout=30)
        self.assertTrue(line.startswith("PASS  %s:1: expect SIM.TIME >= 1" % ev), line)
        self.assertTrue(running, "the PASS line came only at the end")

    def test_progress_line_on_a_terminal(self):
        """With standard error on a terminal (a pty here), a progress line with the simulated
        time, the share of --until, the speed and the time left."""
        import pty
        import re
        master, slave = pty.openpty()
        p = subprocess.Popen([ARTSS, "run", "--data-dir", DATA, "--until", "600", "--speed", "20"],
                             stdout=subprocess.DEVNULL, stderr=slave)
        os.close(slave)
        seen, deadline = b"", time.time() + 20
        while time.time() < deadline and not re.search(rb"left", seen):
            try:
                seen += os.read(master, 4096)
            except OSError:
                break
        p.terminate()
        p.wait(timeout=30)
        os.close(master)
        self.assertRegex(seen.decode(errors="replace"),
                         r"\r\x1b\[Kt=[0-9.]+ s \([0-9.]+ % of 600 s\), [0-9]+x, [0-9]+:[0-9]{2} left")

    def test_no_message_is_cut(self):
        names = ["FDM.SUN_ECI_X", "FDM.SUN_ECI_Y", "FDM.SUN_ECI_Z", "FDM.NADIR_B_X",
                 "FDM.NADIR_B_Y", "FDM.NADIR_B_Z", "FDM.MAG_B_X", "FDM.MAG_B_Y", "FDM.MAG_B_Z",
                 "FDM.H_TOTAL"]
        cond = " and ".join("%s > 1e30" % n for n in names)
        ev = self.path("long.evt")
        with open(ev, "w") as f:
            f.write("expect %s within 0.5\n" % cond)
        log = self.path("run.log")
        r = run_batch("--events", ev, "--log", log)
        self.assertEqual(r.returncode, 1)
        fail = [l for l in r.stdout.splitlines() if l.startswith("FAIL")][0]
        self.assertIn(cond + " within 0.5", fail)
        for n in names:  # every value printed whole: %.10g, then the next name or the end
            self.assertRegex(fail, r"%s=-?[0-9.]+(e[-+][0-9]+)?( |\)$)" % n)
        with open(log) as f:
            text = f.read()
        # The log continues long texts over entries (" ..." / "... "), losing nothing.
        joined = text.replace(" ...\n", "").replace("\n", "")
        joined = __import__("re").sub(r"wall=\S+ sim=\S+ \S+ \S+ event \[event\] \.\.\. ", "",
                                      joined)
        self.assertIn(fail.split("  (t=")[1].split(": ", 1)[1].rstrip(")"), joined)

    def test_event_file_checked_whole_at_load(self):
        a = Artss("--speed", "max")
        try:
            # Loading 20,000 lines takes seconds under the sanitizers on a busy machine.
            c = Client(a.port, timeout=300)
            bad = self.path("bad.evt")
            with open(bad, "w") as f:
                f.write("anomaly inject mwa.wheel_failure wheel=1\n+30 tc TC_NOPE\n")
            r = c.cmd("event load " + bad)
            self.assertFalse(r.ok)
            self.assertIn("%s:2: tc: " % bad, r.error)
            self.assertIn("TC_NOPE", r.error)
            self.assertEqual(c.ok("status").field("anomalies"), "0")  # line 1 never ran
            for line, why in [("anomaly inject mwa.wheel_failure wheel=9", "wheel"),
                              ("set FDM.NOPE 1", "no pool entry"),
                              ("dwell NOPE", "no telemetry parameter 'NOPE'"),
                              ("record start --profile nope", "recording profile 'nope'")]:
                with open(bad, "w") as f:
                    f.write("+1 tc TC_NOOP\n+30 %s\n" % line)
                r = c.cmd("event load " + bad)
                self.assertFalse(r.ok, line)
                self.assertIn("%s:2: " % bad, r.error)
                self.assertIn(why, r.error)
            big = self.path("big.evt")
            with open(big, "w") as f:
                f.write("+1 tc TC_NOOP\n" * 20001)
            r = c.cmd("event load " + big)
            self.assertFalse(r.ok)
            self.assertIn("more than 20000 lines", r.error)
            self.assertNotIn("out of memory", r.error)
            c.close()
        finally:
            a.stop()


if __name__ == "__main__":
    unittest.main()

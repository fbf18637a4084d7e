"""Hostile-input suite, recording part: artss killed while recording. SIGKILL during
`artss run --record` and during an interactive recording must lose at most 1 s of simulated time
(after `artss recover`, which folds in what the memory-mapped journal kept); SIGTERM and SIGINT
must lose nothing. Each case reports the simulated time lost."""
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../system"))
from artss_harness import ARTSS, DATA, Artss  # noqa: E402


def recover(db):
    return subprocess.run([ARTSS, "recover", db], capture_output=True, text=True, timeout=60)


def recording_end(db):
    """(last sample time, last TM packet time, TM seqs) of a recording, in seconds."""
    con = sqlite3.connect(db)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    t_s = con.execute("SELECT max(t_ns) FROM sample").fetchone()[0] / 1e9
    seqs = [r[0] for r in con.execute("SELECT seq FROM tm ORDER BY seq")]
    t_tm = con.execute("SELECT max(t_ns) FROM tm").fetchone()[0] / 1e9
    con.close()
    return t_s, t_tm, seqs


def roll_times(db):
    con = sqlite3.connect(db)
    t = [r[0] for r in con.execute("SELECT t_ns FROM sample WHERE name = 'FDM.ROLL' ORDER BY t_ns")]
    con.close()
    return t


class RecordingKilled(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="artss-rec-kill-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def checks_file(self, n, step):
        """An event file whose checks pass at t = step, 2 step, ...: each PASS line printed
        while the run goes on says how far it got."""
        path = os.path.join(self.dir, "p.evt")
        with open(path, "w") as f:
            for k in range(1, n + 1):
                f.write("T+%d expect SIM.TIME >= %d\n" % (k * step, k * step))
        return path

    def assert_gapless(self, db, end_s):
        """The default profile records FDM.ROLL at 0 and every whole second: all of them up to
        the end, none missing."""
        t = roll_times(db)
        self.assertEqual(t, [k * 10**9 for k in range(len(t))])
        self.assertGreaterEqual(len(t) - 1, int(end_s) - 1)

    def batch(self, sig, speed):
        db = os.path.join(self.dir, "b.db")
        ev = self.checks_file(20000, 1)
        p = subprocess.Popen([ARTSS, "run", "--data-dir", DATA, "--events", ev, "--record", db,
                              "--speed", speed], stdout=subprocess.PIPE, text=True)
        last, t_line = 0.0, 0.0
        while last < 60:  # PASS lines arrive while the run goes on
            line = p.stdout.readline()
            self.assertTrue(line, "artss run ended early")
            if line.startswith("PASS"):
                last = float(line.split("(t=")[1].split(" ")[0])
                t_line = time.monotonic()
        p.send_signal(sig)
        t_kill = time.monotonic()
        rest = p.stdout.read()
        p.stdout.close()
        p.wait(timeout=60)
        return db, last, t_kill - t_line, rest, p.returncode

    def test_sigkill_batch_loses_at_most_one_second(self):
        # Paced at 20x, the simulated time at the kill is known from the wall clock: at most
        # 20 x (wall time since the last PASS line) + 1 tick beyond that line.
        db, last, dt, _, rc = self.batch(signal.SIGKILL, "20")
        self.assertEqual(rc, -signal.SIGKILL)
        self.assertTrue(os.path.exists(db + ".ring"))
        r = recover(db)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("recovered", r.stdout)
        self.assertFalse(os.path.exists(db + ".ring"))
        t_s, t_tm, seqs = recording_end(db)
        t_kill_max = last + 20 * dt + 0.01
        lost = max(0.0, t_kill_max - t_s)
        print("\nbatch SIGKILL at 20x: last PASS t=%.2f s, recording ends t=%.2f s, at most "
              "%.2f s of simulated time lost" % (last, t_s, lost))
        self.assertGreaterEqual(t_s, last)
        self.assertLessEqual(lost, 1.0)
        self.assertEqual(seqs, list(range(1, len(seqs) + 1)))
        self.assertGreaterEqual(t_tm, t_s - 2.0)  # a minor frame every 2 s
        self.assert_gapless(db, t_s)
        # Recovering again adds nothing.
        self.assertIn("nothing to recover", recover(db).stdout)

    def test_sigkill_batch_at_max_speed_keeps_what_was_reported(self):
        db, last, _, _, _ = self.batch(signal.SIGKILL, "max")
        r = recover(db)
        self.assertEqual(r.returncode, 0, r.stderr)
        t_s, _, seqs = recording_end(db)
        print("\nbatch SIGKILL at max speed: last PASS t=%.2f s, recording ends t=%.2f s"
              % (last, t_s))
        self.assertGreaterEqual(t_s, last)
        self.assertEqual(seqs, list(range(1, len(seqs) + 1)))
        self.assert_gapless(db, t_s)
        # The events too (the journal's event ring): one check passes every simulated second,
        # and its line in the log is in the recording up to its last second, in order, none
        # missing. At maximum speed a writer's transaction spans hundreds of simulated seconds,
        # so without the journal the events since the last one were lost.
        con = sqlite3.connect(db)
        ev = [r[0] for r in con.execute(
            "SELECT sim_ns FROM event WHERE source = 'event' AND text LIKE '%passed:%' "
            "ORDER BY seq")]
        seq = [r[0] for r in con.execute("SELECT seq FROM event ORDER BY seq")]
        con.close()
        self.assertEqual(ev, [k * 10**9 for k in range(1, len(ev) + 1)])
        self.assertGreaterEqual(ev[-1] / 1e9, max(last, t_s - 1.0))
        self.assertEqual(seq, list(range(seq[0], seq[0] + len(seq))))

    def test_sigterm_and_sigint_batch_lose_nothing(self):
        for sig in (signal.SIGTERM, signal.SIGINT):
            db, _, _, rest, rc = self.batch(sig, "max")
            self.assertEqual(rc, 128 + sig)
            self.assertFalse(os.path.exists(db + ".ring"))
            summary = [l for l in rest.splitlines() if l.startswith("artss run:")][0]
            name = "SIGTERM" if sig == signal.SIGTERM else "SIGINT"
            self.assertIn("interrupted by %s at t=" % name, summary)
            t_end = float(summary.split("interrupted by %s at t=" % name)[1].split(" ")[0])
            con = sqlite3.connect(db)
            t_s = con.execute("SELECT max(t_ns) FROM sample").fetchone()[0] / 1e9
            con.close()
            print("\nbatch %s: interrupted at t=%.3f s, recording ends t=%.3f s" % (name, t_end,
                                                                                   t_s))
            # Nothing lost: the sensors' 4 Hz outputs change at every step, so the recording
            # holds the last step at or before the end (and FDM.ROLL every second up to it).
            self.assertGreaterEqual(t_s, int(t_end * 4) / 4)
            self.assert_gapless(db, t_s)
            os.remove(db)

    def test_sigkill_interactive_loses_at_most_one_second(self):
        a = Artss("--speed", "1")
        db = os.path.join(self.dir, "i.db")
        c = a.client()
        c.ok("record start --file %s" % db)
        time.sleep(3.2)
        t_before = c.value("SIM.TIME")
        c.close()
        a.kill9()
        self.assertEqual(recover(db).returncode, 0)
        t_s, _, seqs = recording_end(db)
        print("\ninteractive SIGKILL at 1x: SIM.TIME %.2f s just before, recording ends %.2f s"
              % (t_before, t_s))
        # SIM.TIME is written every 0.25 s; the kill came after the read.
        self.assertGreaterEqual(t_s, t_before - 0.25)
        self.assertEqual(seqs, list(range(1, len(seqs) + 1)))
        con = sqlite3.connect(db)
        texts = [r[0] for r in con.execute("SELECT text FROM event")]
        self.assertTrue(any(t.startswith("recording started") for t in texts), texts)

    def test_sigterm_interactive_loses_nothing(self):
        a = Artss("--speed", "5")
        db = os.path.join(self.dir, "t.db")
        c = a.client()
        c.ok("record start --file %s" % db)
        time.sleep(2)
        c.close()
        a.proc.send_signal(signal.SIGTERM)
        a.proc.wait(timeout=30)
        out = a.proc.stdout.read()
        a.proc.stdout.close()
        a.proc.stderr.close()
        self.assertIn("artss: terminated", out)
        self.assertFalse(os.path.exists(db + ".ring"))
        t_s, _, _ = recording_end(db)
        with open(a.log) as f:
            stop = [l for l in f if "artss stopping: terminated" in l][0]
        t_stop = float(stop.split()[2])
        # Entries at the 0.25 s subsystem period change at every step: the last one due.
        self.assertGreaterEqual(t_s, int(t_stop * 4) / 4)

    def test_damaged_journal_is_refused_and_the_database_kept(self):
        db, _, _, _, _ = self.batch(signal.SIGKILL, "max")
        before = os.path.getsize(db)
        with open(db + ".ring", "r+b") as f:
            f.write(b"NOTAJRNL")
        r = recover(db)
        self.assertEqual(r.returncode, 1)  # refused: a no, not a failure to run (docs/cli.md)
        self.assertIn("not a usable recording journal (wrong magic or version)", r.stderr)
        self.assertEqual(os.path.getsize(db), before)
        self.assertTrue(os.path.exists(db + ".ring"))


if __name__ == "__main__":
    unittest.main()

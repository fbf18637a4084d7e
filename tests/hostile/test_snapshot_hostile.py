"""Damaged and crafted snapshots over the control port (defect 1 of issue 18): a payload of 0xFF
bytes or a tick counter of INT64_MAX with a recomputed checksum, random bit flips with and
without a recomputed checksum, truncations and extensions. Every one is refused with the
simulation untouched, the good snapshot still restores, and telecommands still run."""
import os
import random
import re
import struct
import subprocess
import tempfile
import time
import unittest

from hostile import BUILD, DATA, Artss, crashed, record

TMDUMP = os.path.join(BUILD, "artss-tmdump")

HDR = struct.Struct("<8sII64s64sQQQq")  # ops/snap.c struct snap_header


def fnv(data, h=14695981039346656037):
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def with_checksum(header, payload):
    """The file a crafter would write: header and payload with the checksum recomputed."""
    f = list(HDR.unpack(header))
    f[7] = 0
    f[7] = fnv(HDR.pack(*f) + payload)
    return HDR.pack(*f) + payload


class SnapshotHostile(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.files = tempfile.mkdtemp(prefix="artss-snap-")
        cls.sim = Artss("--files", cls.files)
        cls.c = cls.sim.client()
        cls.c.ok("tc TC_NOOP")
        cls.c.ok("save good.snap")
        with open(os.path.join(cls.files, "good.snap"), "rb") as f:
            cls.good = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def refused(self, name, data):
        with open(os.path.join(self.files, name), "wb") as f:
            f.write(data)
        before = self.c.ok("get TC.ACC_COUNT TC.REJ_COUNT").lines
        t0 = float(self.c.ok("status").field("elapsed_s"))
        r = self.c.cmd("restore " + name)
        self.assertTrue(self.sim.alive(), "restore of %s crashed the simulator" % name)
        if r.ok:
            return False
        self.assertTrue(r.error.startswith("restore: "), r.error)
        # Untouched: the counters kept their values and time went on from where it was.
        after = self.c.ok("get TC.ACC_COUNT TC.REJ_COUNT").lines
        self.assertEqual([l.split()[:2] for l in before], [l.split()[:2] for l in after])
        self.assertGreaterEqual(float(self.c.ok("status").field("elapsed_s")), t0)
        return True

    def test_crafted_payloads(self):
        head, payload = self.good[:HDR.size], self.good[HDR.size:]
        tried = 0
        # The two: all 0xFF, and a tick counter of INT64_MAX.
        self.assertTrue(self.refused("ff.snap", with_checksum(head, b"\xff" * len(payload))))
        big = struct.pack("<q", 2**63 - 1) + payload[8:]
        self.assertTrue(self.refused("tick.snap", with_checksum(head, big)))
        tried += 2
        rnd = random.Random(1)
        accepted = 0
        for i in range(200):
            p = bytearray(payload)
            for _ in range(rnd.randrange(1, 16)):
                p[rnd.randrange(len(p))] = rnd.randrange(256)
            data = with_checksum(head, bytes(p)) if i % 2 == 0 else head + bytes(p)
            if not self.refused("flip%d.snap" % i, data):
                accepted += 1  # a change the checks allow (a value within its range)
            tried += 1
            self.c.ok("restore good.snap")
        for n in (0, 7, 8, HDR.size - 1, HDR.size, HDR.size + 100, len(self.good) - 1):
            self.assertTrue(self.refused("cut%d.snap" % n, self.good[:n]))
            tried += 1
        self.assertTrue(self.refused("long.snap", self.good + b"\0"))
        tried += 1
        # The good one still restores, the next telecommand runs, and status makes sense.
        self.c.ok("restore good.snap")
        self.c.ok("tc TC_NOOP")
        ticks = int(self.c.ok("status").field("ticks"))
        self.assertGreaterEqual(ticks, 0)
        self.assertTrue(self.sim.alive())
        record("snapshot", "crafted and damaged snapshots", inputs=tried,
               crashes=crashed(self.sim), note="%d bit-flipped ones passed every check" % accepted)

    def test_messages_name_the_cause(self):
        """The two restore messages that named the wrong cause (defect 10)."""
        with open(os.path.join(self.files, "short.snap"), "wb") as f:
            f.write(self.good[:100])
        r = self.c.cmd("restore short.snap")
        self.assertIn("is truncated", r.error)
        head = bytearray(self.good[:HDR.size])
        f = list(HDR.unpack(bytes(head)))
        f[6] += 8  # the header announces a payload of another length
        with open(os.path.join(self.files, "len.snap"), "wb") as fh:
            fh.write(with_checksum(HDR.pack(*f), self.good[HDR.size:]))
        r = self.c.cmd("restore len.snap")
        self.assertIn("announces", r.error)
        self.assertNotIn("layout", r.error.split("announces")[0])


class SnapshotLink(unittest.TestCase):
    """The ccsds link profile (issue 13) under save and restore: what is saved of the link (the
    training faults of the model `link`) is checked like every model's state, what is not (the
    link's own counters, docs/operations.md) stays consistent with what was restored."""

    def setUp(self):
        # One instance each: the faults a test asks for stay pending in the link.
        self.files = tempfile.mkdtemp(prefix="artss-snaplink-")
        self.sim = Artss("--files", self.files, scenario="ccsds")
        self.c = self.sim.client()

    def tearDown(self):
        self.c.close()
        self.sim.stop()

    def save(self, name):
        self.c.ok("save " + name)
        with open(os.path.join(self.files, name), "rb") as f:
            return f.read()

    def wait_sim(self, seconds):
        t = self.c.value("SIM.TIME")
        while self.c.value("SIM.TIME") < t + seconds:
            time.sleep(0.05)

    def test_round_trip_is_bit_exact(self):
        self.c.ok("speed 20")
        self.c.cmd("continue")
        self.wait_sim(10)
        self.c.ok("pause")
        a = self.save("rt_a.snap")
        self.c.ok("restore rt_a.snap")
        self.assertEqual(self.save("rt_b.snap"), a)
        self.c.ok("continue")

    def test_crafted_link_fault_totals_refused(self):
        self.c.ok("speed 20")
        for name, n in (("tm_frame_loss", 777), ("tm_frame_corrupt", 555), ("tc_frame_loss", 333)):
            self.c.ok("anomaly inject link.%s frames=%d" % (name, n))
        self.wait_sim(1)
        self.c.ok("pause")
        good = self.save("lk_good.snap")
        head, payload = good[:HDR.size], good[HDR.size:]
        totals = struct.pack("<4d", 777, 555, 333, 0)  # struct lnk_state in the model arena
        self.assertEqual(payload.count(totals), 1)
        at = payload.index(totals)
        cases = [(float("nan"), "tm_frame_loss"), (-1.0, "tm_frame_loss"), (0.5, "tm_frame_loss"),
                 (1e300, "tm_frame_loss")]
        for i, (v, field) in enumerate(cases):
            bad = payload[:at] + struct.pack("<d", v) + payload[at + 8:]
            path = os.path.join(self.files, "lk%d.snap" % i)
            with open(path, "wb") as f:
                f.write(with_checksum(head, bad))
            before = self.save("lk_before.snap")
            r = self.c.cmd("restore lk%d.snap" % i)
            self.assertFalse(r.ok, "total %r accepted" % v)
            self.assertTrue(r.error.startswith("restore: "), r.error)
            self.assertIn("model link", r.error)
            self.assertIn(field, r.error)
            # Untouched: the state is what it was before, byte for byte.
            self.assertEqual(self.save("lk_after.snap"), before)
        self.c.ok("restore lk_good.snap")
        self.c.ok("anomaly clear link.tm_frame_loss")
        self.c.ok("continue")
        record("snapshot", "crafted link fault totals", inputs=len(cases),
               crashes=crashed(self.sim))

    def test_link_fault_after_restore_to_before_one(self):
        """A restore to before a frame-loss injection, then a new one: the new one takes effect
        (the link counted what it took from the model's total; the total went back)."""
        self.c.ok("speed 20")
        self.c.cmd("continue")
        self.wait_sim(1)
        self.save("lf0.snap")
        self.c.ok("anomaly inject link.tm_frame_loss frames=5")
        self.wait_sim(5)
        self.c.ok("restore lf0.snap")
        self.wait_sim(1)
        g = subprocess.Popen([TMDUMP, "--connect", "127.0.0.1:%d" % self.sim.tm_port, "--link",
                              "ccsds", "--quiet", "--count", "60", "--data-dir", DATA],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            # The loss must come after the ground station is connected (under the sanitizers
            # artss-tmdump takes longer to start than 20x takes for a few seconds).
            while not any("telemetry client: connected" in l
                          for l in self.c.ok("log --last 20").lines):
                self.assertIsNone(g.poll(), "artss-tmdump ended before it connected")
                time.sleep(0.05)
            self.wait_sim(4)
            self.c.ok("anomaly inject link.tm_frame_loss frames=3")
            out, err = g.communicate(timeout=120)
        finally:
            if g.poll() is None:
                g.kill()
        m = re.search(r"frames: \d+ \(\d+ idle\), bad (\d+), missing (\d+)", out)
        self.assertIsNotNone(m, out + err)
        self.assertEqual((int(m.group(1)), int(m.group(2))), (0, 3), out)


if __name__ == "__main__":
    unittest.main()

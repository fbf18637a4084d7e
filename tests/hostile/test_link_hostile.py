"""The TTC link and the event log under abuse (defect 10 of issue 18, and the report's 5,000
fuzzed telecommands): random telecommand packets, a TC client that leaves half a packet when it
disconnects, TM clients that never read or connect and vanish in a loop, a fractional argument to
a whole-step telecommand, and a log flood against the log file's cap. The TC path's own defects
(connection tables, bursts, resynchronisation) belong to the link layer's tests."""
import os
import random
import socket
import struct
import time
import unittest

from hostile import SANITIZED, Artss, Window, crashed, quiet_baseline, record


def crc16(data, crc=0xFFFF):
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


class LinkHostile(unittest.TestCase):
    def setUp(self):
        self.sim = Artss()
        self.c = self.sim.client()

    def tearDown(self):
        self.c.close()
        self.assertEqual(self.sim.stop(), 0)

    def test_fuzzed_telecommands(self):
        quiet = quiet_baseline(self.c, 2.0)
        rnd = random.Random(5000)
        w = Window(self.c)
        sent = 0
        s = socket.create_connection(("127.0.0.1", self.sim.tc_port), timeout=10)
        for i in range(5000):
            if i % 2:
                body = bytes(rnd.randrange(256) for _ in range(rnd.randrange(1, 40)))
            else:  # a well-formed header with random contents and a right CRC
                data = bytes(rnd.randrange(256) for _ in range(rnd.randrange(2, 20)))
                hdr = struct.pack(">HHH", 0x1800 | rnd.randrange(2048), 0xC000 | (i & 0x3FFF),
                                  len(data) + 2 - 1)
                body = hdr + data + struct.pack(">H", crc16(hdr + data))
            try:
                s.sendall(body)
            except OSError:  # the link may close a client that sends garbage: reconnect
                s.close()
                s = socket.create_connection(("127.0.0.1", self.sim.tc_port), timeout=10)
            sent += 1
        s.close()
        time.sleep(0.5)
        hostile = w.close()
        self.assertTrue(self.sim.alive())
        self.c.ok("status")
        record("tc", "fuzzed telecommand packets", inputs=sent, crashes=crashed(self.sim),
               quiet_late=quiet["late"] / quiet["wall_s"],
               hostile_late=hostile["late"] / hostile["wall_s"], note="late ticks per wall second")

    def test_partial_packet_at_disconnect_is_logged(self):
        """Defect 10: the start of a packet whose rest never comes is logged, not lost silently."""
        s = socket.create_connection(("127.0.0.1", self.sim.tc_port), timeout=10)
        s.sendall(bytes([0x18, 0x64, 0xC0, 0x00, 0x00]))
        time.sleep(0.3)
        s.close()
        deadline = time.monotonic() + 5
        seen = False
        while not seen and time.monotonic() < deadline:
            log = " ".join(self.c.ok("log --last 20 --severity warning").lines)
            seen = "incomplete telecommand packet (5 bytes)" in log
            time.sleep(0.2)
        self.assertTrue(seen)
        record("tc", "partial packet at disconnect", inputs=1, crashes=crashed(self.sim))

    def test_fractional_argument_refused(self):
        """Defect 10: `tc TM_DWELL_ON 1.5` is refused, not rounded to 2."""
        r = self.c.cmd("tc TM_DWELL_ON 1.5")
        self.assertFalse(r.ok)
        self.assertIn("whole number", r.error)
        self.c.ok("tc TM_DWELL_ON 2")
        record("tc", "fractional whole-step argument", inputs=2, crashes=crashed(self.sim))

    def test_tm_clients_that_never_read_or_churn(self):
        quiet = quiet_baseline(self.c, 3.0)
        w = Window(self.c)
        mute = []
        for _ in range(4):
            m = socket.create_connection(("127.0.0.1", self.sim.tm_port))
            m.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
            mute.append(m)
        churn = 0
        t_end = time.monotonic() + 4
        while time.monotonic() < t_end:
            s = socket.create_connection(("127.0.0.1", self.sim.tm_port))
            s.close()
            churn += 1
        hostile = w.close()
        for m in mute:
            m.close()
        self.assertTrue(self.sim.alive())
        self.assertEqual(hostile["slips"], 0)
        if not SANITIZED:
            # Pacing held as well as in the quiet run of the same instance.
            self.assertLess(abs(hostile["sim_s"] - hostile["wall_s"]),
                            0.2 + abs(quiet["sim_s"] - quiet["wall_s"]))
        record("tm", "clients that never read, and churn", inputs=churn + len(mute),
               crashes=crashed(self.sim), quiet_late=quiet["late"] / quiet["wall_s"],
               hostile_late=hostile["late"] / hostile["wall_s"], note="late ticks per wall second")


class LogCap(unittest.TestCase):
    def test_log_file_is_capped(self):
        """Defect 10: the event log file rotates at --log-max-mb: FILE and FILE.1, never more."""
        sim = Artss("--log-max-mb", "1")
        c = sim.client()
        s = c.sock
        lines = 0
        # Each `set` is a logged event of about 150 bytes: 20,000 of them make some 3 MB.
        for burst in range(20):
            s.sendall(b"".join(b"set FDM.ROLL %d\n" % i for i in range(1000)))
            for _ in range(1000):
                c.reply()
            lines += 1000
        c.ok("status")
        time.sleep(0.5)
        c.close()
        self.assertEqual(sim.stop(), 0)
        size = os.path.getsize(sim.log)
        self.assertTrue(os.path.exists(sim.log + ".1"))
        self.assertLess(size, (1 << 20) + 64 * 1024)
        self.assertLess(os.path.getsize(sim.log + ".1"), (1 << 20) + 64 * 1024)
        with open(sim.log) as f:
            self.assertIn("log continued", f.readline())
        record("log", "log flood against the file cap", inputs=lines, crashes=0)


if __name__ == "__main__":
    unittest.main()

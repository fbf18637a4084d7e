"""Hostile input on the TTC link's telemetry and telecommand ports (issue 18, defects 3, 4 and
11), against the real artss over its sockets: a full telemetry port must not cost a telecommand,
a full port refuses in words and artss-tcsend says so in its exit status; a burst of
telecommands far beyond one subsystem tick's queue is executed completely (nothing miscounted,
no ARM used up, no disconnection); and one packet with a wrong length does not take the packets
after it down with it."""
import os
import socket
import struct
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../system"))
from artss_harness import Artss, BUILD  # noqa: E402
from ccsds_ground import crc16  # noqa: E402

TCSEND = os.path.join(BUILD, "artss-tcsend")
APID = 16


def tc(opcode, data=0, seq=0, with_crc=True):
    body = bytes([0x20, 8, 1, 0, 1]) + struct.pack(">HI", opcode, data)
    hdr = struct.pack(">HHH", (1 << 12) | (1 << 11) | APID, (3 << 14) | seq, len(body) + 2 - 1)
    return hdr + body + (struct.pack(">H", crc16(hdr + body)) if with_crc else b"")


class TtcHostile(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss()
        cls.c = cls.sim.client()

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def value(self, name):
        return self.c.value(name)

    def wait(self, name, want, within=15.0):
        end = time.time() + within
        while time.time() < end and self.value(name) != want:
            time.sleep(0.1)
        self.assertEqual(self.value(name), want, name)

    def tcsend(self, *args):
        return subprocess.run([TCSEND, "--to", "127.0.0.1:%d" % self.sim.tc_port] + list(args),
                              capture_output=True, text=True, timeout=30)

    def test_defect3_full_telemetry_port_does_not_cost_a_telecommand(self):
        tms = [socket.create_connection(("127.0.0.1", self.sim.tm_port)) for _ in range(16)]
        try:
            time.sleep(0.3)
            acc = self.value("TC.ACC_COUNT")
            r = self.tcsend("TC_NOOP")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.wait("TC.ACC_COUNT", acc + 1)
            # The 17th telemetry client is refused in words, and the log says so.
            extra = socket.create_connection(("127.0.0.1", self.sim.tm_port), timeout=5)
            self.assertTrue(extra.recv(200).startswith(b"ARTSS: telemetry port full"))
            extra.close()
            log = "\n".join(self.c.ok("log --last 20").lines)
            self.assertIn("refused: the port has its 16 clients", log)
        finally:
            for s in tms:
                s.close()

    def test_defect3_full_telecommand_port_makes_tcsend_fail(self):
        tcs = [socket.create_connection(("127.0.0.1", self.sim.tc_port)) for _ in range(16)]
        try:
            time.sleep(0.3)
            acc = self.value("TC.ACC_COUNT")
            r = self.tcsend("TC_NOOP")
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("telecommand port full", r.stderr)
            time.sleep(0.5)
            self.assertEqual(self.value("TC.ACC_COUNT"), acc)
        finally:
            for s in tcs:
                s.close()
        time.sleep(0.3)
        self.assertEqual(self.tcsend("TC_NOOP").returncode, 0)

    def test_defect4_burst_beyond_the_queue_executes_completely(self):
        """300 telecommands in one write, an ARM before them and its critical command after:
        every one accepted and executed, none rejected, the ARM still there for its command."""
        acc, rej = self.value("TC.ACC_COUNT"), self.value("TC.REJ_COUNT")
        burst = tc(2, 33)  # TC_ARM TM_FRAME_RESET
        burst += b"".join(tc(1, seq=k + 1) for k in range(300))
        burst += tc(33, seq=302)  # TM_FRAME_RESET, critical
        s = socket.create_connection(("127.0.0.1", self.sim.tc_port), timeout=10)
        s.sendall(burst)
        self.wait("TC.ACC_COUNT", acc + 302, within=30)
        self.assertEqual(self.value("TC.REJ_COUNT"), rej)
        time.sleep(0.5)
        peer = "[127.0.0.1:%d]" % s.getsockname()[1]
        # The log names a client by address and port only, and the earlier tests' clients (of
        # either port) may have had this port number: only the lines from this connection's
        # own "connected" on are its.
        log = [l for l in self.c.ok("log --last 2000").lines if peer in l]
        start = max(i for i, l in enumerate(log) if "telecommand client: connected" in l)
        log = log[start:]
        self.assertEqual(sum("executed TC_NOOP" in l for l in log), 300)
        self.assertTrue(any("executed TM_FRAME_RESET" in l for l in log))
        bad = [l for l in log if "simulator not running" in l or "queue full" in l or
               "disconnected" in l]
        self.assertEqual(bad, [])
        s.close()

    def test_defect4_control_language_burst_refused_with_the_right_reason(self):
        """The control language's `tc` cannot wait: past the queue it is refused, reason 13."""
        ev = os.path.join(self.sim.dir, "burst.evt")
        with open(ev, "w") as f:
            f.write("".join("tc TC_NOOP\n" for _ in range(70)))
        acc, rej = self.value("TC.ACC_COUNT"), self.value("TC.REJ_COUNT")
        self.c.cmd("event load " + ev)
        time.sleep(1.0)
        # All 70 run within `event load`, in one tick: 64 fill the queue, 6 are refused.
        self.assertEqual(self.value("TC.ACC_COUNT") - acc, 64)
        self.assertEqual(self.value("TC.REJ_COUNT") - rej, 6)
        self.assertEqual(self.value("TC.LAST_REJECT"), 13)
        log = self.c.ok("log --last 200").lines
        self.assertEqual(sum("telecommand rejected: command queue full" in l for l in log), 6)

    def test_defect11_wrong_length_does_not_desynchronise(self):
        acc, rej = self.value("TC.ACC_COUNT"), self.value("TC.REJ_COUNT")
        s = socket.create_connection(("127.0.0.1", self.sim.tc_port), timeout=10)
        s.sendall(tc(1, seq=1, with_crc=False) + tc(1, seq=2) + tc(1, seq=3) + tc(1, seq=4))
        self.wait("TC.ACC_COUNT", acc + 3)
        self.assertEqual(self.value("TC.REJ_COUNT"), rej + 1)
        self.assertEqual(self.value("TC.LAST_REJECT"), 4)  # CRC: the length took 2 octets more
        # A header announcing a length no telecommand has, then good packets.
        bad = bytearray(tc(1, seq=5))
        bad[4:6] = struct.pack(">H", 200)
        s.sendall(bytes(bad) + tc(1, seq=6) + tc(1, seq=7))
        self.wait("TC.ACC_COUNT", acc + 5)
        log = "\n".join(self.c.ok("log --last 30").lines)
        self.assertIn("back in step after", log)
        s.close()


if __name__ == "__main__":
    unittest.main()

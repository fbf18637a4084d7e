"""System tests of the TTC link: the real artss binary, a ground station on its telemetry and
telecommand ports, the project's ground tools (artss-tmdump, artss-tcsend) and Wireshark's CCSDS
dissector (tshark). Packets are decoded here independently of the project's C decoder."""
import os
import random
import shutil
import socket
import struct
import subprocess
import tempfile
import time
import unittest

from artss_harness import Artss, BUILD, DATA

TMDUMP = os.path.join(BUILD, "artss-tmdump")
TCSEND = os.path.join(BUILD, "artss-tcsend")
TM_PACKET_LEN = 270  # 6 primary + 6 CUC + 256 frame words + 2 CRC
TAI_MINUS_1958 = 0  # CUC counts TAI seconds since 1958-01-01


def crc16(data, crc=0xFFFF):
    """CRC-16-CCITT as ECSS-E-ST-70-41C specifies (polynomial 0x1021, initial 0xFFFF)."""
    for b in data:
        crc ^= b << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else crc << 1
            crc &= 0xFFFF
    return crc


class Ground:
    """A ground station's telemetry receiver: CCSDS space packets back to back on TCP."""

    def __init__(self, port):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=20)
        self.buf = b""

    def packet(self):
        while len(self.buf) < 6 or len(self.buf) < 7 + struct.unpack(">H", self.buf[4:6])[0]:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise ConnectionError("telemetry port closed")
            self.buf += chunk
        n = 7 + struct.unpack(">H", self.buf[4:6])[0]
        pkt, self.buf = self.buf[:n], self.buf[n:]
        word0, seq, _ = struct.unpack(">HHH", pkt[:6])
        coarse, fine = struct.unpack(">IH", pkt[6:12])
        return {
            "version": word0 >> 13, "type": (word0 >> 12) & 1, "sec": (word0 >> 11) & 1,
            "apid": word0 & 0x7FF, "seqflags": seq >> 14, "seq": seq & 0x3FFF, "len": n,
            "time": coarse + fine / 65536.0, "data": pkt[12:-2],
            "crc_ok": crc16(pkt[:-2]) == struct.unpack(">H", pkt[-2:])[0], "bytes": pkt,
        }

    def frames(self, count, apid=100, within=30.0):
        out = []
        deadline = time.monotonic() + within
        while len(out) < count:
            if time.monotonic() > deadline:
                raise AssertionError("only %d of %d packets of APID %d in %g s"
                                     % (len(out), count, apid, within))
            p = self.packet()
            if p["apid"] == apid:
                out.append(p)
        return out

    def close(self):
        self.sock.close()


def tc_packet(opcode, data, apid, seq=0, crc_ok=True, pus=True, flag_pus=None):
    """A TC space packet built here, independently of artss-tcsend (docs/tmtc.md)."""
    body = bytes([0x20, 8, 1, 0, 1]) if pus else b""  # PUS-C: version 2, service 8/1, source 1
    body += struct.pack(">HI", opcode, data)
    flag = pus if flag_pus is None else flag_pus
    hdr = struct.pack(">HHH", (1 << 12) | ((1 if flag else 0) << 11) | apid, (3 << 14) | seq,
                      len(body) + 2 - 1)
    crc = crc16(hdr + body)
    return hdr + body + struct.pack(">H", crc if crc_ok else crc ^ 0x0100)


class Link(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss("--speed", "20")
        cls.c = cls.sim.client()
        # The spacecraft's TC APID, from the database the simulator loaded.
        with open(os.path.join(DATA, "spacecraft/artss-geo/tc.yaml")) as f:
            for line in f:
                if line.strip().startswith("apid:"):
                    cls.apid = int(line.split(":")[1].split("#")[0].strip(), 0)
                    break

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def setUp(self):
        if self.c.ok("status").field("state") == "paused":
            self.c.ok("continue")

    def send_tc(self, data):
        s = socket.create_connection(("127.0.0.1", self.sim.tc_port), timeout=10)
        s.sendall(data)
        time.sleep(0.05)
        s.close()

    def wait_value(self, name, pred, timeout=10):
        deadline = time.time() + timeout
        while time.time() < deadline:
            v = self.c.value(name)
            if pred(v):
                return v
            time.sleep(0.02)
        self.fail("%s never satisfied the condition (last %r)" % (name, v))

    def test_minor_frames_every_two_simulated_seconds(self):
        g = Ground(self.sim.tm_port)
        frames = g.frames(30)
        g.close()
        for a, b in zip(frames, frames[1:]):
            self.assertEqual((a["version"], a["type"], a["sec"], a["seqflags"]), (0, 0, 1, 3))
            self.assertTrue(b["crc_ok"])
            self.assertEqual(b["len"], TM_PACKET_LEN)
            self.assertEqual(b["seq"], (a["seq"] + 1) & 0x3FFF)
            # The time code is TAI: exactly 2 s apart, to the CUC resolution of 2^-16 s.
            self.assertAlmostEqual(b["time"] - a["time"], 2.0, delta=2.0 / 65536)
            fa, fb = a["data"], b["data"]
            self.assertEqual(fb[:3], bytes([0xFA, 0xF3, 0x20]))
            self.assertEqual(fb[3], (fa[3] + 1) % 25)
            self.assertEqual(struct.unpack(">H", fb[4:6])[0],
                             (struct.unpack(">H", fa[4:6])[0] + 1) & 0xFFFF)

    def test_tmdump_decodes_a_full_major_frame(self):
        p = subprocess.run([TMDUMP, "--connect", "127.0.0.1:%d" % self.sim.tm_port, "--major",
                            "--count", "52"], capture_output=True, text=True, timeout=60,
                           env=dict(os.environ, ARTSS_DATA_DIR=DATA))
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertIn("0 bad, 0 gaps", p.stdout)
        self.assertRegex(p.stdout, r"[1-9]\d* complete major frames")
        self.assertIn("FDM_LON", p.stdout)

    def test_telecommand_is_verified_in_telemetry(self):
        acc0 = self.c.value("TC.ACC_COUNT")
        r = subprocess.run([TCSEND, "--to", "127.0.0.1:%d" % self.sim.tc_port, "TC_NOOP"],
                           capture_output=True, text=True, timeout=20,
                           env=dict(os.environ, ARTSS_DATA_DIR=DATA))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.wait_value("TC.ACC_COUNT", lambda v: v == acc0 + 1)
        # The counter reaches the ground in the next minor frames: decode them with artss-tmdump.
        p = subprocess.run([TMDUMP, "--connect", "127.0.0.1:%d" % self.sim.tm_port, "--count",
                            "2"], capture_output=True, text=True, timeout=60,
                           env=dict(os.environ, ARTSS_DATA_DIR=DATA))
        line = [l for l in p.stdout.splitlines() if l.strip().startswith("TC_ACC_COUNT")][-1]
        self.assertEqual(float(line.split()[1]), acc0 + 1)
        self.assertEqual(self.c.value("TC.LAST_OPCODE"), 1)
        log = self.c.ok("log --last 30").lines
        self.assertTrue(any("executed TC_NOOP" in l for l in log), log)

    def test_malformed_telecommands_are_rejected_with_their_reason(self):
        noop, arm, reset = 0x0001, 0x0002, 0x0020  # reset: critical (TC_CNT_RESET)
        cases = [
            (tc_packet(noop, 0, self.apid, crc_ok=False), 4),        # bad CRC
            (tc_packet(noop, 0, self.apid)[:-3], None),              # truncated: waits, no verdict
            (tc_packet(0x7777, 0, self.apid), 8),                    # unknown opcode
            (tc_packet(0x0012, 7, self.apid), 9),                    # TM_MODE 7: no such state
            (tc_packet(noop, 0, (self.apid + 1) & 0x7FF), 6),        # unknown APID
            (tc_packet(reset, 0, self.apid), 10),                    # critical without arm
        ]
        for pkt, reason in cases:
            rej0 = self.c.value("TC.REJ_COUNT")
            self.send_tc(pkt)
            if reason is None:
                time.sleep(0.3)
                self.assertEqual(self.c.value("TC.REJ_COUNT"), rej0)
                continue
            self.wait_value("TC.REJ_COUNT", lambda v: v == rej0 + 1)
            self.assertEqual(self.c.value("TC.LAST_REJECT"), reason)
        # A packet whose length field disagrees with its secondary-header flag.
        rej0 = self.c.value("TC.REJ_COUNT")
        self.send_tc(tc_packet(noop, 0, self.apid, pus=False, flag_pus=True))
        self.wait_value("TC.REJ_COUNT", lambda v: v == rej0 + 1)
        self.assertEqual(self.c.value("TC.LAST_REJECT"), 2)
        # The critical counter reset goes through once armed: it sets both counters to zero.
        self.send_tc(tc_packet(arm, reset, self.apid) + tc_packet(reset, 0, self.apid))
        self.wait_value("TC.REJ_COUNT", lambda v: v == 0)
        self.assertEqual(self.c.value("TC.ACC_COUNT"), 0)

    def test_random_bytes_are_skipped_and_the_next_packet_accepted(self):
        """3200 random octets are at most a few rejected packets and then octets skipped while
        hunting; the valid packet that follows them on the same connection is accepted."""
        rej0 = self.c.value("TC.REJ_COUNT")
        acc0 = self.c.value("TC.ACC_COUNT")
        skip0 = self.c.value("LINK.TC_SKIPPED")
        s = socket.create_connection(("127.0.0.1", self.sim.tc_port), timeout=10)
        rnd = random.Random(4)
        garbage = bytes(rnd.randrange(256) for _ in range(3200))
        s.sendall(garbage + tc_packet(1, 0, self.apid, seq=9))
        deadline = time.time() + 10
        while self.c.value("TC.ACC_COUNT") < acc0 + 1 and time.time() < deadline:
            time.sleep(0.1)
        self.assertEqual(self.c.value("TC.ACC_COUNT"), acc0 + 1)
        self.assertGreater(self.c.value("TC.REJ_COUNT"), rej0)
        # Every garbage octet is either in a rejected packet or skipped (LINK.TC_SKIPPED is a
        # 16-bit counter: no wrap within this test).
        self.assertGreater(self.c.value("LINK.TC_SKIPPED") - skip0, 3200 - 19 * 40)
        log = self.c.ok("log --last 60").lines
        self.assertTrue(any("back in step after" in l for l in log), log)
        s.close()
        self.assertEqual(self.c.ok("status").field("state"), "running")

    def test_pause_stops_frames_and_continue_resumes_the_counter(self):
        g = Ground(self.sim.tm_port)
        last = g.frames(1)[0]
        self.c.ok("pause")
        g.sock.settimeout(0.2)
        # Frames already queued may still arrive; after that nothing while paused.
        try:
            while True:
                last = g.frames(1)[0]
        except socket.timeout:
            pass
        g.sock.settimeout(1.0)
        with self.assertRaises(socket.timeout):
            g.frames(1)
        self.c.ok("continue")
        g.sock.settimeout(10)
        nxt = g.frames(1)[0]
        self.assertEqual(struct.unpack(">H", nxt["data"][4:6])[0],
                         (struct.unpack(">H", last["data"][4:6])[0] + 1) & 0xFFFF)
        g.close()

    def test_dwell_changes_the_rate(self):
        tmdump = subprocess.run([TMDUMP, "--list"], capture_output=True, text=True, timeout=20,
                                env=dict(os.environ, ARTSS_DATA_DIR=DATA))
        param = next(int(l.split()[0]) for l in tmdump.stdout.splitlines()
                     if "FDM_ROLL" in l and l.split()[0].isdigit())
        g = Ground(self.sim.tm_port)
        self.send_tc(tc_packet(0x0010, param, self.apid))
        dwell = g.frames(8, apid=101)
        for a, b in zip(dwell, dwell[1:]):
            self.assertAlmostEqual(b["time"] - a["time"], 0.25, delta=2.0 / 65536)
        self.send_tc(tc_packet(0x0011, 0, self.apid))
        self.wait_value("TM.MODE", lambda v: v == 0)
        g.close()
        g = Ground(self.sim.tm_port)
        with self.assertRaisesRegex(AssertionError, "only 0 of 1 packets of APID 101"):
            g.frames(1, apid=101, within=3.0)
        g.close()

    def test_a_stalled_ground_client_loses_only_its_own_data(self):
        stalled = socket.create_connection(("127.0.0.1", self.sim.tm_port))
        stalled.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        self.c.ok("speed max")
        # What the stalled client can hold back before it loses packets: its 1 MB allowance
        # (docs/tmtc.md) plus the kernel's socket buffers (the sender's grows to tcp_wmem's
        # maximum, 4 MB by default; the receiver's is 4 KB here): under 6 MB, which the 270-octet
        # minor frame every 2 s fills in 6e6 / 135 = 44,000 simulated seconds. Waiting on
        # simulated time rather than on the clock keeps the test right however slow the build
        # (sanitizers) or the machine (load).
        t0 = self.c.value("SIM.TIME")
        dropped = False
        while not dropped and self.c.value("SIM.TIME") - t0 < 60000:
            time.sleep(0.5)
            log = self.c.ok("log --last 4000 --severity warning").lines
            dropped = any("telemetry packets dropped" in l for l in log)
        self.c.ok("speed 20")
        self.assertTrue(dropped, "a stalled telemetry client was never cut short")
        g = Ground(self.sim.tm_port)
        self.assertEqual(len(g.frames(3)), 3)
        g.close()
        stalled.close()


@unittest.skipUnless(shutil.which("tshark"), "tshark (Debian package tshark) is not installed")
class Wireshark(unittest.TestCase):
    """Wireshark's CCSDS dissector reads the packets as received on the telemetry port. It has no
    TCP port of its own, so each packet goes into a pcap record of link type USER0 (147), which
    tshark is told to dissect as CCSDS."""

    def test_tshark_decodes_every_ccsds_header(self):
        sim = Artss("--speed", "50")
        try:
            g = Ground(sim.tm_port)
            raw = []
            while len(raw) < 60:
                p = g.packet()
                raw.append(p)
            g.close()
        finally:
            sim.stop()
        cap = os.path.join(tempfile.mkdtemp(), "tm.pcap")
        with open(cap, "wb") as f:
            f.write(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 65535, 147))
            for i, p in enumerate(raw):
                f.write(struct.pack("<IIII", i, 0, len(p["bytes"]), len(p["bytes"])))
                f.write(p["bytes"])
        out = subprocess.run(["tshark", "-r", cap, "-o",
                              'uat:user_dlts:"User 0 (DLT=147)","ccsds","0","","0",""',
                              "-T", "fields", "-e", "ccsds.apid", "-e", "ccsds.seqnum",
                              "-e", "ccsds.length", "-e", "ccsds.type"],
                             capture_output=True, text=True, timeout=60)
        rows = [r.split("\t") for r in out.stdout.splitlines() if r.strip()]
        self.assertEqual(len(rows), len(raw), out.stderr)
        for r, p in zip(rows, raw):
            self.assertEqual(int(r[0]), p["apid"])
            self.assertEqual(int(r[1]), p["seq"])
            # Wireshark shows the length field as sent: total length minus 7.
            self.assertEqual(int(r[2]), p["len"] - 7)
            self.assertEqual(int(r[3]), 0)  # telemetry

    def test_tshark_captures_udp_telemetry_live(self):
        """The UDP transport (--tm udp:HOST:PORT): one space packet per datagram, so Wireshark
        told that the port carries CCSDS dissects every datagram as one packet, live on lo."""
        rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        rx.bind(("127.0.0.1", 0))
        port = rx.getsockname()[1]
        # Stops by itself after 10 datagrams (a fixed duration is too short on a busy machine).
        cap = subprocess.Popen(["tshark", "-i", "lo", "-f", "udp dst port %d" % port, "-c", "10",
                                "-l", "-d", "udp.port==%d,ccsds" % port,
                                "-T", "fields", "-e", "ccsds.apid", "-e", "ccsds.length",
                                "-e", "udp.length"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        while "Capturing on" not in cap.stderr.readline():  # listening from here on
            self.assertIsNone(cap.poll(), "tshark could not capture on lo")
        sim = Artss("--speed", "10", "--tm", "udp:127.0.0.1:%d" % port)
        try:
            rx.settimeout(5.0)
            got = []
            while len(got) < 10:
                d, _ = rx.recvfrom(65536)
                got.append(d)
            out, err = cap.communicate(timeout=120)  # it has seen the same datagrams
        finally:
            if cap.poll() is None:
                cap.kill()
                cap.wait()
            sim.stop()
            rx.close()
        rows = [r.split("\t") for r in out.splitlines() if r.strip()]
        self.assertGreaterEqual(len(rows), 10, err)
        for r in rows:
            self.assertEqual(int(r[0]), 100)
            self.assertEqual(int(r[1]), TM_PACKET_LEN - 7)
            self.assertEqual(int(r[2]), TM_PACKET_LEN + 8)  # the UDP header and one packet
        for d in got:
            self.assertEqual(len(d), TM_PACKET_LEN)


if __name__ == "__main__":
    unittest.main()

"""Recording and replay with each link profile, as a ground system sees them: a live artss records
while a ground station reads its TM port; the recording must hold exactly a stretch of what that
station received (bare space packets in the default profile; in the ccsds profile TM frames behind
their sync marker, Reed-Solomon coded and randomised), `artss replay` must serve it so that artss-tmdump (with the
matching --link) finds a clean stream, `artss export --ccsds` must give the same octets, and meta
must name the unit and the link. Everything over real sockets."""
import os
import shutil
import socket
import struct
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "../system"))
from artss_harness import ARTSS, BUILD, DATA, Artss, data_with_link, start_replay  # noqa: E402
from ccsds_ground import Deframer  # noqa: E402

TMDUMP = os.path.join(BUILD, "artss-tmdump")
ASM = bytes.fromhex("1ACFFC1D")
FRAME_LEN = 223  # shorter than a minor frame packet (270): packets span frames
LINK = """profile: ccsds
spacecraft_id: 0x2A
tm:
  frame_length: %d
  randomise: true
  reed_solomon: 1       # 32 check symbols after the frame, randomised with it
""" % FRAME_LEN
RS_PARITY = 32


class Station:
    """A ground station reading the TM port into one buffer, on its own thread."""

    def __init__(self, port):
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=30)
        self.buf = bytearray()
        self.done = threading.Event()
        self.th = threading.Thread(target=self.run, daemon=True)
        self.th.start()

    def run(self):
        while not self.done.is_set():
            try:
                chunk = self.sock.recv(65536)
            except socket.timeout:
                continue
            if not chunk:
                break
            self.buf += chunk

    def close(self):
        self.done.set()
        self.th.join(60)
        self.sock.close()
        return bytes(self.buf)


class RecordingByLink(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="artss-reclink-db-")
        self.data = None

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)
        if self.data:
            shutil.rmtree(self.data, ignore_errors=True)

    def record_live(self, data, scenario):
        """Records about 60 s of simulated time from a live artss while a station reads its TM
        port; returns the database, the recorded units and what the station received."""
        db = os.path.join(self.dir, "live.db")
        sim = Artss("--data-dir", data, scenario=scenario)
        try:
            c = sim.client()
            st = Station(sim.tm_port)
            c.ok("speed 20")
            time.sleep(0.5)
            c.ok("record start --file %s" % db)
            t0 = c.value("SIM.TIME")
            while c.value("SIM.TIME") < t0 + 60:
                time.sleep(0.2)
            c.ok("record stop")
            # What the recording ends with has reached the station a moment later.
            t1 = c.value("SIM.TIME")
            while c.value("SIM.TIME") < t1 + 6:
                time.sleep(0.2)
            got = st.close()
            c.close()
        finally:
            sim.stop()
        con = sqlite3.connect(db)
        units = [bytes(r[0]) for r in con.execute("SELECT data FROM tm ORDER BY seq")]
        meta = dict(con.execute("SELECT key, value FROM meta"))
        con.close()
        self.assertGreater(len(units), 20)
        # Exactly a stretch of what the ground received, unit after unit, nothing in between.
        self.assertIn(b"".join(units), got)
        return db, units, meta

    def replay_to_tmdump(self, db, data, link_args):
        """Serves the recording with artss replay and decodes it with artss-tmdump over TCP."""
        p, port = start_replay(db, "max")
        try:
            d = subprocess.run([TMDUMP, "--connect", "127.0.0.1:%d" % port, "--quiet",
                                "--data-dir", data] + link_args, capture_output=True, text=True,
                               timeout=120)
            self.assertEqual(p.wait(timeout=60), 0)
            return d
        finally:
            if p.poll() is None:
                p.kill()
            p.stdout.close()
            p.stderr.close()

    def export_ccsds(self, db, units):
        raw = os.path.join(self.dir, "tm.bin")
        r = subprocess.run([ARTSS, "export", db, "--ccsds", "-o", raw], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(raw, "rb") as f:
            self.assertEqual(f.read(), b"".join(units))
        return raw

    def test_packet_profile(self):
        db, units, meta = self.record_live(DATA, "default")
        self.assertEqual(meta["tm_unit"], "ccsds-space-packet")
        self.assertTrue(meta["link"].startswith("packet"), meta["link"])
        for u in units:  # whole space packets: the length field says the unit's length
            self.assertEqual(((u[4] << 8) | u[5]) + 7, len(u))
        d = self.replay_to_tmdump(db, DATA, [])
        self.assertEqual(d.returncode, 0, d.stdout + d.stderr)
        self.assertIn("0 bad, 0 gaps", d.stdout)
        raw = self.export_ccsds(db, units)
        d = subprocess.run([TMDUMP, "--file", raw, "--quiet", "--data-dir", DATA],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(d.returncode, 0, d.stdout + d.stderr)

    def test_ccsds_profile_records_the_frames_the_ground_received(self):
        self.data = data_with_link("artss-reclink-", "rtest", LINK, "rec-link")
        db, units, meta = self.record_live(self.data, "rec-link")
        self.assertEqual(meta["tm_unit"], "ccsds-tm-frame-asm")
        self.assertIn("frame_length %d" % FRAME_LEN, meta["link"])
        self.assertIn("randomise true reed_solomon 1", meta["link"])
        for u in units:  # each a frame behind its marker, its check symbols after it
            self.assertEqual(u[:4], ASM)
            self.assertEqual(len(u), 4 + FRAME_LEN + RS_PARITY)
        d = self.replay_to_tmdump(db, self.data, ["--link", "rtest"])
        self.assertEqual(d.returncode, 0, d.stdout + d.stderr)
        self.assertIn("bad 0, missing 0, octets skipped 0", d.stdout)
        self.assertRegex(d.stdout, r"frames: %d \(" % len(units))
        self.assertIn("0 bad, 0 gaps", d.stdout)
        raw = self.export_ccsds(db, units)
        d = subprocess.run([TMDUMP, "--file", raw, "--quiet", "--data-dir", self.data,
                            "--link", "rtest"], capture_output=True, text=True, timeout=60)
        self.assertEqual(d.returncode, 0, d.stdout + d.stderr)
        # pcapng: the space packets the frames carry, as an independent deframer (written
        # from the CCSDS standards, tests/system/ccsds_ground.py) rebuilds them from the
        # recorded stream, each decoded by Wireshark's CCSDS dissector with no option.
        g = Deframer({"ccsds.tm.frame_length": FRAME_LEN, "ccsds.spacecraft_id": 0x2A,
                      "ccsds.tm.randomise": True, "ccsds.tm.ocf": True, "ccsds.tm.fecf": True})
        # (This deframer knows no Reed-Solomon: it takes the frames without their check
        # symbols, which the randomiser covers after the frame, so the frame reads the same.)
        g.stream(b"".join(u[:4 + FRAME_LEN] for u in units))
        self.assertEqual((g.frames, g.bad, g.mc_gaps), (len(units), 0, 0))
        want = [pkt for _, pkt in g.packets]
        self.assertGreater(len(want), 20)
        cap = os.path.join(self.dir, "tm.pcapng")
        r = subprocess.run([ARTSS, "export", db, "--pcapng", "-o", cap], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(pcapng_payloads(cap), want)
        if shutil.which("tshark"):
            out = subprocess.run(["tshark", "-r", cap, "-T", "fields", "-e", "ccsds.apid", "-e",
                                  "ccsds.seqnum"], capture_output=True, text=True, timeout=60)
            rows = [tuple(int(x) for x in l.split("\t")) for l in out.stdout.splitlines()
                    if l.strip()]
            self.assertEqual(rows, [(((p[0] & 7) << 8) | p[1], ((p[2] & 0x3F) << 8) | p[3])
                                    for p in want], out.stderr)


def pcapng_payloads(path):
    """The packets of a pcapng file's Enhanced Packet Blocks, behind the 16-octet upper-PDU
    header naming the dissector (docs/operations.md, "pcapng")."""
    with open(path, "rb") as f:
        b = f.read()
    out, i = [], 0
    while i < len(b):
        kind, total = struct.unpack("<II", b[i:i + 8])
        if kind == 6:
            cap = struct.unpack("<I", b[i + 20:i + 24])[0]
            body = b[i + 28:i + 28 + cap]
            assert body[:16] == bytes([0, 12, 0, 8]) + b"ccsds" + bytes(7), body[:16]
            out.append(body[16:])
        i += total
    return out

if __name__ == "__main__":
    unittest.main()

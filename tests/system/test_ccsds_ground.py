"""The simulator as a control centre's ground system sees it on the standard CCSDS link (scenario
link profile `ccsds`): the ground here knows only the exported XTCE document (decoding, commands
and, as ancillary data, the link settings) and the CCSDS standards (tests/system/ccsds_ground.py).
Over TCP and over UDP it deframes the live TM frames, rebuilds packets across frame boundaries,
decodes every parameter and compares each with the simulator's pool at the same tick; it sends
telecommands as CLTUs under COP-1, through a frame loss (retransmission) and a lockout (Unlock),
and checks the CLCW; and it sends the link bad input and checks each refusal's counter and reason.
"""
import os
import re
import shutil
import socket
import struct
import subprocess
import time
import unittest

from artss_harness import ARTSS, Artss, data_with_link
from ccsds_ground import Deframer, Fop, Xtce, clcw_fields, cltu, tc_frame, TC_PN

LINK = """profile: ccsds
pus: true
pus_services: {time_report_frames: 2}
spacecraft_id: 0x2A
tm:
  frame_length: 223     # shorter than a minor frame packet (270): every packet spans frames
  randomise: true
tc:
  randomise: true
  frame_max: 64
  window: 10
"""


def make_data(link=LINK):
    """A copy of the data tree with the test link profile LINK and its scenario ccsds-test."""
    return data_with_link("artss-ccsds-", "test", link, "ccsds-test")


def export_xtce(data):
    out = os.path.join(data, "artss-geo.xml")
    subprocess.run([ARTSS, "export", "xtce", "--data-dir", data, "--link", "test", "-o", out],
                   check=True)
    return Xtce(out)


def tm_sources(data):
    """The oracle's map from TM parameter to pool entry (tm.yaml: only the test's oracle uses it;
    the decoder works from the XTCE alone)."""
    src = {}
    name = None
    with open(os.path.join(data, "spacecraft/artss-geo/tm.yaml")) as f:
        for line in f:
            m = re.match(r"\s*- name: (\w+)", line)
            if m:
                name = m.group(1)
            m = re.match(r"\s*source: (\S+)", line)
            if m and name:
                src[name] = m.group(1)
    return src


def two_bit_errors(c):
    """Two bits wrong in the first codeblock: detected, not correctable (minimum distance 4)."""
    c = bytearray(c)
    c[2] ^= 0x81
    return bytes(c)


class Ground(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.data = make_data()
        cls.x = export_xtce(cls.data)
        cls.sim = Artss("--paused", "--data-dir", cls.data, scenario="ccsds-test")
        cls.c = cls.sim.client()
        cls.tm = socket.create_connection(("127.0.0.1", cls.sim.tm_port), timeout=10)
        cls.tc = socket.create_connection(("127.0.0.1", cls.sim.tc_port), timeout=10)
        cls.df = Deframer(cls.x.link)
        cls.fop = Fop(cls.x.link, cls.tc.sendall)

    @classmethod
    def tearDownClass(cls):
        cls.tm.close()
        cls.tc.close()
        cls.c.close()
        cls.sim.stop()
        shutil.rmtree(cls.data, ignore_errors=True)

    def pump(self, seconds):
        end = time.time() + seconds
        self.tm.settimeout(0.2)
        while time.time() < end:
            try:
                chunk = self.tm.recv(65536)
            except socket.timeout:
                continue
            self.assertTrue(chunk, "telemetry closed")
            self.df.stream(chunk)

    def wait_clcw(self, pred, within=10.0):
        end = time.time() + within
        while time.time() < end:
            self.pump(0.3)
            if self.df.clcw is not None and pred(clcw_fields(self.df.clcw)):
                return clcw_fields(self.df.clcw)
        self.fail("CLCW never satisfied the condition; last %s"
                  % (clcw_fields(self.df.clcw) if self.df.clcw else None))

    def test_1_link_settings_come_from_the_xtce(self):
        link = self.x.link
        self.assertEqual(link["link.profile"], "ccsds")
        self.assertEqual(link["ccsds.tm.frame_length"], 223)
        self.assertEqual(link["ccsds.spacecraft_id"], 0x2A)
        self.assertEqual(link["ccsds.tm.asm"], "1ACFFC1D")

    def test_2_every_parameter_against_the_pool(self):
        """Runs to T+6 s, where an event file pauses the simulation at the tick of the third minor
        frame: the pool then holds exactly what that frame sampled."""
        ev = os.path.join(self.data, "pause.evt")
        with open(ev, "w") as f:
            f.write("T+6 pause\n")
        self.c.ok("event load " + ev)
        self.c.ok("start")
        end = time.time() + 30
        while self.c.ok("status").field("state") != "paused" and time.time() < end:
            self.pump(0.3)
        self.pump(1.0)
        frames = [p for vc, p in self.df.packets if struct.unpack(">H", p[:2])[0] & 0x7FF == 100]
        self.assertGreaterEqual(len(frames), 3)
        self.assertGreater(self.df.frames, 3 * 270 // (223 - 12))  # packets spanned frames
        last = self.x.decode(frames[-1])
        self.assertEqual(last["MINOR_FRAME_ID"][1], 2)
        # The packet time is the frame's simulation time: 6 s after the epoch, in TAI.
        epoch_tai = self.x.decode(frames[0])["PACKET_TIME"][0] - 2.0
        self.assertAlmostEqual(last["PACKET_TIME"][0] - epoch_tai, 6.0, delta=1.0 / 65536)
        src = tm_sources(self.data)
        compared = 0
        for name, (eng, raw) in last.items():
            if name not in src:
                continue
            r = self.c.ok("get " + src[name]).lines[0].split()
            if r[-1] != "valid" and "forced" not in r:
                self.assertEqual(raw, 0, name)  # an invalid entry is sent as raw 0
                continue
            if isinstance(eng, str):  # a state: its raw value is the pool's
                self.assertEqual(raw, round(float(r[1])), name)
            else:
                q = self.x.quantum(name)
                tol = abs(float(r[1])) * 6e-8 if q is None else q * (1 + 1e-9) + 1e-12
                if name in ("SIM_LOAD", "SIM_SPEED"):
                    continue  # health figures written after the tick, about the last interval
                self.assertLessEqual(abs(eng - float(r[1])), tol, "%s: frame %r pool %s"
                                     % (name, eng, r[1]))
            compared += 1
        self.assertGreater(compared, 60)
        self.assertEqual(self.df.bad, 0)
        self.assertEqual(self.df.mc_gaps, 0)
        self.c.ok("continue")

    def acc(self):
        return self.c.value("TC.ACC_COUNT")

    def wait_value(self, name, want, within=10.0):
        end = time.time() + within
        while time.time() < end:
            if self.c.value(name) == want:
                return
            self.pump(0.2)
        self.assertEqual(self.c.value(name), want, name)

    def test_3_commands_through_cop1_with_loss_and_lockout(self):
        self.c.ok("continue") if self.c.ok("status").field("state") == "paused" else None
        acc0 = self.acc()
        noop = self.x.command("TC_NOOP", seq=1)
        self.fop.ad(noop)
        self.wait_value("TC.ACC_COUNT", acc0 + 1)
        c = self.wait_clcw(lambda c: c["vr"] == 1)
        self.assertEqual((c["cop"], c["lockout"], c["retransmit"]), (1, 0, 0))
        # A frame lost on the uplink: the next one is ahead of V(R), the FARM asks for
        # retransmission, the ground resends both and both execute once.
        self.c.ok("anomaly inject link.tc_frame_loss frames=1")
        self.pump(0.3)  # the fault reaches the link on the next tick
        self.fop.ad(self.x.command("TC_NOOP", seq=2))
        self.fop.ad(self.x.command("TC_NOOP", seq=3))
        c = self.wait_clcw(lambda c: c["retransmit"] == 1)
        self.assertEqual(c["vr"], 1)
        self.fop.clcw(self.df.clcw)
        self.wait_clcw(lambda c: c["vr"] == 3 and c["retransmit"] == 0)
        self.wait_value("TC.ACC_COUNT", acc0 + 3)
        # Lockout: AD frames are discarded until the ground sends Unlock.
        self.c.ok("anomaly inject link.farm_lockout")
        self.pump(0.3)
        self.wait_clcw(lambda c: c["lockout"] == 1)
        self.fop.ad(self.x.command("TC_NOOP", seq=4))
        self.pump(1.0)
        self.assertEqual(self.acc(), acc0 + 3)
        self.assertEqual(self.c.ok("get LINK.FARM_STATE").lines[0].split()[1], "3")
        self.fop.unlock()
        self.wait_clcw(lambda c: c["lockout"] == 0)
        c = self.fop.clcw(self.df.clcw)
        self.fop.resend(c["vr"])  # V(R) still 3: the discarded frame 3 goes again (FOP timer)
        self.wait_value("TC.ACC_COUNT", acc0 + 4)
        self.wait_clcw(lambda c: c["vr"] == 4)
        # A data word through the XTCE argument: dwell on parameter 3 (Type-BD: no sequence).
        self.fop.bd(self.x.command("TM_DWELL_ON", 3, seq=5))
        self.wait_value("TM.MODE", 1)
        self.fop.bd(self.x.command("TM_DWELL_OFF", seq=6))
        self.wait_value("TM.MODE", 0)

    def test_4_bad_input_is_refused_with_counter_and_reason(self):
        self.c.ok("continue") if self.c.ok("status").field("state") == "paused" else None
        link = self.x.link
        scid, rnd = link["ccsds.spacecraft_id"], True
        noop = self.x.command("TC_NOOP", seq=9)
        cases = [
            # (what is sent, counter that moves, LINK.LAST_REJECT afterwards)
            (lambda: two_bit_errors(cltu(tc_frame(scid, 0, 0, noop, bypass=True), rnd)),
             "LINK.CLTU_REJ", 20),
            (lambda: cltu(tc_frame(scid ^ 1, 0, 0, noop, bypass=True), rnd), "LINK.FRAME_REJ", 6),
            (lambda: cltu(tc_frame(scid, 0, 0, noop * 3, bypass=True), rnd), "LINK.FRAME_REJ", 3),
            (lambda: cltu(tc_frame(scid, 0, 0, noop, bypass=True)[:-1] + b"\x00", rnd),
             "LINK.FRAME_REJ", 4),
            (lambda: cltu(tc_frame(scid, 0, 200, noop), rnd), "LINK.FRAME_REJ", 33),
        ]
        for make, counter, reason in cases:
            n0 = self.c.value(counter)
            self.tc.sendall(make())
            self.wait_value(counter, n0 + 1)
            self.assertEqual(self.c.value("LINK.LAST_REJECT"), reason, counter)
        self.fop.unlock()  # the last case locked the FARM out
        self.wait_clcw(lambda c: c["lockout"] == 0)
        # Garbage between CLTUs is skipped, counted, and the next CLTU is taken.
        skip0, acc0 = self.c.value("LINK.TC_SKIPPED"), self.acc()
        self.tc.sendall(b"\x00\x11\xEB\x22" * 50 +
                        cltu(tc_frame(scid, 0, 0, noop, bypass=True), rnd))
        self.wait_value("TC.ACC_COUNT", acc0 + 1)
        self.assertGreaterEqual(self.c.value("LINK.TC_SKIPPED") - skip0, 200)
        log = "\n".join(self.c.ok("log --last 80").lines)
        for why in ("wrong spacecraft id", "frame too long", "bad FECF",
                    "outside the window: lockout", "uncorrectable codeblock"):
            self.assertIn(why, log)
        self.assertTrue(self.sim.alive())

    def reports(self, service, subtype):
        out = []
        for vc, p in self.df.packets:
            if struct.unpack(">H", p[:2])[0] & 0x7FF != 16:
                continue
            v = self.x.decode(p)
            if v["PUS_SERVICE"][1] == service and v["PUS_SUBTYPE"][1] == subtype:
                out.append(v)
        return out

    def wait_report(self, service, subtype, pred=lambda v: True, within=10.0):
        end = time.time() + within
        while time.time() < end:
            got = [v for v in self.reports(service, subtype) if pred(v)]
            if got:
                return got[-1]
            self.pump(0.3)
        self.fail("no TM[%d,%d] matching" % (service, subtype))

    def test_5_pus_services(self):
        """Service 1 for every stage the flags ask for, failures with the reject reason; 17
        answers; 3 carries the prime parameters as the minor frame of the same time does; 9
        reports the time with its P-field; 5 reports the limit transition a rejection causes
        and the spacecraft's own events with their text."""
        self.c.ok("continue") if self.c.ok("status").field("state") == "paused" else None
        seq = 77
        self.fop.bd(self.x.command("TC_NOOP", seq=seq))
        for sub in (1, 3, 5, 7):
            self.wait_report(1, sub, lambda v: v["REQ_SEQ_CTRL"][1] == 0xC000 | seq)
        self.fop.bd(self.x.command("PUS_ARE_YOU_ALIVE", seq=78))
        self.wait_report(17, 2)
        self.wait_report(1, 7, lambda v: v["REQ_SEQ_CTRL"][1] == 0xC000 | 78)
        # An unknown opcode: acceptance failure with reason 8, and TC_REJ_COUNT's soft limit.
        bad = bytearray(self.x.command("TC_NOOP", seq=79))
        bad[11:13] = b"\x77\x77"
        bad[-2:] = struct.pack(">H", __import__("ccsds_ground").crc16(bytes(bad[:-2])))
        self.c.ok("tc TC_ARM TC_CNT_RESET")
        self.c.ok("tc TC_CNT_RESET")  # from nominal, so that the rejection is a transition
        self.pump(3.0)
        self.fop.bd(bytes(bad))
        fail = self.wait_report(1, 2, lambda v: v["REQ_SEQ_CTRL"][1] == 0xC000 | 79)
        self.assertEqual(fail["FAILURE_CODE"][1], 8)
        ev = self.wait_report(5, 2, lambda v: v.get("EVENT_TO", (0, 0))[1] == 2)
        self.assertEqual(ev["EVENT_FROM"][1], 0)
        self.assertNotIn("EVENT_TEXT", ev)
        # One of the spacecraft's own events: a heater disabled by telecommand, reported with the
        # thermal model's number and the event log's text, decoded from the XTCE alone.
        self.c.ok("tc THM_HTR_DIS 1")
        own = self.wait_report(5, 1, lambda v: "disabled" in v.get("EVENT_TEXT", ("", ""))[0])
        logged = [l for l in self.c.ok("log --last 50").lines if "thermal" in l and "disabled" in l]
        self.assertTrue(logged)
        self.assertIn(own["EVENT_TEXT"][0], logged[-1])
        self.assertGreaterEqual(own["EVENT_ID"][1], 0x8000)
        self.assertNotIn("EVENT_FROM", own)
        self.c.ok("tc THM_HTR_ENA 1")
        # Housekeeping against the minor frame of the same time.
        hk = self.wait_report(3, 25)
        frames = {round(self.x.decode(p)["PACKET_TIME"][0], 3): self.x.decode(p)
                  for vc, p in self.df.packets
                  if struct.unpack(">H", p[:2])[0] & 0x7FF == 100}
        mf = frames[round(hk["PUS_TIME"][0], 3)]
        same = [k for k in hk if k in mf and not k.startswith(("CCSDS", "PUS", "PACKET"))]
        self.assertGreater(len(same), 40)
        for k in same:
            self.assertEqual(hk[k][1], mf[k][1], k)
        t = self.wait_report(9, 2)
        self.assertEqual(t["TIME_PFIELD"][1], 0x1E)
        self.assertEqual(t["TIME_REPORT"][0], t["PUS_TIME"][0])

    def test_6_tm_frame_faults_for_training(self):
        """The anomaly framework loses and damages TM frames: the ground sees a master channel
        gap of exactly the frames lost and a FECF failure for the damaged one, and recovers."""
        self.c.ok("continue") if self.c.ok("status").field("state") == "paused" else None
        self.pump(1.0)
        gaps0, bad0 = self.df.mc_gaps, self.df.bad
        self.c.ok("anomaly inject link.tm_frame_loss frames=2")
        self.c.ok("anomaly inject link.tm_frame_corrupt frames=1")
        end = time.time() + 15
        while time.time() < end and (self.df.mc_gaps < gaps0 + 3 or self.df.bad < bad0 + 1):
            self.pump(0.5)
        # Two lost, and the damaged one is not counted as received either: three missing.
        self.assertEqual(self.df.mc_gaps - gaps0, 3)
        self.assertEqual(self.df.bad - bad0, 1)
        n = len(self.df.packets)
        self.pump(4.5)
        self.assertGreater(len(self.df.packets), n)  # packets flow again


LINK_RS = """profile: ccsds
spacecraft_id: 0x2A
tm:
  frame_length: 1115    # 223 x 5: Reed-Solomon (255,223) at interleaving depth 5
  reed_solomon: 5
  randomise: true
"""


class GroundReedSolomon(unittest.TestCase):
    """The Reed-Solomon option: codeblocks taken live from the TM port, spoilt on the way as a
    noisy channel would (symbol errors in every codeword, after coding and randomising), are
    restored by the ground's decoder (artss-tmdump) up to the code's 16 symbols per codeword,
    and a codeblock beyond that is reported, not passed on as good."""

    UNIT = 4 + 255 * 5

    def spoil(self, unit, codeword, errors, salt):
        """`errors` distinct symbols of codeword `codeword` (131.0-B interleaving: symbol k of
        codeword j is octet j + 5k of the codeblock after the marker)."""
        for e in range(errors):
            k = (salt * 37 + e * 11) % 255
            unit[4 + codeword + 5 * k] ^= 1 + (salt + e) % 255

    def test_symbol_errors_are_corrected_and_beyond_the_code_reported(self):
        data = make_data(link=LINK_RS)
        sim = Artss("--data-dir", data, "--speed", "10", scenario="ccsds-test")
        try:
            x = export_xtce(data)
            self.assertEqual(x.link["ccsds.tm.reed_solomon_depth"], 5)
            tm = socket.create_connection(("127.0.0.1", sim.tm_port), timeout=10)
            got = b""
            while len(got) < 8 * self.UNIT:
                got += tm.recv(65536)
            tm.close()
            units = [bytearray(got[i * self.UNIT:(i + 1) * self.UNIT]) for i in range(8)]
            for u in units:
                self.assertEqual(u[:4], bytes.fromhex("1ACFFC1D"))
            for i, u in enumerate(units):
                for j in range(5):
                    self.spoil(u, j, 16, 8 * i + j)

            def dump(blob):
                path = os.path.join(data, "rs.bin")
                with open(path, "wb") as f:
                    f.write(blob)
                return subprocess.run([os.path.join(os.path.dirname(ARTSS), "artss-tmdump"),
                                       "--data-dir", data, "--link", "test", "--quiet",
                                       "--file", path],
                                      capture_output=True, text=True, timeout=60)

            r = dump(b"".join(units))
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("frames: 8 ", r.stdout)
            self.assertIn("bad 0,", r.stdout)
            self.assertIn("640 symbols corrected, 0 codeblocks uncorrectable", r.stdout)
            self.spoil(units[3], 2, 1, 999)  # a 17th error in one codeword of unit 3
            r = dump(b"".join(units))
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("1 codeblocks uncorrectable", r.stdout)
        finally:
            sim.stop()
            shutil.rmtree(data, ignore_errors=True)


class GroundUdp(unittest.TestCase):
    def test_frames_and_cltus_as_datagrams(self):
        data = make_data()
        x = export_xtce(data)
        rx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        rx.bind(("127.0.0.1", 0))
        rx.settimeout(0.3)
        sim = Artss("--data-dir", data, "--tm", "udp:127.0.0.1:%d" % rx.getsockname()[1],
                    "--tc", "udp:127.0.0.1:0", scenario="ccsds-test")
        try:
            tc_port = int(re.search(r"telecommands\s+udp 127\.0\.0\.1:(\d+)",
                                    "".join(sim.banner)).group(1))
            c = sim.client()
            df = Deframer(x.link)
            tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            acc0 = c.value("TC.ACC_COUNT")
            fop = Fop(x.link, lambda b: tx.sendto(b, ("127.0.0.1", tc_port)))
            fop.ad(x.command("TC_NOOP", seq=1))
            end = time.time() + 15
            def minor_frames():
                return [p for vc, p in df.packets
                        if struct.unpack(">H", p[:2])[0] & 0x7FF == 100]
            while time.time() < end and (not minor_frames() or
                                         c.value("TC.ACC_COUNT") < acc0 + 1):
                try:
                    d, _ = rx.recvfrom(65536)
                except socket.timeout:
                    continue
                self.assertEqual(len(d), 223)  # one bare frame per datagram
                df.frame(d)
            self.assertEqual(c.value("TC.ACC_COUNT"), acc0 + 1)
            frames = minor_frames()
            self.assertGreaterEqual(len(frames), 1)
            v = x.decode(frames[-1])
            self.assertEqual(v["FRAME_SYNC"][1], 0xFAF320)
            self.assertEqual(df.bad, 0)
            c.close()
        finally:
            sim.stop()
            rx.close()
            shutil.rmtree(data, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()

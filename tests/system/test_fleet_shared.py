"""System tests of shared TTC ports (docs/fleet.md, "Shared ports"): four spacecraft of one artss
on two shared ports, A and B speaking the ccsds link on one (told apart by spacecraft id), C and D
the packet link on the other (told apart by APID). A ground station here sends each spacecraft its
own telecommand on the shared TC port, and the project's ground decoder (artss-tmdump) reads each
spacecraft's telemetry out of the shared TM stream and shows that each executed its own command
and nobody else's. A telecommand for a spacecraft id or APID no spacecraft has is refused and
logged, and the port goes on serving the others."""
import os
import re
import socket
import subprocess
import time
import unittest
import xml.etree.ElementTree as ET

from artss_harness import Artss, BUILD, DATA, FleetCase
from ccsds_ground import cltu, tc_frame
from test_link import tc_packet

SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "fleet_shared.yaml")
TMDUMP = os.path.join(BUILD, "artss-tmdump")
TCSEND = os.path.join(BUILD, "artss-tcsend")
TC_APID = 16           # artss-geo's tc.yaml
SCID = {"A": 0x2A, "B": 0x2B}  # link-ccsds.yaml's, and B's own spacecraft_id
APID_OFFSET = {"C": 0, "D": 200}
TC_ARM = 2  # harmless: arms a critical command (its data word, shown in TC_LAST_DATA) for 30 s


class SharedPorts(FleetCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss("--speed", "4", scenario=SCENARIO)
        cls.c = cls.sim.client()
        cls.ports = cls.sim.links("A")

    def send(self, port, data):
        s = socket.create_connection(("127.0.0.1", port), timeout=10)
        s.sendall(data)
        time.sleep(0.05)
        s.close()

    @staticmethod
    def frames_unit(scid, packet):
        """A Type-BD TC frame (no FARM sequence to follow) of SCID in a CLTU."""
        return cltu(tc_frame(scid, 0, 0, packet, bypass=True))

    def tmdump(self, sc, count):
        """artss-tmdump on the shared TM port of SC, decoding SC's telemetry only."""
        args = [TMDUMP, "--connect", "127.0.0.1:%d" % self.ports[sc][0], "--count", str(count)]
        if sc in SCID:
            args += ["--link", "ccsds", "--scid", str(SCID[sc])]
        else:
            args += ["--apid-offset", str(APID_OFFSET[sc])]
        return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                env=dict(os.environ, ARTSS_DATA_DIR=DATA))

    def test_check_lists_each_spacecraft_with_its_id_on_the_port(self):
        p = subprocess.run([os.path.join(BUILD, "artss"), "--data-dir", DATA, "--scenario",
                            SCENARIO, "--check"], capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        for want in ("sc B            spacecraft artss-geo, seed 2, shared port frames, "
                     "spacecraft id 43",
                     "sc D            spacecraft artss-geo, seed 4, shared port packets, "
                     "TC APID 216"):
            self.assertIn(want, p.stdout)

    def xtce(self, sc):
        """artss export xtce of fleet member SC: the parsed document, validated by the schema."""
        out = os.path.join(self.sim.dir, "xtce-%s.xml" % sc)
        p = subprocess.run([os.path.join(BUILD, "artss"), "export", "xtce", "--data-dir", DATA,
                            "--scenario", SCENARIO, "--member", sc, "-o", out],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        v = subprocess.run(["xmllint", "--nonet", "--noout", "--schema",
                            os.path.join(DATA, "xtce", "xtce-1.2.xsd"), out],
                           capture_output=True, text=True, timeout=60,
                           env=dict(os.environ, XML_CATALOG_FILES=os.path.join(DATA, "xtce",
                                                                               "catalog.xml")))
        self.assertEqual(v.returncode, 0, v.stderr)
        return ET.parse(out).getroot()

    def test_the_xtce_export_of_each_member_carries_its_own_identity(self):
        x = "{http://www.omg.org/spec/XTCE/20180204}"
        frame_apid = {}
        for sc in "ABCD":
            doc = self.xtce(sc)
            self.assertEqual(doc.get("name"), sc)
            anc = {a.get("name"): a.text for a in doc.iter(x + "AncillaryData")}
            self.assertEqual(anc["fleet.member"], sc)
            off = APID_OFFSET.get(sc, 0)
            self.assertEqual(int(anc["fleet.apid_offset"]), off)
            if sc in SCID:
                self.assertEqual(int(anc["ccsds.spacecraft_id"]), SCID[sc])
            apids = {}
            for c in doc.iter(x + "SequenceContainer"):
                for cmp in c.iter(x + "Comparison"):
                    if cmp.get("parameterRef") == "CCSDS_APID":
                        apids[c.get("name")] = int(cmp.get("value"))
            self.assertEqual(apids["MinorFrame"], 100 + off, sc)
            self.assertEqual(apids["DwellPacket"], 101 + off, sc)
            frame_apid[sc] = apids["MinorFrame"]
            # Every telecommand's packet header: version 0, TC, secondary header, its APID.
            ids = {e.get("binaryValue") for e in doc.iter(x + "FixedValueEntry")
                   if e.get("name") == "CCSDS_ID"}
            self.assertEqual(ids, {"%04X" % (0x1800 | (TC_APID + off))}, sc)
        # What C and D send on their shared packet port is what their documents describe: the
        # minor frames of both, under the APIDs of the two documents and no other.
        s = socket.create_connection(("127.0.0.1", self.ports["C"][0]), timeout=10)
        buf, seen, t0 = b"", set(), time.monotonic()
        while time.monotonic() - t0 < 20 and not {frame_apid["C"], frame_apid["D"]} <= seen:
            buf += s.recv(65536)
            while len(buf) >= 6 and len(buf) >= 7 + (buf[4] << 8 | buf[5]):
                n = 7 + (buf[4] << 8 | buf[5])
                seen.add((buf[0] & 7) << 8 | buf[1])
                buf = buf[n:]
        s.close()
        self.assertLessEqual({frame_apid["C"], frame_apid["D"]}, seen)
        self.assertLessEqual(seen, {100, 101, 300, 301}, seen)

    def test_spacecraft_share_the_ports_they_are_given(self):
        self.assertEqual(sorted(self.ports), ["A", "B", "C", "D"])
        self.assertEqual(self.ports["A"], self.ports["B"])
        self.assertEqual(self.ports["C"], self.ports["D"])
        self.assertNotEqual(self.ports["A"], self.ports["C"])

    def test_each_spacecraft_answers_its_own_telecommand(self):
        before = {sc: self.value(sc, "TC.ACC_COUNT") for sc in "ABCD"}
        data = {"A": 32, "B": 33, "C": 352, "D": 354}  # critical opcodes: what TC_ARM takes
        for sc in "AB":
            self.send(self.ports[sc][1],
                      self.frames_unit(SCID[sc], tc_packet(TC_ARM, data[sc], TC_APID)))
        for sc in "CD":
            self.send(self.ports[sc][1],
                      tc_packet(TC_ARM, data[sc], TC_APID + APID_OFFSET[sc]))
        for sc in "ABCD":
            self.wait(lambda: self.value(sc, "TC.ACC_COUNT") == before[sc] + 1,
                      "%s never accepted its telecommand" % sc)
        for sc in "ABCD":  # each exactly one: none took another's
            self.assertEqual(self.value(sc, "TC.ACC_COUNT"), before[sc] + 1, sc)
            self.assertEqual(self.value(sc, "TC.LAST_DATA"), data[sc], sc)
        # The ground's view: each spacecraft's telemetry, out of the shared stream, shows its own
        # command. Three packets: a minor frame among them whichever comes first.
        dumps = {sc: self.tmdump(sc, 3) for sc in "ABCD"}
        for sc, p in dumps.items():
            out, err = p.communicate(timeout=60)
            self.assertEqual(p.returncode, 0, sc + ": " + out + err)
            self.assertIn(" 0 bad, 0 gaps", out, sc + ": " + out)
            vals = re.findall(r"^\s+TC_LAST_DATA\s+(\d+)", out, re.M)
            self.assertTrue(vals, sc + ": " + out)
            self.assertEqual(set(vals), {str(data[sc])}, sc + ": " + out)
            other = re.search(r"other spacecraft on the port: (\d+)", out)
            self.assertIsNotNone(other, out)
            self.assertGreater(int(other.group(1)), 0, sc + ": the other's units were there")

    def test_artss_tcsend_addresses_one_spacecraft_of_a_shared_port(self):
        before = {sc: self.value(sc, "TC.ACC_COUNT") for sc in "ABCD"}
        sends = {"B": ["--link", "ccsds", "--scid", str(SCID["B"]), "TC_ARM", "EPS_RECOND"],
                 "D": ["--apid-offset", str(APID_OFFSET["D"]), "TC_ARM", "EPS_SA_DEPLOY"]}
        for sc, args in sends.items():
            p = subprocess.run([TCSEND, "--to", "127.0.0.1:%d" % self.ports[sc][1]] + args,
                               capture_output=True, text=True, timeout=60,
                               env=dict(os.environ, ARTSS_DATA_DIR=DATA))
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.wait(lambda: self.value("B", "TC.ACC_COUNT") == before["B"] + 1, "B: nothing")
        self.wait(lambda: self.value("D", "TC.ACC_COUNT") == before["D"] + 1, "D: nothing")
        self.assertEqual(self.value("B", "TC.LAST_DATA"), 515)
        self.assertEqual(self.value("D", "TC.LAST_DATA"), 512)
        for sc in "AC":
            self.assertEqual(self.value(sc, "TC.ACC_COUNT"), before[sc], sc)

    def test_a_telecommand_for_no_spacecraft_is_refused(self):
        before = {sc: self.value(sc, "TC.ACC_COUNT") for sc in "ABCD"}
        # Unknown id first, then a good one on the same connection: nothing stalls.
        self.send(self.ports["A"][1],
                  self.frames_unit(0x3FF, tc_packet(TC_ARM, 32, TC_APID)) +
                  self.frames_unit(SCID["B"], tc_packet(TC_ARM, 373, TC_APID)))
        self.send(self.ports["C"][1],
                  tc_packet(TC_ARM, 32, 999) + tc_packet(TC_ARM, 512, TC_APID + APID_OFFSET["D"]))
        self.wait(lambda: self.value("B", "TC.ACC_COUNT") == before["B"] + 1,
                  "B's telecommand after the refused one was not executed")
        self.wait(lambda: self.value("D", "TC.ACC_COUNT") == before["D"] + 1,
                  "D's telecommand after the refused one was not executed")
        self.assertEqual(self.value("B", "TC.LAST_DATA"), 373)
        self.assertEqual(self.value("D", "TC.LAST_DATA"), 512)
        log = "\n".join(self.c.ok("log --last 400 --severity warning").lines)
        self.assertIn("telecommand CLTU for spacecraft id 1023 (0x3FF): no spacecraft on this "
                      "port has it; refused", log)
        self.assertIn("telecommand packet for APID 999 (0x3E7): no spacecraft on this port has "
                      "it; refused", log)
        for sc in "AC":  # the refused ones reached nobody
            self.assertEqual(self.value(sc, "TC.ACC_COUNT"), before[sc], sc)
        self.assertEqual(self.value("A", "TC.REJ_COUNT") + self.value("C", "TC.REJ_COUNT"), 0)


if __name__ == "__main__":
    unittest.main()

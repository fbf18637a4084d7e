"""System tests of a fleet in one artss: three spacecraft on one clock, each with its own TTC link
on its own ports, addressed by the control language's spacecraft prefixes (docs/fleet.md). A
ground station here sends telecommands to one link and reads telemetry from each."""
import os
import re
import socket
import sqlite3
import tempfile
import time
import unittest

from artss_harness import Artss, DATA
from test_link import Ground, tc_packet

SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "fleet3.yaml")


class Fleet(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss("--speed", "4", scenario=SCENARIO)
        cls.c = cls.sim.client()
        cls.links = {"A": (cls.sim.tm_port, cls.sim.tc_port)}
        for line in cls.sim.banner:
            m = re.search(r"sc (\w+)\s+tm 127\.0\.0\.1:(\d+) tc 127\.0\.0\.1:(\d+)", line)
            if m:
                cls.links[m.group(1)] = (int(m.group(2)), int(m.group(3)))
        with open(os.path.join(DATA, "spacecraft/artss-geo/tc.yaml")) as f:
            cls.apid = next(int(l.split(":")[1].split("#")[0].strip(), 0) for l in f
                            if l.strip().startswith("apid:"))

    @classmethod
    def tearDownClass(cls):
        cls.c.close()
        cls.sim.stop()

    def value(self, sc, name):
        r = self.c.ok("get %s:%s" % (sc, name))
        return float(r.lines[0].split()[1])

    def wait(self, pred, what, timeout=20):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if pred():
                return
            time.sleep(0.05)
        self.fail(what)

    def test_every_spacecraft_has_its_own_link(self):
        self.assertEqual(sorted(self.links), ["A", "B", "C"])
        ports = [p for pair in self.links.values() for p in pair]
        self.assertEqual(len(set(ports)), 6, self.links)
        for sc, (tm, _) in self.links.items():
            g = Ground(tm)
            pkts = g.frames(1, apid=g.packet()["apid"])
            g.close()
            self.assertTrue(pkts[0]["crc_ok"], sc)

    def test_an_event_file_acts_on_the_spacecraft_it_names(self):
        name = "fleet-%d.evt" % os.getpid()
        path = os.path.join(tempfile.gettempdir(), name)
        with open(path, "w") as f:
            f.write("T+0 B: anomaly inject esa.loss_of_earth\n")
        try:
            self.c.ok("event load %s" % name)
            self.wait(lambda: self.value("B", "ESA.EARTH_PRESENT") == 0.0,
                      "the event file's anomaly never reached B")
            self.assertEqual(self.value("A", "ESA.EARTH_PRESENT"), 1.0)
            self.assertEqual(self.c.ok("B: status").field("anomalies"), "1")
            self.assertEqual(self.c.ok("A: status").field("anomalies"), "0")
        finally:
            self.c.ok("B: anomaly clear esa.loss_of_earth")
            os.unlink(path)

    def test_the_recorder_records_the_spacecraft_it_is_started_for(self):
        db = os.path.join(tempfile.gettempdir(), "fleet-%d.db" % os.getpid())
        try:
            self.c.ok("C: record start FDM.LON --file %s" % db)
            time.sleep(1.5)
            self.c.ok("record stop")
            con = sqlite3.connect(db)
            lons = [r[0] for r in con.execute(
                "SELECT s.eng FROM sample s JOIN param p ON p.id = s.param "
                "WHERE p.name = 'FDM.LON'")]
            con.close()
            self.assertGreater(len(lons), 0)
            for lon in lons:  # C's slot, not the first spacecraft's 116 deg E
                self.assertAlmostEqual(lon, -30.0, places=2)
        finally:
            if os.path.exists(db):
                os.unlink(db)

    def test_a_recording_follows_the_members_schedule_phase(self):
        # C is the third member: its schedule runs 20 ms ahead (docs/fleet.md), so its EPS
        # writes at 1.98 s, 3.98 s, ...; with the `full` profile (every write) each of those
        # writes is a sample at that time, none missed and none at the first member's 2 s ticks.
        db = os.path.join(tempfile.gettempdir(), "fleet-phase-%d.db" % os.getpid())
        try:
            self.c.ok("C: record start --profile full --file %s" % db)
            time.sleep(1.5)  # 6 s of simulation time at 4x: three EPS steps
            self.c.ok("record stop")
            con = sqlite3.connect(db)
            ts = [r[0] for r in con.execute(
                "SELECT s.t_ns FROM sample s JOIN param p ON p.id = s.param "
                "WHERE p.name = 'EPS.BATT.SOC' ORDER BY s.t_ns")]
            con.close()
            steps = ts[1:]  # the first is the value at the start of the recording
            self.assertGreaterEqual(len(steps), 2)
            for t in steps:
                self.assertEqual((t + 20000000) % 2000000000, 0, "sample at %d ns" % t)
            self.assertEqual([b - a for a, b in zip(steps, steps[1:])],
                             [2000000000] * (len(steps) - 1))
        finally:
            for f in (db, db + ".ring"):
                if os.path.exists(f):
                    os.unlink(f)

    def test_a_telecommand_reaches_only_its_spacecraft(self):
        before = {sc: self.value(sc, "TC.ACC_COUNT") for sc in "ABC"}
        s = socket.create_connection(("127.0.0.1", self.links["B"][1]), timeout=10)
        s.sendall(tc_packet(0x0001, 0, self.apid))  # TC_NOOP
        time.sleep(0.05)
        s.close()
        self.wait(lambda: self.value("B", "TC.ACC_COUNT") == before["B"] + 1,
                  "B never accepted the telecommand sent to its port")
        time.sleep(1.0)  # four simulated seconds: the others would have executed it by now
        self.assertEqual(self.value("A", "TC.ACC_COUNT"), before["A"])
        self.assertEqual(self.value("C", "TC.ACC_COUNT"), before["C"])

    def test_prefixes_and_selection_address_one_spacecraft(self):
        self.assertAlmostEqual(self.value("B", "FDM.LON"), 19.2, places=2)
        self.assertAlmostEqual(self.value("C", "FDM.LON"), -30.0, places=2)
        self.assertAlmostEqual(self.c.value("FDM.LON"), 116.0, places=2)  # the first
        c2 = self.sim.client()
        c2.ok("sc C")
        self.assertAlmostEqual(c2.value("FDM.LON"), -30.0, places=2)
        self.assertAlmostEqual(self.c.value("FDM.LON"), 116.0, places=2)  # per connection
        c2.close()
        r = self.c.cmd("get Q:FDM.LON")
        self.assertFalse(r.ok)
        self.assertIn("no spacecraft 'Q'", r.error)
        st = self.c.ok("status")
        self.assertTrue(st.field("fleet").startswith("3 "), st.lines)
        self.assertEqual(len([l for l in st.lines if l.startswith("sc ")]), 4)  # 1 + 3

    def test_a_fault_on_one_leaves_the_others_untouched(self):
        self.c.ok("C: anomaly inject esa.loss_of_earth")
        try:
            self.wait(lambda: self.value("C", "ESA.EARTH_PRESENT") == 0.0,
                      "C's ESA still sees the Earth")
            time.sleep(0.5)
            self.assertEqual(self.value("A", "ESA.EARTH_PRESENT"), 1.0)
            self.assertEqual(self.value("B", "ESA.EARTH_PRESENT"), 1.0)
            self.assertEqual(self.c.ok("C: status").field("anomalies"), "1")
            self.assertEqual(self.c.ok("A: status").field("anomalies"), "0")
            # All three still advance on the one clock.
            t0 = {sc: self.value(sc, "SIM.TIME") for sc in "ABC"}
            time.sleep(1.0)
            for sc in "ABC":
                self.assertGreater(self.value(sc, "SIM.TIME"), t0[sc])
        finally:
            self.c.ok("C: anomaly clear esa.loss_of_earth")


if __name__ == "__main__":
    unittest.main()

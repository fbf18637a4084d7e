"""System tests of a fleet in one artss: three spacecraft on one clock, each with its own TTC link
on its own ports, addressed by the control language's spacecraft prefixes (docs/fleet.md). A
ground station here sends telecommands to one link and reads telemetry from each."""
import os
import re
import shutil
import socket
import sqlite3
import subprocess
import tempfile
import time
import unittest

from artss_harness import Artss, BUILD, DATA, FleetCase
from test_link import Ground, tc_packet

SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "fleet3.yaml")


class Fleet(FleetCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = Artss("--speed", "4", scenario=SCENARIO)
        cls.c = cls.sim.client()
        cls.links = cls.sim.links("A")
        with open(os.path.join(DATA, "spacecraft/artss-geo/tc.yaml")) as f:
            cls.apid = next(int(l.split(":")[1].split("#")[0].strip(), 0) for l in f
                            if l.strip().startswith("apid:"))

    def test_every_spacecraft_has_its_own_link(self):
        self.assertEqual(sorted(self.links), ["A", "B", "C"])
        ports = [p for pair in self.links.values() for p in pair]
        self.assertEqual(len(set(ports)), 6, self.links)
        for sc, (tm, _) in self.links.items():
            g = Ground(tm)
            pkts = g.frames(1, apid=g.packet()["apid"])
            g.close()
            self.assertTrue(pkts[0]["crc_ok"], sc)

    @staticmethod
    def event_file(stem, text):
        """An event file in the file directory (artss --files, the temporary directory): its
        name, as `event load` takes it, and its path."""
        name = "%s-%d.evt" % (stem, os.getpid())
        path = os.path.join(tempfile.gettempdir(), name)
        with open(path, "w") as f:
            f.write(text)
        return name, path

    def test_an_event_file_acts_on_the_spacecraft_it_names(self):
        name, path = self.event_file("fleet", "T+0 B: anomaly inject esa.loss_of_earth\n")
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

    def test_event_conditions_read_the_spacecraft_they_name(self):
        name, path = self.event_file(
            "fleet-cond", "T+0 C: anomaly inject esa.loss_of_earth\n"
            "wait until C:ESA.EARTH_PRESENT == 0 timeout 60\n"
            # B may still be reacquiring the Earth after another test's anomaly.
            "wait until B:ESA.EARTH_PRESENT == 1 timeout 200\n"
            "expect A:ESA.EARTH_PRESENT == 1 and B:ESA.EARTH_PRESENT == 1 and "
            "C:ESA.EARTH_PRESENT == 0\n"
            "expect B:FDM.LON > 19.1 and B:FDM.LON < 19.3\n"
            "expect C:FDM.LON < -29.9 and FDM.LON > 115.9\n"  # plain: the first
            "expect B:FDM.LON > 100\n"  # fails: B is at 19.2 deg E
            "T+0 C: anomaly clear esa.loss_of_earth\n")
        try:
            self.c.ok("event load %s" % name)
            self.wait(lambda: any("FAILED: B:FDM.LON=" in l for l in
                                  self.c.ok("log --last 200").lines),
                      "the event file did not reach its last check", timeout=90)
            log = self.c.ok("log --last 200").lines
            passed = [l for l in log if "passed: " in l]
            self.assertTrue(any("wait until C:ESA.EARTH_PRESENT == 0" in l and
                                "C:ESA.EARTH_PRESENT=0" in l for l in passed), log)
            self.assertTrue(any("A:ESA.EARTH_PRESENT=1 B:ESA.EARTH_PRESENT=1 "
                                "C:ESA.EARTH_PRESENT=0" in l for l in passed), log)
            self.assertTrue(any("expect B:FDM.LON > 19.1" in l for l in passed), log)
            self.assertTrue(any("C:FDM.LON=-30" in l and " FDM.LON=116" in l for l in passed),
                            log)
            failed = [l for l in log if "FAILED: " in l]
            self.assertEqual(len(failed), 1, failed)
            self.assertIn("expect B:FDM.LON > 100", failed[0])
        finally:
            self.c.cmd("C: anomaly clear esa.loss_of_earth")  # the file's last line did
            os.unlink(path)

    def test_an_event_file_naming_no_such_spacecraft_is_refused(self):
        name, path = self.event_file("fleet-bad", "T+0 status\nexpect Q:FDM.LON > 0\n")
        try:
            r = self.c.cmd("event load %s" % name)
            self.assertFalse(r.ok)
            self.assertIn("%s:2: expect: no spacecraft 'Q' in the fleet" % name, r.error)
            with open(path, "w") as f:
                f.write("wait until B:NO.SUCH > 0\n")
            r = self.c.cmd("event load %s" % name)
            self.assertFalse(r.ok)
            self.assertIn(":1: wait until: no pool entry 'B:NO.SUCH'", r.error)
        finally:
            os.unlink(path)

    def test_watches_follow_the_spacecraft_they_name(self):
        w = self.sim.client()
        try:
            w.ok("watch B:FDM.LON --every 0.2")  # one command, one spacecraft
            w.ok("watch C:FDM.LON")
            w.ok("sc C")
            w.ok("watch SIM.TIME")  # the connection's current spacecraft: C
            r = w.cmd("watch Q:FDM.LON")
            self.assertFalse(r.ok)
            self.assertIn("no spacecraft 'Q'", r.error)
            deadline = time.time() + 20
            seen = None
            while seen is None and time.time() < deadline:
                w.ok("status")  # replies carry the asynchronous lines along
                seen = next((l for l in w.asyncs if "C:SIM.TIME=" in l), None)
                time.sleep(0.1)
            self.assertIsNotNone(seen, w.asyncs)
            lon = dict(re.findall(r" (\S+)=(\S+)", seen))
            self.assertAlmostEqual(float(lon["B:FDM.LON"]), 19.2, places=2)
            self.assertAlmostEqual(float(lon["C:FDM.LON"]), -30.0, places=2)
            self.assertIn("3 watches left", w.ok("unwatch C:NOT.WATCHED").lines[0])
            self.assertIn("2 watches left", w.ok("unwatch SIM.TIME").lines[0])
        finally:
            w.close()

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

    def test_record_start_without_a_spacecraft_records_the_whole_fleet(self):
        tmp = tempfile.gettempdir()
        base = "fleet-all-%d" % os.getpid()
        dbs = {sc: os.path.join(tmp, "%s-%s.db" % (base, sc)) for sc in "ABC"}
        lon = {"A": 116.0, "B": 19.2, "C": -30.0}
        try:
            # One of the files exists already: nothing starts, nothing is left behind.
            open(dbs["C"], "w").close()
            r = self.c.cmd("record start FDM.LON --file %s.db" % base)
            self.assertFalse(r.ok)
            self.assertIn("C: record: %s exists already" % dbs["C"], r.error)
            self.assertFalse(os.path.exists(dbs["A"]) or os.path.exists(dbs["B"]))
            self.assertEqual(self.c.ok("status").field("recording"), "off")
            os.unlink(dbs["C"])
            r = self.c.ok("record start FDM.LON TC.ACC_COUNT --file %s.db" % base)
            self.assertEqual(r.lines, ["recording %s %s" % (sc, dbs[sc]) for sc in "ABC"])
            st = self.c.ok("status").lines
            self.assertEqual(len([l for l in st if l.startswith("recording ")]), 3, st)
            time.sleep(1.5)
            stop = self.c.ok("record stop").lines
            self.assertEqual(len(stop), 3, stop)
            self.assertEqual(self.c.ok("status").field("recording"), "off")
            spans = {}
            for sc, db in dbs.items():
                con = sqlite3.connect(db)
                rows = list(con.execute("SELECT t_ns, eng FROM sample WHERE name = 'FDM.LON' "
                                        "ORDER BY t_ns"))
                con.close()
                self.assertGreater(len(rows), 2, sc)
                for _, v in rows:  # each file holds its own spacecraft
                    self.assertAlmostEqual(v, lon[sc], places=2, msg=sc)
                spans[sc] = (rows[0][0], rows[-1][0])
            # Started and stopped at the same ticks: every file covers the same span.
            self.assertEqual(len(set(spans.values())), 1, spans)
            # Each is an ordinary recording: artss export reads it.
            p = subprocess.run([os.path.join(BUILD, "artss"), "export", dbs["B"], "--params",
                                "FDM.LON", "--csv"], capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 0, p.stderr)
            lines = p.stdout.splitlines()
            col = lines[0].split(",").index("FDM.LON")
            vals = [float(l.split(",")[col]) for l in lines[1:] if l]
            self.assertTrue(vals and all(abs(v - 19.2) < 0.01 for v in vals), p.stdout[:300])
            # A prefix records one spacecraft, as before.
            one = os.path.join(tmp, "%s-one.db" % base)
            self.c.ok("B: record start FDM.LON --file %s" % one)
            self.assertEqual(len([l for l in self.c.ok("status").lines
                                  if l.startswith("recording ")]), 1)
            self.c.ok("record stop")
            os.unlink(one)
        finally:
            self.c.cmd("record stop")
            for db in dbs.values():
                for f in (db, db + "-wal", db + "-shm"):
                    if os.path.exists(f):
                        os.unlink(f)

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

    def test_batch_run_records_every_spacecraft(self):
        # `artss run --record FILE` on a fleet records as `record start` does: one file per
        # spacecraft, each with its own spacecraft's values, over the same span.
        from artss_harness import run_batch
        d = tempfile.mkdtemp(prefix="artss-fleet-run-")
        try:
            r = run_batch("--scenario", SCENARIO, "--until", "30", "--record",
                          os.path.join(d, "run.db"))
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertEqual(sorted(os.listdir(d)), ["run-A.db", "run-B.db", "run-C.db"])
            lon = {}
            for sc in "ABC":
                con = sqlite3.connect(os.path.join(d, "run-%s.db" % sc))
                lon[sc] = con.execute(
                    "SELECT s.eng, s.t_ns FROM sample s JOIN param p ON p.id = s.param "
                    "WHERE p.name = 'FDM.LON' ORDER BY s.t_ns LIMIT 1").fetchone()
                con.close()
            self.assertAlmostEqual(lon["A"][0], 116.0, places=1)
            self.assertAlmostEqual(lon["C"][0], -30.0, places=1)
            self.assertNotAlmostEqual(lon["B"][0], lon["A"][0], places=1)
        finally:
            shutil.rmtree(d, ignore_errors=True)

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

    def test_log_lines_of_a_model_and_a_tm_tc_service_name_their_spacecraft(self):
        s = socket.create_connection(("127.0.0.1", self.links["B"][1]), timeout=10)
        s.sendall(tc_packet(0x0001, 0, self.apid))  # TC_NOOP, on B's own port
        time.sleep(0.05)
        s.close()
        self.c.ok("C: anomaly inject esa.loss_of_earth")
        try:
            # The TC service's lines (source tc) and the model's own (source esa), each with
            # the name of the spacecraft it is about, as a command addressed to it is written.
            self.wait(lambda: any(re.search(r" tc (\[\S+\] )?B: executed TC_NOOP", l)
                                  for l in self.c.ok("log --last 300").lines),
                      "B's telecommand was not logged as B's")
            log = self.c.ok("log --last 300").lines
            self.assertTrue(any(re.search(r" tc (\[\S+\] )?B: telecommand accepted: TC_NOOP", l)
                                for l in log), log)
            self.assertTrue(any(re.search(r" esa \[\S+\] C: anomaly injected: esa\.loss_of_earth", l)
                                for l in log), log)
            self.assertTrue(any(re.search(r" esa (\[\S+\] )?C: anomaly loss_of_earth", l)
                                for l in log), log)
            # No line of a model or TC service without its spacecraft.
            for l in log:
                m = re.search(r" (?:tc|esa|limits) (?:\[\S+\] )?(.*)$", l)
                if m:
                    self.assertRegex(m.group(1), r"^[ABC]: ", l)
        finally:
            self.c.ok("C: anomaly clear esa.loss_of_earth")

    def test_init_name_restarts_one_spacecraft_alone(self):
        # C executes a telecommand first; a restart replays its run from the epoch without it.
        s = socket.create_connection(("127.0.0.1", self.links["C"][1]), timeout=10)
        s.sendall(tc_packet(0x0001, 0, self.apid))  # TC_NOOP
        time.sleep(0.05)
        s.close()
        self.wait(lambda: self.value("C", "TC.ACC_COUNT") >= 1, "C never took its telecommand")
        before = {sc: self.value(sc, "TC.ACC_COUNT") for sc in "AB"}
        r = self.c.ok("init C:")
        self.assertRegex(r.lines[0], r"^sc C restarted ticks \d+$")
        self.assertEqual(self.value("C", "TC.ACC_COUNT"), 0.0)
        self.assertAlmostEqual(self.value("C", "FDM.LON"), -30.0, places=2)
        # On the fleet's one clock, and running on.
        self.assertLess(abs(self.value("C", "SIM.TIME") - self.value("A", "SIM.TIME")), 1.0)
        st = self.c.ok("status")
        self.assertEqual(st.field("state"), "running")
        self.assertFalse(any(l.startswith("sc C ") and "halted" in l for l in st.lines), st.lines)
        # The rest of the fleet untouched, the fleet not initialised.
        self.assertEqual({sc: self.value(sc, "TC.ACC_COUNT") for sc in "AB"}, before)
        log = self.c.ok("log --last 50").lines
        self.assertTrue(any("spacecraft C restarted from its initial conditions" in l
                            for l in log), log)
        self.assertFalse(any("initialised: scenario" in l for l in log), log)
        # C's own link serves the new C: telemetry frames, and telecommands executed.
        g = Ground(self.links["C"][0])
        self.assertTrue(g.frames(1)[0]["crc_ok"])
        g.close()
        s = socket.create_connection(("127.0.0.1", self.links["C"][1]), timeout=10)
        s.sendall(tc_packet(0x0001, 0, self.apid))
        time.sleep(0.05)
        s.close()
        self.wait(lambda: self.value("C", "TC.ACC_COUNT") == 1.0, "the new C took no telecommand")
        # Refused with its reason: a spacecraft the fleet lacks.
        r = self.c.cmd("init Q:")
        self.assertFalse(r.ok)
        self.assertIn("no such spacecraft", r.error)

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

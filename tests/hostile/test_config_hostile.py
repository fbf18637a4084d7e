"""Bad configurations (defect 10 of issue 18 and the 46 of its report): scenarios and spacecraft
files with keys missing, wrong types, values out of range, unresolvable hosts, no initial
conditions, and random corruption. `artss --check` refuses each with a message that names the
file, and exits non-zero; the good files still pass."""
import os
import random
import re
import shutil
import subprocess
import tempfile
import unittest

from hostile import ARTSS, DATA, record


def check(data_dir, scenario):
    return subprocess.run([ARTSS, "--check", "--data-dir", data_dir, "--scenario", scenario],
                          capture_output=True, text=True, timeout=60)


class ConfigHostile(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="artss-cfg-")
        shutil.copytree(os.path.join(DATA, "spacecraft"), os.path.join(cls.dir, "spacecraft"))
        shutil.copytree(os.path.join(DATA, "scenarios"), os.path.join(cls.dir, "scenarios"))
        for name in ("igrf", "egm", "env"):
            src = os.path.join(DATA, name)
            if os.path.isdir(src):
                shutil.copytree(src, os.path.join(cls.dir, name))
        with open(os.path.join(DATA, "scenarios", "default.yaml")) as f:
            cls.scenario = f.read()
        with open(os.path.join(DATA, "spacecraft", "artss-geo", "spacecraft.yaml")) as f:
            cls.spacecraft = f.read()

    def scen(self, text):
        path = os.path.join(self.dir, "scenarios", "bad.yaml")
        with open(path, "w") as f:
            f.write(text)
        return check(self.dir, "bad")

    def refused(self, r, where):
        self.assertNotEqual(r.returncode, 0, r.stdout[-300:])
        self.assertIn(where, r.stderr)
        self.assertRegex(r.stderr, r"\.yaml(:\d+)?")

    def test_good_files_pass(self):
        self.assertEqual(self.scen(self.scenario).returncode, 0)

    def test_bad_scenarios(self):
        s = self.scenario
        cases = [
            (re.sub(r"(?ms)^initial:.*\Z", "", s), "initial"),  # no initial conditions
            (s.replace("tc: 127.0.0.1:5102", "tc: not_a_host:5102"), "not_a_host"),
            (s.replace("console: 127.0.0.1:8080", "console: 127.0.0.1:99999"), "network.console"),
            (s.replace("control: 127.0.0.1:5100", "control: 5100"), "network.control"),
            (s.replace("epoch: 2027-03-15T00:00:00Z", "epoch: yesterday"), "epoch"),
            (s.replace('speed: "1"', 'speed: "1000"'), "speed"),
            (s.replace("ut1_utc: 0.0", "ut1_utc: 3.0"), "ut1_utc"),
            (s.replace("seed: 1", "seed: -x"), "seed"),
            (s.replace("spacecraft: artss-geo", "spacecraft: ../../etc"), "spacecraft"),
            (s.replace("spacecraft: artss-geo", "spacecraft: nowhere"), "nowhere"),
            (s.replace("lon_deg: 116.0", "lon_deg: [1, 2]"), "lon_deg"),
            (s.replace("soc: 1.0", "soc: 7.0"), "soc"),
            (s.replace("orbit: geo", "orbit: spiral"), "orbit"),
            (s.replace("  fdm:", "  warpdrive:"), "warpdrive"),
            (s + "unknown_key: 1\n", "unknown_key"),
            (s.replace("baud: 9600", "baud: fast"), "baud"),
        ]
        for text, where in cases:
            self.refused(self.scen(text), where)
        # Random corruption: whatever the loader says, it says it of the file and exits non-zero
        # or loads a file that is still valid; it never crashes.
        rnd = random.Random(46)
        crashes = 0
        for i in range(60):
            b = bytearray(s.encode())
            for _ in range(rnd.randrange(1, 6)):
                b[rnd.randrange(len(b))] = rnd.choice(b":-[]{}#&*!|>'\"%@`\t\n ")
            r = self.scen(b.decode(errors="replace"))
            crashes += r.returncode < 0
            if r.returncode != 0:
                self.assertIn("bad.yaml", r.stderr)
        self.assertEqual(crashes, 0)
        record("config", "bad and corrupted scenarios", inputs=len(cases) + 60, crashes=crashes)

    def test_bad_spacecraft(self):
        sc = self.spacecraft
        cases = [
            (sc.replace("dry_mass_kg: 830.0", "dry_mass_kg: -830.0"), "dry_mass_kg"),
            (sc.replace("xx: 1450.0", "xx: nan"), "xx"),
            (sc.replace("models: [fdm,", "models: [fdm, fdm,"), "twice"),
            (sc.replace("models: [fdm,", "models: [hyperdrive, fdm,"), "hyperdrive"),
            (sc.replace("spin_axis: [0.0, -1.0, 0.0]", "spin_axis: [0.0, 0.0]", 1), "spin_axis"),
            (sc.replace("name: artss-geo", "name: [artss]"), "name"),
        ]
        path = os.path.join(self.dir, "spacecraft", "artss-geo", "spacecraft.yaml")
        try:
            for text, where in cases:
                with open(path, "w") as f:
                    f.write(text)
                r = check(self.dir, "default")
                self.assertNotEqual(r.returncode, 0, where)
                self.assertIn("spacecraft.yaml", r.stderr)
                self.assertGreaterEqual(r.returncode, 0)
        finally:
            with open(path, "w") as f:
                f.write(sc)
        record("config", "bad spacecraft files", inputs=len(cases), crashes=0)


if __name__ == "__main__":
    unittest.main()

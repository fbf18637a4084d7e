"""The EPS's stowed-array data on the real artss: a spacecraft file with a bad stowed panel, or
with the keys the stowed array had before its panels were data (stowed_fraction,
stowed_normal), stops `artss run` before anything runs, with the file, the line and the field."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

from eps_sys import DATA
from artss_harness import ARTSS

SC = "spacecraft/artss-geo/spacecraft.yaml"
PANELS = """    stowed_panels:
      - {normal: [0.0, -1.0, 0.0], strings: 8}  # North wing's outer panel
      - {normal: [0.0, 1.0, 0.0], strings: 8}   # South wing's outer panel
"""


class StowedData(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="artss-epsdata-")
        shutil.copytree(DATA, self.dir, dirs_exist_ok=True)
        with open(os.path.join(DATA, SC)) as f:
            self.text = f.read()
        self.assertIn(PANELS, self.text)  # the shipped panels, replaced below
        self.events = os.path.join(self.dir, "t.evt")
        with open(self.events, "w") as f:
            f.write("T+1 expect SIM.TIME > 0\n")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def run_with(self, panels):
        """`artss run` of the leop scenario with PANELS in place of the shipped ones: (its exit
        status, stderr, the line of the file where the replacement starts)."""
        text = self.text.replace(PANELS, panels)
        with open(os.path.join(self.dir, SC), "w") as f:
            f.write(text)
        line = self.text[:self.text.index(PANELS)].count("\n") + 1
        r = subprocess.run([ARTSS, "run", "--data-dir", self.dir, "--scenario", "leop",
                            "--events", self.events], capture_output=True, text=True, timeout=60)
        return r.returncode, r.stderr, line

    def test_shipped_panels_load(self):
        rc, err, _ = self.run_with(PANELS)
        self.assertEqual(rc, 0, err)

    def test_bad_panels_name_file_line_field(self):
        cases = [
            ("      - {normal: [0.0, 1.0, 0.0], strings: 8}\n"
             "      - {normal: [0.0, 0.5, 0.0], strings: 8}\n",
             1, "eps.solar_array.stowed_panels[1].normal", "unit vector"),
            ("      - {normal: [0.0, 1.0, 0.0], strings: 0}\n", 0,
             "eps.solar_array.stowed_panels[0].strings", "1 to solar_array.strings"),
            ("      - {normal: [0.0, 1.0, 0.0], strings: 30}\n"
             "      - {normal: [0.0, -1.0, 0.0], strings: 30}\n",
             None, "eps.solar_array.stowed_panels", "more strings than the array"),
        ]
        for body, row, field, why in cases:
            rc, err, line = self.run_with("    stowed_panels:\n" + body)
            self.assertEqual(rc, 2, err)
            self.assertIn(field, err)
            self.assertIn(why, err)
            m = re.search(r"spacecraft\.yaml:(\d+):", err)
            self.assertIsNotNone(m, err)
            if row is not None:  # the line of that panel (the list starts a line below)
                self.assertEqual(int(m.group(1)), line + 1 + row, err)

    def test_old_keys_are_refused(self):
        rc, err, line = self.run_with("    stowed_fraction: 0.10\n"
                                      "    stowed_normal: [1.0, 0.0, 0.0]\n")
        self.assertEqual(rc, 2, err)
        self.assertIn("spacecraft.yaml:%d:" % line, err)
        self.assertIn("stowed_fraction", err)


if __name__ == "__main__":
    unittest.main()

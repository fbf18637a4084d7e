"""Undervoltage load shedding on the real artss, as a procedure would see it: the equinox
eclipse with the battery at 0.35 (shed_eclipse.yaml) runs shed.evt headless. The bus falls
through the payload line's threshold, the payload switches itself off, the bus recovers, the
heater and redundant TC&R lines follow further down the knee, the battery does not empty, and
in sunlight the restore telecommands reconnect the lines (their units coming back off). Every
expectation of the file must hold; the three telecommands it marks REFUSED must be refused by
the spacecraft, with their reasons, and nothing else may fail."""
import os
import re
import subprocess
import unittest

from eps_sys import DATA
from artss_harness import ARTSS

HERE = os.path.dirname(os.path.abspath(__file__))


class Shedding(unittest.TestCase):
    def test_eclipse_sheds_and_the_ground_restores(self):
        evt = os.path.join(HERE, "shed.evt")
        r = subprocess.run([ARTSS, "run", "--data-dir", DATA, "--scenario",
                            os.path.join(HERE, "shed_eclipse.yaml"), "--events", evt],
                           capture_output=True, text=True, timeout=300)
        out = r.stdout
        self.assertEqual(r.returncode, 1, out + r.stderr)  # the refusals fail their lines
        with open(evt) as f:
            lines = f.read().split("\n")
        # The line after each "# REFUSED:" comment is the telecommand to be refused.
        refused = [i + 2 for i, ln in enumerate(lines) if ln.startswith("# REFUSED:")]
        self.assertEqual(len(refused), 3)
        failed = {int(n): text for n, text in re.findall(r"^FAIL  \S*shed\.evt:(\d+): (.*)$",
                                                        out, re.M)}
        self.assertEqual(sorted(failed), refused, out)
        reasons = ["supply is shed", "below PAYLOAD's restore voltage 36.00 V",
                   "PAYLOAD is not shed"]
        for n, why in zip(refused, reasons):
            self.assertIn("accepted but not executed", failed[n])
            self.assertIn(why, failed[n])
        m = re.search(r"(\d+) checks, (\d+) passed, 3 failed \(3 of them rejected commands\)", out)
        self.assertIsNotNone(m, out)
        self.assertEqual(int(m.group(1)) - int(m.group(2)), 3)
        self.assertGreaterEqual(int(m.group(2)), 30)


if __name__ == "__main__":
    unittest.main()

"""The reorientation planner (scripts/leop-reorient-plan.py) against spherical geometry worked
out here: the pulse phase toward the Sun is 0 and away from it 180 deg; a turn along the great
circle through the Sun keeps one phase; a turn to the pole needs its phases to change segment by
segment; and the plan, flown with an independent pulse model (a rotation about the axis
h x d by each pulse's angle, Rodrigues' formula, not the planner's own step), ends within half a
pulse of the target."""
import importlib.util
import math
import os
import subprocess
import sys
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../..")
PLANNER = os.path.join(ROOT, "scripts/leop-reorient-plan.py")
spec = importlib.util.spec_from_file_location("plan", PLANNER)
plan = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plan)


def rodrigues(v, k, ang):
    """v rotated by ang about the unit axis k."""
    c, s = math.cos(ang), math.sin(ang)
    kv = plan.cross(k, v)
    kd = plan.dot(k, v)
    return [v[i] * c + kv[i] * s + k[i] * kd * (1 - c) for i in range(3)]


def fly(h, sun, segs, step):
    for phi, n, _ in segs:
        for _ in range(n):
            # The pulse turns h toward d about the axis h x d (d across h: the pulse direction
            # phi after the Sun's projection, counted in the spin sense about h).
            u = plan.perp(sun, h)
            d = rodrigues(u, h, phi)
            k = plan.unit(plan.cross(h, d))
            h = plan.unit(rodrigues(h, k, step))
    return h


class Planner(unittest.TestCase):
    step = math.radians(0.175)

    def test_phase_toward_and_away_from_the_sun(self):
        h, sun = plan.radec(0.0, 0.0), plan.radec(90.0, 0.0)
        self.assertAlmostEqual(math.degrees(plan.phase_to(h, sun, sun)), 0.0, places=9)
        away = plan.radec(270.0, 0.0)
        self.assertAlmostEqual(math.degrees(plan.phase_to(h, sun, away)), 180.0, places=9)

    def test_great_circle_through_the_sun_keeps_one_phase(self):
        h, sun, target = plan.radec(0.0, 0.0), plan.radec(90.0, 0.0), plan.radec(60.0, 0.0)
        segs, _ = plan.plan(h, target, sun, self.step, math.radians(10.0))
        # Six segments of 57 whole pulses (9.975 deg) and the one pulse left.
        self.assertEqual([n for _, n, _ in segs], [57] * 6 + [1])
        self.assertEqual(sum(n for _, n, _ in segs), round(60.0 / 0.175))
        for phi, _, _ in segs:
            self.assertAlmostEqual(math.degrees(phi) % 360.0, 0.0, places=6)

    def test_turn_to_the_pole_ends_within_half_a_pulse(self):
        # The nominal LEOP's geometry (docs/leop.md): 97 deg to the orbit normal.
        h, sun = plan.radec(27.5881, -7.4427), plan.radec(79.2456, 23.0636)
        target = plan.radec(301.1849, 89.7481)
        segs, _ = plan.plan(h, target, sun, self.step, math.radians(10.0))
        phases = [math.degrees(p) for p, _, _ in segs]
        self.assertGreater(max(phases) - min(phases), 5.0)  # the phase has to move
        end = fly(h, sun, segs, self.step)
        self.assertLess(plan.angle(end, target), 0.5 * self.step + 1e-9)

    def test_prints_the_event_lines(self):
        out = subprocess.run([sys.executable, PLANNER, "--spin", "0", "0", "--target", "60", "0",
                              "--sun", "90", "0", "--h", "490", "--period", "12"],
                             check=True, capture_output=True, text=True).stdout
        self.assertIn("tc ACE_PREC_PHASE 0.00", out)
        self.assertIn("+1 tc TC_ARM 373", out)
        self.assertEqual(out.count("tc ACE_PREC_START START"), 7)


if __name__ == "__main__":
    unittest.main()

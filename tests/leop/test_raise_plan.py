"""The raise planner (scripts/leop-raise-plan.py) against the two-body problem worked out here:
after its first burn at perigee the orbit, from the state vector by vis-viva, has its apogee at
the synchronous radius; after the second, at that apogee, it is circular there; the burns come at
the perigee (for a circular start: the true anomaly's share of the period) and half the transfer
orbit's period (Kepler's third law) later, with burn times from the rocket equation; and the
circularisation at apogee of a spinning spacecraft (its second mode) reaches the circular
speed there by vis-viva, its burns an orbital period (Kepler's third law) apart; and the two
contingency procedures hold the planner's output for the states they name."""
import importlib.util
import math
import os
import re
import subprocess
import sys
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../..")
PLANNER = os.path.join(ROOT, "scripts/leop-raise-plan.py")
spec = importlib.util.spec_from_file_location("raise_plan", PLANNER)
rp = importlib.util.module_from_spec(spec)
spec.loader.exec_module(rp)
MU = 398600.4418e9


class RaisePlan(unittest.TestCase):
    def test_hohmann_by_vis_viva(self):
        a, e = 40296.6e3, 0.0026
        burns = rp.plan(0.0, a * 1e-3, e, 174.4, 1495.4, 5400.0, 20.0, 220.0)
        r_p = a * (1 - e)
        v_p = math.sqrt(MU * (2 / r_p - 1 / a)) + burns[0][1]
        a1 = 1.0 / (2.0 / r_p - v_p**2 / MU)
        # Apogee of the transfer orbit at the synchronous radius (1 mm: rounding).
        self.assertAlmostEqual(2 * a1 - r_p, rp.R_SYNC, delta=1e-3)
        self.assertAlmostEqual(burns[0][5], a1, delta=1e-3)
        # The synchronous radius: (mu / omega^2)^(1/3), 42164.17 km.
        self.assertAlmostEqual(rp.R_SYNC * 1e-3, 42164.17, delta=0.01)
        # At that apogee (angular momentum conserved: v_a = r_p v_p / R) the second burn makes
        # the speed circular.
        v_a = r_p * v_p / rp.R_SYNC + burns[1][1]
        self.assertAlmostEqual(v_a, math.sqrt(MU / rp.R_SYNC), delta=1e-6)
        # Half the transfer orbit's period between the burns.
        self.assertAlmostEqual(burns[1][2] - burns[0][2], math.pi * math.sqrt(a1**3 / MU),
                               delta=1e-6)
        # Rocket equation for each burn time.
        for _, dv, _, dur, m, _ in burns:
            mdot = 20.0 / (220.0 * 9.80665)
            self.assertAlmostEqual(220.0 * 9.80665 * math.log(m / (m - mdot * dur)), dv,
                                   delta=1e-9)

    def test_first_burn_at_perigee_after_the_lead(self):
        a = 40000.0e3
        period = 2 * math.pi * math.sqrt(a**3 / MU)
        # Circular start: the perigee comes (360 - ta) / 360 of a period later ...
        b = rp.plan(1000.0, a * 1e-3, 0.0, 90.0, 1500.0, 0.0, 20.0, 220.0)
        self.assertAlmostEqual(b[0][2], 1000.0 + 0.75 * period, delta=1e-6)
        # ... or a period later still when that is before the lead (the gyros' warm-up).
        b = rp.plan(1000.0, a * 1e-3, 0.0, 350.0, 1500.0, 5400.0, 20.0, 220.0)
        self.assertAlmostEqual(b[0][2], 1000.0 + (10.0 / 360.0 + 1.0) * period, delta=1e-6)

    def test_apogee_burns_circularise(self):
        a, e = 38388.0e3, 0.0925
        burns, ra = rp.plan_apogee(0.0, a * 1e-3, e, 260.0, 1495.6, 3, 20.0, 220.0)
        self.assertAlmostEqual(ra, a * (1 + e), delta=1e-3)
        # The speeds at apogee (vis-viva) add up to the circular speed there.
        v = math.sqrt(MU * (2 / ra - 1 / a)) + sum(b[1] for b in burns)
        self.assertAlmostEqual(v, math.sqrt(MU / ra), delta=1e-6)
        self.assertAlmostEqual(burns[-1][5], ra, delta=1e-3)
        # Each burn centred on an apogee: the first at M = pi (the eccentric anomaly from the
        # half-angle relation by atan2, Kepler's equation for M: not the planner's tan form),
        # the next a period of the orbit the burn left (Kepler's third law) later.
        ta = math.radians(260.0)
        E0 = 2 * math.atan2(math.sqrt(1 - e) * math.sin(ta / 2),
                            math.sqrt(1 + e) * math.cos(ta / 2))
        M0 = (E0 - e * math.sin(E0)) % (2 * math.pi)
        self.assertAlmostEqual(burns[0][2], (math.pi - M0) % (2 * math.pi) / math.sqrt(MU / a**3),
                               delta=1e-6)
        for k in range(2):
            self.assertAlmostEqual(burns[k + 1][2] - burns[k][2],
                                   2 * math.pi * math.sqrt(burns[k][5] ** 3 / MU), delta=1e-6)
        # The fixed thrust direction's loss: each burn longer than the rocket equation's by
        # 1 / sinc(phi / 2), phi = v_a / ra x duration, below 1 % for these hour-long burns.
        for _, dv, _, dur, m, _ in burns:
            plain = rp.burn_time(dv, m, 20.0, 220.0)
            self.assertGreater(dur, plain)
            self.assertLess(dur / plain, 1.01)

    def test_contingencies_hold_the_plans(self):
        for name in ("contingency_low_apogee", "contingency_akm_underperformance"):
            with open(os.path.join(ROOT, "procedures/leop/%s.evt" % name)) as f:
                proc = f.read()
            flat = re.sub(r"\n# +", " ", proc)
            m = re.search(r"scripts/leop-raise-plan\.py ([^)]*)\)", flat)
            self.assertIsNotNone(m, name + " names the planner's input")
            out = subprocess.run([sys.executable, PLANNER] + m.group(1).split(), check=True,
                                 capture_output=True, text=True).stdout
            self.assertIn(out, proc, name)


if __name__ == "__main__":
    unittest.main()

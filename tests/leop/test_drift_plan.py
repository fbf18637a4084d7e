"""The drift planner (scripts/leop-drift-plan.py) against flight dynamics worked out here,
independently of its code: the synchronous semi-major axis with J2 against the first-order
closed form; the drift rate per kilometre of semi-major axis; each burn's duration against the
rocket equation and F t / m; the plan's four burns, summed as vectors (eccentricity) and
scalars (semi-major axis) here, ending circular and synchronous; the first burn centred on the
apogee from Kepler's equation solved exactly; and the nominal procedure holding the planner's
output for the state it names, line for line."""
import importlib.util
import math
import os
import re
import subprocess
import sys
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../..")
PLANNER = os.path.join(ROOT, "scripts/leop-drift-plan.py")
NOMINAL = os.path.join(ROOT, "procedures/leop/nominal.evt")
spec = importlib.util.spec_from_file_location("drift", PLANNER)
drift = importlib.util.module_from_spec(spec)
spec.loader.exec_module(drift)

# The state the nominal procedure plans from (handover + 30 min).
STATE = dict(t0=83646.25, lon=118.1873341, sma_km=42111.43588, ecc=0.002813847205,
             ta=134.0385588, mass=1495.448172, slot=116.0, thrust=20.0, isp=220.0)


class DriftPlan(unittest.TestCase):
    def test_synchronous_sma_with_j2(self):
        # r_k = (mu / omega^2)^(1/3) is the Keplerian synchronous radius (42164.17 km); to first
        # order in J2 the circular radius rises by J2 R^2 / (2 r_k) and the osculating a by
        # 1.5 J2 R^2 / r_k more: a_s = r_k + 2 J2 R^2 / r_k (2.09 km). Second order: J2^2 ~ 1e-6
        # of the correction, below 1 m.
        r_k = (drift.MU / drift.OMEGA_E**2) ** (1.0 / 3.0)
        self.assertAlmostEqual(r_k * 1e-3, 42164.17, delta=0.01)
        want = r_k + 2.0 * drift.J2 * drift.RE**2 / r_k
        self.assertAlmostEqual(drift.A_S, want, delta=1.0)

    def test_drift_rate_per_km(self):
        # -1.5 x 360.9856 deg/day / 42166.3 km: 0.012842 deg/day east per km below synchronous.
        per_km = math.degrees(drift.drift_rate(drift.A_S - 1000.0)) * 86400.0
        self.assertAlmostEqual(per_km, 1.5 * 360.98564 / (drift.A_S * 1e-3), delta=1e-6)
        self.assertAlmostEqual(per_km, 0.012842, delta=2e-6)

    def test_burn_time_rocket_equation(self):
        t = drift.burn_time(4.5, 1495.0, 20.0, 220.0)
        mdot = 20.0 / (220.0 * 9.80665)
        # The rocket equation exactly (to rounding) ...
        self.assertAlmostEqual(220.0 * 9.80665 * math.log(1495.0 / (1495.0 - mdot * t)), 4.5,
                               delta=1e-9)
        # ... and F t / m at the mean mass, which it matches to second order in the mass
        # fraction used (3 kg of 1495: (dm / m)^2 / 12 ~ 3e-7 relative).
        self.assertAlmostEqual(20.0 * t / (1495.0 - mdot * t / 2.0), 4.5, delta=4.5 * 1e-6)

    def test_plan_ends_circular_synchronous_at_the_slot(self):
        s = STATE
        burns, end, y, f = drift.plan(s["t0"], s["lon"], s["sma_km"], s["ecc"], s["ta"],
                                      s["mass"], s["slot"], s["thrust"], s["isp"])
        self.assertEqual([b[0] for b in burns], ["A1", "A2", "B1", "B2"])
        self.assertEqual([b[1] for b in burns], [1, 1, -1, -1])
        # Semi-major axis: da = 2 dv / n summed here, ends synchronous (to 1 m: rounding).
        a = s["sma_km"] * 1e3 + sum(2.0 * b[1] * b[2] / drift.OMEGA_E for b in burns)
        self.assertAlmostEqual(a, drift.A_S, delta=1.0)
        # Eccentricity vector: perigee along +x; a burn at apogee (angle pi) or perigee (0)
        # changes e by 2 dv / v sinc(n t / 2) toward its point (prograde) or away from it.
        ex = s["ecc"]
        for (name, sgn, dv, _, dur, _, _), at in zip(burns, (math.pi, 0.0, 0.0, math.pi)):
            k = 2.0 * dv / drift.V_S * math.sin(drift.OMEGA_E * dur / 2.0) / (
                drift.OMEGA_E * dur / 2.0)
            ex += sgn * k * math.cos(at)
        self.assertLess(abs(ex), 1e-7)
        # The drift: the mean longitude, integrated here from the burns' times and the rate
        # between them, ends at the slot (1e-6 deg: the planner's iteration).
        m0 = math.radians(s["ta"]) - 2.0 * s["ecc"] * math.sin(math.radians(s["ta"]))
        lam = s["lon"] - math.degrees(2.0 * s["ecc"] * math.sin(m0))
        t, a = s["t0"], s["sma_km"] * 1e3
        for _, sgn, dv, tc, _, _, _ in burns:
            lam += -1.5 * 360.98564 / 86400.0 * (a - drift.A_S) / drift.A_S * (tc - t)
            t, a = tc, a + sgn * 2.0 * dv / drift.OMEGA_E
        self.assertAlmostEqual(lam, s["slot"], delta=1e-3)
        self.assertAlmostEqual(math.degrees(end["lam"]), s["slot"], delta=1e-6)
        # Positive burns (no firing backwards), A2 = B2 = y / 2, the drift west.
        self.assertTrue(all(b[2] > 0 for b in burns))
        self.assertAlmostEqual(burns[1][2], burns[3][2], delta=1e-12)
        self.assertAlmostEqual(burns[1][2], y / 2.0, delta=1e-12)

    def test_first_burn_centred_on_apogee(self):
        s = STATE
        burns, _, _, _ = drift.plan(s["t0"], s["lon"], s["sma_km"], s["ecc"], s["ta"],
                                    s["mass"], s["slot"], s["thrust"], s["isp"])
        # Kepler's equation solved exactly for the mean anomaly at the state; the apogee
        # (M = pi) then comes at the inertial rate omega + drift. The planner's M is first
        # order in e: e^2 ~ 8e-6 rad, 0.11 s; 1 s tolerance.
        e, nu = s["ecc"], math.radians(s["ta"])
        E = 2.0 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu / 2.0))
        M = (E - e * math.sin(E)) % (2.0 * math.pi)
        rate = drift.OMEGA_E + drift.drift_rate(s["sma_km"] * 1e3)
        self.assertAlmostEqual(burns[0][3], s["t0"] + (math.pi - M) / rate, delta=1.0)

    def test_nominal_procedure_holds_the_plan(self):
        with open(NOMINAL) as f:
            proc = f.read()
        m = re.search(r"scripts/leop-drift-plan\.py ([^)]*)\)", proc.replace("\n#    ", " "))
        self.assertIsNotNone(m, "the procedure names the planner's input")
        out = subprocess.run([sys.executable, PLANNER] + m.group(1).split(), check=True,
                             capture_output=True, text=True).stdout
        self.assertIn(out, proc)
        self.assertGreater(out.count("tc REA_TIMER_START"), 50)


if __name__ == "__main__":
    unittest.main()

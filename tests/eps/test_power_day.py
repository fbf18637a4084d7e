"""A full day at the March 2027 equinox on the real artss at max speed: the eclipse discharges
the battery to the depth a hand calculation from the loads and the capacity gives, and sunlight
recharges it to trickle charge on the time the charge rate gives."""
import math
import os
import unittest

import yaml

from eps_sys import DATA, Artss, run_until, start_with, values

R_EARTH_KM = 6378.137       # WGS84 equatorial radius
R_GEO_KM = 42164.17         # geostationary radius
SOLAR_DAY_S = 86400.0       # the Sun-relative rotation of a geostationary satellite
CAPACITY_AH = 50.0          # spacecraft.yaml eps.battery (checked against the file below)
CHARGE_A, CHARGE_EFF, FULL_SOC, SELF_PER_DAY = 5.0, 0.85, 0.995, 0.05


def mean_ocv(table, lo, hi):
    """Mean of the piecewise-linear open-circuit voltage over state of charge [lo, hi]."""
    pts = [(p["soc"], p["volt_v"]) for p in table]

    def at(x):
        for (s0, v0), (s1, v1) in zip(pts, pts[1:]):
            if s0 <= x <= s1:
                return v0 + (v1 - v0) * (x - s0) / (s1 - s0)
        return pts[-1][1] if x > pts[-1][0] else pts[0][1]
    xs = sorted({lo, hi} | {s for s, _ in pts if lo < s < hi})
    area = sum(0.5 * (at(a) + at(b)) * (b - a) for a, b in zip(xs, xs[1:]))
    return area / (hi - lo)


class EquinoxDay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(DATA, "spacecraft", "artss-geo", "spacecraft.yaml")) as f:
            cls.eps = yaml.safe_load(f)["eps"]

    def test_eclipse_depth_of_discharge_and_recharge(self):
        def mode_changes(c, change):
            """Simulation times of the EPS's "power mode A -> B" log lines for CHANGE."""
            return [float(l.split()[1]) for l in c.ok("log --last 4096").lines
                    if l.endswith(" eps power mode " + change)]

        sim = Artss("--paused", "--speed", "max", scenario="equinox")
        try:
            c = sim.client()
            # Heaters off (both heater control units) so the load is constant through the day:
            # the hand calculation then needs only the load, the eclipse length and the voltage.
            self.assertEqual(self.eps["battery"]["capacity_ah"], CAPACITY_AH)
            start_with(c, "THM_HCU_DIS 1", "THM_HCU_DIS 2")
            run_until(c, 60.0)
            v = values(c, "THM.HEATER_POWER", "EPS.BUS.LOAD", "EPS.MODE", "EPS.BATT.SOC",
                       "EPS.SA.POWER")
            self.assertEqual(v["THM.HEATER_POWER"], 0.0)
            self.assertEqual(v["EPS.MODE"], 2.0)  # TRICKLE: full at the start
            load_w = v["EPS.BUS.LOAD"]
            array_w = v["EPS.SA.POWER"]  # full sunlight, drive on the Sun
            samples = []

            def sample(x):
                if x["EPS.MODE"] == 0.0:  # DISCHARGE
                    samples.append(x)

            names = ("EPS.MODE", "EPS.BUS.VOLTAGE", "EPS.BUS.LOAD", "EPS.BATT.TEMP",
                     "EPS.BATT.DOD_LAST", "FDM.ECLIPSE")
            # The eclipse is centred near local midnight at 116 E, ~16:20 UTC.
            end = run_until(c, 64000.0, sample, names)
            self.assertGreater(len(samples), 20)
            self.assertEqual(end["EPS.MODE"], 1.0)  # CHARGE after the eclipse
            dod = end["EPS.BATT.DOD_LAST"]
            # The load is no longer constant with the heaters off: the torquer's coil (6 W)
            # switches with its duty and the wheel's draw follows its current, so the load is
            # its mean over the discharge polls (the heaters off, it varies by < 8 W).
            load_w = sum(s["EPS.BUS.LOAD"] for s in samples) / len(samples)
            self.assertLess(max(s["EPS.BUS.LOAD"] for s in samples) -
                            min(s["EPS.BUS.LOAD"] for s in samples), 8.0)
            # Hand calculation. Eclipse: the satellite crosses the Earth's shadow cylinder,
            # half-angle asin(Re / r) either side of midnight, at the solar-day rate (the
            # declination of ~0.1 deg at 16 h on the equinox day shortens the chord by < 1e-4).
            t_ecl = 2.0 * math.asin(R_EARTH_KM / R_GEO_KM) / (2.0 * math.pi) * SOLAR_DAY_S
            # Mean bus voltage by hand from the battery data: 27 cells at the open-circuit
            # voltage of the table, averaged over the charge range the eclipse uses (the
            # discharge current is nearly constant, so time runs with charge), corrected for
            # temperature (telemetry) and the I R drop, less the discharge diode. The range
            # depends on the answer: three rounds of fixed point settle it to 1e-6.
            bat = self.eps["battery"]
            temp_c = sum(s["EPS.BATT.TEMP"] for s in samples) / len(samples)
            dod_step = 0.5
            for _ in range(3):
                ocv = mean_ocv(bat["ocv_table"], 1.0 - dod_step, 1.0)
                v_cell = ocv + bat["temp_coeff_v_per_c"] * (temp_c - bat["ref_temp_c"])
                i_a = load_w / (bat["cells"] * v_cell)
                v_avg = bat["cells"] * (v_cell - i_a * bat["resistance_ohm_per_cell"]) - \
                    self.eps["discharge_diode_v"]
                dod_step = load_w * t_ecl / v_avg / 3600.0 / CAPACITY_AH
            # Penumbra: the light ramps over Tp = the Sun's diameter (0.533 deg at 0.996 AU) at
            # the solar-day rate, 128 s, either side. The array carries part of the load until
            # the light falls below x = load / array power; for a linear ramp the discharge is
            # shorter than a step at the shadow edge by Tp (1 - x) of full load in all.
            tp = 0.533 / 360.0 * SOLAR_DAY_S
            x = load_w / array_w
            dod_hand = dod_step * (1.0 - tp * (1.0 - x) / t_ecl)
            print("eclipse %.1f min, load %.1f W, array %.1f W, bus %.3f V (hand): DoD hand %.4f "
                  "(%.4f without the penumbra), model %.4f"
                  % (t_ecl / 60.0, load_w, array_w, v_avg, dod_hand, dod_step, dod))
            # 1 %: the light through the penumbra is the overlap of two discs, not a linear
            # ramp (~0.1 % of the total); 1/mean(V) for mean(1/V) with V spanning 37.9 to 32.5 V
            # (~0.2 %); the battery temperature taken as its mean over the polls (0.1 K: 0.01 %);
            # and the table mean taken over charge where the current is ~5 % higher at the end.
            self.assertAlmostEqual(dod, dod_hand, delta=0.01 * dod_hand)
            self.assertGreater(dod, 0.4)  # a deep eclipse-season cycle, as sized
            self.assertLess(dod, 0.7)
            # Recharge at the regulator limit (the array surplus, ~580 W, is well above 5 A):
            # charge to put back (dod - (1 - full_soc)) C at 5 A x 0.85, against a self-discharge
            # of 5 %/day of C.
            # The mode changes are timed by the EPS's own log lines (simulation time, to its 2 s
            # step), not by polls, whose spacing at max speed depends on the machine's load.
            (t_end_discharge,) = mode_changes(c, "DISCHARGE -> CHARGE")[-1:]
            hours = (dod - (1.0 - FULL_SOC)) * CAPACITY_AH / (
                CHARGE_A * CHARGE_EFF - SELF_PER_DAY * CAPACITY_AH / 24.0)
            run_until(c, 86400.0)
            t_trickle = [t for t in mode_changes(c, "CHARGE -> TRICKLE") if t > t_end_discharge]
            self.assertTrue(t_trickle, "no trickle charge by the end of the day")
            got_h = (t_trickle[0] - t_end_discharge) / 3600.0
            print("recharge to trickle in %.2f h (hand %.2f h)" % (got_h, hours))
            # 2 min: the self-discharge taken at the full charge state rather than the mean
            # (< 1 min) and the EPS's 2 s step at either end.
            self.assertAlmostEqual(got_h, hours, delta=2.0 / 60.0)
            v = values(c, "EPS.BATT.SOC", "EPS.BATT.CURRENT")
            self.assertGreaterEqual(v["EPS.BATT.SOC"], FULL_SOC)
            self.assertAlmostEqual(v["EPS.BATT.CURRENT"], 0.8, delta=1e-9)  # trickle_a
            c.close()
        finally:
            sim.stop()


if __name__ == "__main__":
    unittest.main()

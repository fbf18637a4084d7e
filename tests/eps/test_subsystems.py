"""EPS EHT mode, heater commands and eclipse cooling on the real artss (default scenario,
2027-03-15, eclipse season) at max speed, through telecommands on the control port."""
import unittest

from eps_sys import Artss, command, run_until, values

# The AOCS units' draw [W], EPS loads (docs/models/eps.md).
AOCS_LOADS = ("ESA.POWER", "RMA.POWER", "SSA.POWER", "HSA.POWER", "ACE.POWER", "RYT.POWER",
              "MWA.MWA1_POWER", "MWA.MWA2_POWER", "CPS.POWER")
FAST_AOCS_LOADS = ("RYT.POWER", "MWA.MWA1_POWER")  # change every 250 ms
HEATERS = {"BATT_A": 20.0, "BATT_B": 20.0, "TANK": 15.0, "SOUTH": 30.0, "EARTH": 20.0}


def heater_sum_of(v):
    return sum(w * v["THM.HTR.%s.ON" % h] for h, w in HEATERS.items())


def heater_sum(c):
    return heater_sum_of(values(c, *("THM.HTR.%s.ON" % h for h in HEATERS)))


class Subsystems(unittest.TestCase):
    def setUp(self):
        self.sim = Artss("--paused", "--speed", "max")
        self.c = self.sim.client()

    def tearDown(self):
        self.c.close()
        self.sim.stop()

    def test_eht_mode_and_back(self):
        c = self.c
        run_until(c, 600.0)
        self.assertEqual(values(c, "EPS.MODE")["EPS.MODE"], 2.0)  # TRICKLE
        command(c, "EPS_EHT_MODE ON")
        bus = []
        names = ("EPS.MODE", "EPS.BUS.VOLTAGE", "EPS.BATT.CURRENT", "EPS.BATT.VOLTAGE",
                 "EPS.EHT.ENABLED", "EPS.BUS.UNDERVOLT")
        # 100 s of the firing at 100x (about 1 s of wall time) gives hundreds of samples
        # whatever the machine's speed; the rest of it at max speed. Spans count from where the
        # simulation stands: at max speed the polls overshoot a target by minutes.
        t_on = values(c, "SIM.TIME")["SIM.TIME"]
        run_until(c, t_on + 100.0, lambda x: bus.append(x), names, speed="100")
        v = run_until(c, t_on + 1200.0, lambda x: bus.append(x), names)
        self.assertEqual(v["EPS.MODE"], 3.0)  # EHT
        self.assertEqual(v["EPS.EHT.ENABLED"], 1.0)
        # The battery feeds the 600 W EHT pair alone: I = -600 W / V (V of the step before,
        # which in 2 s at 16 A moves by < 5 mV: 2e-4 relative).
        self.assertAlmostEqual(v["EPS.BATT.CURRENT"], -600.0 / v["EPS.BATT.VOLTAGE"],
                               delta=600.0 / v["EPS.BATT.VOLTAGE"] * 2e-4)
        # No bus fluctuation: the array alone holds the bus at 42 V throughout the firing.
        during = [x for x in bus if x["EPS.MODE"] == 3.0]
        self.assertGreater(len(during), 5)
        for x in during:
            self.assertEqual(x["EPS.BUS.VOLTAGE"], 42.0)
            self.assertEqual(x["EPS.BUS.UNDERVOLT"], 0.0)
        command(c, "EPS_EHT_MODE OFF")
        v = values(c, *names)
        self.assertEqual(v["EPS.MODE"], 1.0)  # CHARGE: the firing took charge out
        self.assertGreater(v["EPS.BATT.CURRENT"], 0.0)
        log = "\n".join(c.ok("log --last 50").lines)
        self.assertIn("power mode TRICKLE -> EHT", log)
        self.assertIn("power mode EHT -> CHARGE", log)

    def test_heater_commands_power_and_temperature(self):
        c = self.c
        run_until(c, 60.0)
        t0 = values(c, "THM.BATTERY.TEMP")["THM.BATTERY.TEMP"]
        command(c, "THM_HTR_DIS 1", "THM_HTR_DIS 2")
        v = values(c, "THM.HTR.BATT_A.ENABLED", "THM.HTR.BATT_B.ENABLED", "THM.HEATER_POWER")
        self.assertEqual(v["THM.HTR.BATT_A.ENABLED"], 0.0)
        self.assertEqual(v["THM.HTR.BATT_B.ENABLED"], 0.0)
        self.assertEqual(v["THM.HEATER_POWER"], heater_sum(c))
        on = []
        names = ("THM.HTR.BATT_A.ON", "THM.HTR.BATT_B.ON", "THM.BATTERY.TEMP")
        v = run_until(c, 6 * 3600.0, lambda x: on.append(x), names)
        self.assertTrue(all(x["THM.HTR.BATT_A.ON"] == 0 and x["THM.HTR.BATT_B.ON"] == 0
                            for x in on))
        # Without its heaters the battery loses ~20 W net to space and the North panel:
        # 60 kJ/K cools by a few K in 6 h (1.2 K/h at first).
        t1 = v["THM.BATTERY.TEMP"]
        print("battery %.2f -> %.2f degC in 6 h without heaters" % (t0, t1))
        self.assertLess(t1, t0 - 2.0)
        self.assertLess(t1, 3.0)  # below the thermostat's on point
        before = values(c, "THM.HEATER_POWER")
        before_states = values(c, *("THM.HTR.%s.ON" % h for h in HEATERS))
        self.assertEqual(before_states["THM.HTR.BATT_A.ON"], 0.0)
        command(c, "THM_HTR_ENA 1", "THM_HTR_ENA 2")
        command(c)  # 3.5 s more, so that the EPS (which runs before the thermal model in a
        #             tick) has summed the heater power of at least one step since the switch
        after = values(c, "THM.HEATER_POWER", "EPS.BUS.LOAD", "THM.HTR.BATT_A.ON",
                       "THM.HTR.BATT_B.ON", "PLD.POWER", "PLD.EQUIPMENT.POWER", "TCRS.POWER",
                       *AOCS_LOADS)
        # Enabled below their on point, both switch on (and stay on for hours at -0.4 degC):
        # 40 W more heater power, and the bus load is the declared loads (heaters, payload,
        # equipment, TC&R, the AOCS units) plus the 50 W base
        # (a third heater switching in the last 2 s would break the equality: rare, the
        # thermostats switch about hourly).
        self.assertEqual(after["THM.HTR.BATT_A.ON"], 1.0)
        self.assertEqual(after["THM.HTR.BATT_B.ON"], 1.0)
        self.assertEqual(after["THM.HEATER_POWER"], heater_sum(c))
        self.assertEqual(before["THM.HEATER_POWER"], heater_sum_of(before_states))
        self.assertGreaterEqual(after["THM.HEATER_POWER"], 40.0)
        # The torquer (its 6 W coil with the PWM) and the wheel (its motor current) change
        # every 250 ms; the EPS summed them at its last 2 s step, up to 1.75 s before the
        # pause, so they are compared to within what they can move in that time (the coil
        # switching, 6 W, and the wheel's draw, < 0.5 W in 2 s on station). Every other term
        # changes only on the 2 s steps and must be exact (the C tests test_thm and
        # test_unit_power check the whole sum exactly at the EPS's instants).
        slow = 50.0 + after["THM.HEATER_POWER"] + after["PLD.POWER"] + \
            after["PLD.EQUIPMENT.POWER"] + after["TCRS.POWER"] + \
            sum(after[n] for n in AOCS_LOADS if n not in FAST_AOCS_LOADS)
        fast = after["EPS.BUS.LOAD"] - slow
        self.assertAlmostEqual(fast, sum(after[n] for n in FAST_AOCS_LOADS), delta=6.5)
        self.assertGreaterEqual(fast, 2.0 + 8.0)  # torquer and wheel electronics at least
        v = run_until(c, 12 * 3600.0, None, ("THM.BATTERY.TEMP",))
        print("battery back to %.2f degC after 6 h with heaters" % v["THM.BATTERY.TEMP"])
        self.assertGreater(v["THM.BATTERY.TEMP"], t1 + 2.0)

    def test_eclipse_cools_the_nodes(self):
        c = self.c
        names = ("FDM.ECLIPSE", "THM.SOLAR_ARRAY.TEMP", "THM.EARTH_DECK.TEMP")
        v = run_until(c, 14 * 3600.0, None, names)
        seen = []
        run_until(c, 18 * 3600.0, lambda x: seen.append(x), names)
        first = next(i for i, x in enumerate(seen) if x["FDM.ECLIPSE"] == 2)
        sun = [x for x in seen[:first] if x["FDM.ECLIPSE"] == 0]
        dark = [x for x in seen[first:] if x["FDM.ECLIPSE"] == 2]
        self.assertGreater(len(dark), 5)
        pre = sun[-1]
        coldest = min(dark, key=lambda x: x["THM.SOLAR_ARRAY.TEMP"])
        print("solar array %.1f degC in sunlight, %.1f in the umbra; Earth deck %.1f -> %.1f"
              % (pre["THM.SOLAR_ARRAY.TEMP"], coldest["THM.SOLAR_ARRAY.TEMP"],
                 pre["THM.EARTH_DECK.TEMP"], dark[-1]["THM.EARTH_DECK.TEMP"]))
        # The array (30 kJ/K radiating from 40 m^2) has a time constant of minutes: in an hour
        # of umbra it falls below -100 degC; the Earth deck, lit by the Sun nearly behind the
        # Earth before the eclipse, cools by more than 5 K.
        self.assertGreater(pre["THM.SOLAR_ARRAY.TEMP"], 35.0)
        self.assertLess(coldest["THM.SOLAR_ARRAY.TEMP"], -100.0)
        self.assertLess(dark[-1]["THM.EARTH_DECK.TEMP"], pre["THM.EARTH_DECK.TEMP"] - 5.0)
        self.assertEqual(v["FDM.ECLIPSE"], 0.0)


if __name__ == "__main__":
    unittest.main()

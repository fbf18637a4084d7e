/* The EPS on the real spacecraft and default scenario (2027-03-15, on station, battery full):
 * power balance in sunlight, the EHT mode through the EPS-owned demand entry, reconditioning,
 * and the battery cell short and solar array string loss anomalies. */
#include <erfa.h>
#include <math.h>

#include "eps_core.h"
#include "testutil.h"

/* In sunlight with the battery full the array carries the bus: what it delivers is the load, the
 * trickle charge and the shunt, to rounding (the model's own bookkeeping must balance). */
static void test_sunlight_balance(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 600.0);
    assert_int_equal((int)tc_get(&t, "EPS.MODE"), 2); /* TRICKLE */
    double p_sa = tc_get(&t, "EPS.SA.POWER");
    double used = tc_get(&t, "EPS.BUS.LOAD") + tc_get(&t, "EPS.SHUNT.POWER") +
                  tc_get(&t, "EPS.BATT.CURRENT") * tc_get(&t, "EPS.BATT.VOLTAGE");
    /* The charge current is set from the previous step's voltage: the step-to-step change of
     * the battery voltage (< 1 mV) times 0.8 A is the only mismatch. */
    assert_near(used, p_sa, 0.01);
    assert_near(tc_get(&t, "EPS.BUS.VOLTAGE"), 42.0, 1e-12);
    /* The bus load is the sum of the declared loads plus the platform base (data-driven): the
     * heaters, TC&R, payload (its transponder and its 130 W of other equipment, on with it) and
     * the AOCS units, and the 50 W of platform units no model declares. */
    assert_near(tc_get(&t, "PLD.EQUIPMENT.POWER"), 130.0, 0.0);
    double loads = 50.0 + tc_get(&t, "THM.HEATER_POWER") + tc_get(&t, "TCRS.POWER") +
                   tc_get(&t, "PLD.POWER") + tc_get(&t, "PLD.EQUIPMENT.POWER") + tc_aocs_power(&t);
    assert_near(tc_get(&t, "EPS.BUS.LOAD"), loads, 1e-9);
    /* Array current by hand: 48 strings x 0.70 A x cos(incidence) x (1 - 0.002 (T - 28))
     * x 0.98^3 / d^2, with the drive on the Sun (cos = sqrt(1 - sun_y^2) about the pitch axis),
     * the array temperature from the thermal model and d from ERFA. */
    double sy = tc_get(&t, "FDM.SUN_B_Y");
    double ta = tc_get(&t, "THM.SOLAR_ARRAY.TEMP");
    double d1, d2, pvh[2][3], pvb[2][3];
    simtime_tt(&t.c->epoch, t.c->t_ns, &d1, &d2);
    eraEpv00(d1, d2, pvh, pvb);
    double au = eraPm(pvh[0]);
    double want =
        48 * 0.70 * sqrt(1 - sy * sy) * (1 - 0.002 * (ta - 28.0)) * pow(0.98, 3.0) / (au * au);
    /* The drive tracks at 0.1 deg/s; in 600 s the Sun moved 2.5 deg and the drive is on it;
     * the array temperature is from one thermal step earlier (changes < 1e-3 K per step); the
     * Sun distance is refreshed hourly (< 2e-5 AU): 1e-4 relative. */
    assert_near(tc_get(&t, "EPS.SA.CURRENT"), want, want * 1e-4);
    tc_free(&t);
}

/* The EHT mode: the battery leaves the array and feeds the EHTs; the array alone holds the bus
 * at its regulated voltage, so the bus does not move; dropping the demand returns to charge. */
static void test_eht_mode(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 600.0);
    double load = tc_get(&t, "EPS.BUS.LOAD");
    tc_put(&t, "EPS.EHT.DEMAND", 1.0);
    tc_run(&t, 298.0);
    assert_int_equal((int)tc_get(&t, "EPS.MODE"), 3); /* EHT */
    double vb = tc_get(&t, "EPS.BATT.VOLTAGE");
    tc_run(&t, 2.0);
    /* 600 W of EHT power from the battery alone: I = -P / V, V of the step before (the current
     * is set before the voltage it causes). */
    assert_near(tc_get(&t, "EPS.BATT.CURRENT"), -600.0 / vb, 1e-9);
    assert_near(tc_get(&t, "EPS.BUS.VOLTAGE"), 42.0, 1e-12);
    assert_near(tc_get(&t, "EPS.BUS.LOAD"), load, 25.0); /* heaters may cycle (<= 20 W each) */
    assert_int_equal((int)tc_get(&t, "EPS.BUS.UNDERVOLT"), 0);
    double soc = tc_get(&t, "EPS.BATT.SOC");
    tc_put(&t, "EPS.EHT.DEMAND", 0.0);
    tc_run(&t, 10.0);
    assert_int_equal((int)tc_get(&t, "EPS.MODE"), 1); /* CHARGE: the firing took charge out */
    assert_true(tc_get(&t, "EPS.BATT.CURRENT") > 0.0);
    /* 300 s at ~17 A took 1.4 Ah of 50: 2.9 %. */
    assert_near(1.0 - soc, 300.0 * 600.0 / vb / 3600.0 / 50.0, 0.002);
    /* The telecommand does the same. */
    assert_int_equal(tc_command(&t, "eps", "eht_mode", 1.0), 0);
    tc_run(&t, 4.0);
    assert_int_equal((int)tc_get(&t, "EPS.MODE"), 3);
    assert_int_equal((int)tc_get(&t, "EPS.EHT.ENABLED"), 1);
    assert_int_equal(tc_command(&t, "eps", "eht_mode", 0.0), 0);
    tc_run(&t, 4.0);
    assert_int_equal((int)tc_get(&t, "EPS.MODE"), 1);
    assert_true(tc_logged(&t, "eps", "power mode EHT -> CHARGE"));
    tc_free(&t);
}

/* Reconditioning: deep discharge through the 3 ohm resistor to 1.0 V per cell, then the
 * pull-up at the full charge rate. */
static void test_reconditioning(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 10.0);
    assert_int_equal(tc_command(&t, "eps", "recondition", 1.0), 0);
    tc_run(&t, 4.0);
    assert_int_equal((int)tc_get(&t, "EPS.MODE"), 4); /* RECOND */
    double v = tc_get(&t, "EPS.BATT.VOLTAGE");
    assert_near(tc_get(&t, "EPS.BATT.CURRENT"), -v / 3.0, 0.05); /* Ohm's law, V of a step ago */
    /* 50 Ah at ~12 A: about 4.3 h to the end voltage. */
    int64_t t_end = 0;
    for (int k = 0; k < 8 * 60 && t_end == 0; k++) {
        tc_run(&t, 60.0);
        if ((int)tc_get(&t, "EPS.MODE") == 5)
            t_end = t.c->t_ns;
    }
    assert_true(t_end > 0);
    assert_true(tc_logged(&t, "eps", "end of discharge"));
    assert_true(tc_get(&t, "EPS.BATT.SOC") < 0.05);
    double hours = (double)t_end * 1e-9 / 3600.0;
    assert_true(hours > 3.5 && hours < 5.0);
    tc_run(&t, 60.0);
    assert_near(tc_get(&t, "EPS.BATT.CURRENT"), 5.0, 1e-12); /* pull-up at max_charge_a */
    tc_free(&t);
}

/* One shorted cell of 27: the battery voltage drops by its share, at once. */
static void test_cell_short(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 600.0);
    double v0 = tc_get(&t, "EPS.BATT.VOLTAGE");
    assert_int_equal(tc_anomaly(&t, "eps", "battery_cell_short", true, 1.0), 0);
    tc_run(&t, 2.0);
    /* V = n (ocv + k dT + I R): with the same charge state, temperature and current it scales
     * with the cell count; in 2 s they change the cell voltage by < 1e-5 V. */
    assert_near(tc_get(&t, "EPS.BATT.VOLTAGE") / v0, 26.0 / 27.0, 2e-5);
    assert_int_equal((int)tc_get(&t, "EPS.BATT.CELLS"), 26);
    assert_int_equal(tc_anomaly(&t, "eps", "battery_cell_short", false, 0.0), 0);
    tc_run(&t, 2.0);
    assert_near(tc_get(&t, "EPS.BATT.VOLTAGE"), v0, 1e-3);
    assert_int_not_equal(tc_anomaly(&t, "eps", "battery_cell_short", true, 27.0), 0);
    tc_free(&t);
}

/* Losing 6 of 48 strings removes an eighth of the array current. */
static void test_string_loss(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 600.0);
    double i0 = tc_get(&t, "EPS.SA.CURRENT");
    assert_int_equal(tc_anomaly(&t, "eps", "array_string_loss", true, 6.0), 0);
    tc_run(&t, 2.0);
    /* In 2 s the incidence changes by < 1e-7 and the array temperature by < 1e-3 K. */
    assert_near(tc_get(&t, "EPS.SA.CURRENT") / i0, 42.0 / 48.0, 1e-5);
    assert_int_equal((int)tc_get(&t, "EPS.SA.STRINGS"), 42);
    tc_free(&t);
}

/* The stowed array of the transfer orbit (leop scenario): each folded wing's outer panel
 * (8 strings, normal -y for the North wing, +y for the South one) is lit from its front only.
 * The EPS's own step is run with the Sun set in its inputs, and its current compared with the
 * string law written out here: lit strings x 0.70 A x cos x (1 - 0.002 (T - 28)) x 0.98^3 / d^2,
 * with T the array temperature it reads and d from ERFA. */
static void test_stowed_array(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "leop");
    tc_run(&t, 10.0);
    assert_int_equal((int)tc_get(&t, "EPS.SA.DEPLOYED"), 0);
    struct sim_model *m = tc_model(&t, "eps");
    struct model_ctx ctx = {.t_ns = t.c->t_ns,
                            .dt_ns = m->def->period_ns,
                            .pool = &t.c->pool,
                            .time = &t.c->epoch,
                            .log = t.log};
    double d1, d2, pvh[2][3], pvb[2][3];
    simtime_tt(&t.c->epoch, t.c->t_ns, &d1, &d2);
    eraEpv00(d1, d2, pvh, pvb);
    double au = eraPm(pvh[0]);
    double ta = tc_get(&t, "THM.SOLAR_ARRAY.TEMP");
    double per_string = 0.70 * (1 - 0.002 * (ta - 28.0)) * pow(0.98, 3.0) / (au * au);
    const double deg = M_PI / 180.0;
    /* Sun directions (body axes) and the strings x cos the two panels give: along +y only the
     * South wing (8 x 1; the North one sees its back); the 58.7 deg sun angle of the transfer
     * orbit in the x-y and y-z planes (8 x cos 58.7); 67 deg from -y (the orbit normal in June,
     * the North wing: 8 x cos 67); across the spin axis (both edge-on: 0). */
    const struct {
        double s[3], lit;
    } cases[] = {
        {{0.0, 1.0, 0.0}, 8.0},
        {{0.0, -1.0, 0.0}, 8.0},
        {{sin(58.7 * deg), cos(58.7 * deg), 0.0}, 8.0 * cos(58.7 * deg)},
        {{0.0, cos(58.7 * deg), -sin(58.7 * deg)}, 8.0 * cos(58.7 * deg)},
        {{sin(67.0 * deg) * 0.6, -cos(67.0 * deg), sin(67.0 * deg) * 0.8}, 8.0 * cos(67.0 * deg)},
        {{1.0, 0.0, 0.0}, 0.0},
        {{0.0, 0.0, -1.0}, 0.0},
    };
    for (size_t k = 0; k < sizeof(cases) / sizeof(cases[0]); k++) {
        tc_put(&t, "FDM.SUN_B_X", cases[k].s[0]);
        tc_put(&t, "FDM.SUN_B_Y", cases[k].s[1]);
        tc_put(&t, "FDM.SUN_B_Z", cases[k].s[2]);
        tc_put(&t, "FDM.ILLUM", 1.0);
        m->def->step(m->state, m->params, m->io, &ctx);
        double want = cases[k].lit * per_string;
        /* The same law in another order of operations, the Sun distance the EPS refreshed at
         * most an hour ago (< 2e-5 AU: 4e-5 relative): 1e-4 relative, or 1e-12 A for 0. */
        if (fabs(tc_get(&t, "EPS.SA.CURRENT") - want) > want * 1e-4 + 1e-12)
            fail_msg("case %zu: %.9f A, want %.9f A", k, tc_get(&t, "EPS.SA.CURRENT"), want);
        assert_near(tc_get(&t, "EPS.SA.COS_INCIDENCE"), cases[k].lit / 48.0, 1e-12);
        assert_near(tc_get(&t, "EPS.SA.POWER"), tc_get(&t, "EPS.SA.CURRENT") * 42.0, 1e-9);
    }
    /* Deployed, the same Sun along +y lights no wing (the drive turns them about y). */
    assert_int_equal(tc_command(&t, "eps", "deploy", 1.0), 0);
    tc_put(&t, "FDM.SUN_B_X", 0.0);
    tc_put(&t, "FDM.SUN_B_Y", 1.0);
    tc_put(&t, "FDM.SUN_B_Z", 0.0);
    m->def->step(m->state, m->params, m->io, &ctx);
    assert_near(tc_get(&t, "EPS.SA.CURRENT"), 0.0, 1e-12);
    tc_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sunlight_balance), cmocka_unit_test(test_eht_mode),
        cmocka_unit_test(test_reconditioning),   cmocka_unit_test(test_cell_short),
        cmocka_unit_test(test_string_loss),      cmocka_unit_test(test_stowed_array),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* The thermal model on the real spacecraft (default scenario): the sunlit solar array node
 * against its analytic radiative equilibrium, heater commands and their power on the bus, and
 * the heater stuck on / stuck off and thermistor failure anomalies. */
#include <erfa.h>
#include <math.h>
#include <stdio.h>

#include "eps_core.h"
#include "models/thermal/thm_model.h"
#include "testutil.h"

#define SIGMA 5.670374419e-8

/* A sunlit node that radiates from both faces settles where absorbed = emitted:
 * a A_s S cos / d^2 = e sigma A_r T^4 (plus 0.1 W/K to the body, which shifts T by < 0.02 K:
 * 3 W over 4 e sigma A_r T^3 = 225 W/K). Its time constant is ~130 s; after 2 h it is there. */
static void test_array_equilibrium(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 7200.0);
    double sy = tc_get(&t, "FDM.SUN_B_Y");
    double d1, d2, pvh[2][3], pvb[2][3];
    simtime_tt(&t.c->epoch, t.c->t_ns, &d1, &d2);
    eraEpv00(d1, d2, pvh, pvb);
    double au = eraPm(pvh[0]);
    double absorbed = 0.65 * 20.0 * 1361.0 * sqrt(1.0 - sy * sy) / (au * au);
    double t_k = pow(absorbed / (0.8 * SIGMA * 40.0), 0.25);
    assert_near(tc_get(&t, "THM.SOLAR_ARRAY.TEMP"), t_k - 273.15, 0.05);
    tc_free(&t);
}

static const struct thm_state *thm(struct tcore *t)
{
    return tc_model(t, "thermal")->state;
}

/* The heater power the switch states add up to. */
static double on_power(const struct tcore *t)
{
    static const char *const n[] = {"BATT_A", "BATT_B", "TANK", "SOUTH", "EARTH"};
    static const double w[] = {20, 20, 15, 30, 20};
    char name[64];
    double p = 0;
    for (int k = 0; k < 5; k++) {
        snprintf(name, sizeof(name), "THM.HTR.%s.ON", n[k]);
        p += tc_get(t, name) * w[k];
    }
    return p;
}

/* Heater commands: a failed-open battery thermistor makes both battery heaters call for heat;
 * disabling heater 1 (BATT_A) and then HCU2 (BATT_B, SOUTH, EARTH) removes their power from the
 * heater total and from the bus load the EPS sees. */
static void test_heater_commands_and_thermistor(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 60.0);
    double true_c = thm(&t)->t_k[3] - 273.15;
    assert_near(tc_get(&t, "THM.BATTERY.TEMP"), true_c, 0.01);
    assert_int_equal(tc_anomaly(&t, "thermal", "thermistor_failure", true, 4.0), 0);
    tc_run(&t, 4.0);
    assert_true(tc_get(&t, "THM.BATTERY.TEMP") == -150.0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_A.ON"), 1);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_B.ON"), 1);
    /* The heaters run on: over 3 h the real battery warms (40 W into 60 kJ/K, less its losses:
     * at least 3 K), though the thermistor still reads -150. */
    double c0 = thm(&t)->t_k[3];
    tc_run(&t, 3 * 3600.0);
    assert_true(thm(&t)->t_k[3] - c0 > 3.0);
    assert_near(tc_get(&t, "THM.HEATER_POWER"), on_power(&t), 1e-9);
    assert_int_equal(tc_command(&t, "thermal", "heater_disable", 1.0), 0);
    tc_run(&t, 4.0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_A.ON"), 0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_A.ENABLED"), 0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_B.ON"), 1);
    assert_near(tc_get(&t, "THM.HEATER_POWER"), on_power(&t), 1e-9);
    /* The EPS runs before the thermal model in a tick: its load is the heater power of the
     * thermal step 2 s earlier, plus the payload (transponder and equipment), TC&R, the 50 W
     * platform base and the AOCS units (which run before the EPS in the tick: their draw of
     * this tick). */
    double h = tc_get(&t, "THM.HEATER_POWER"),
           pl = tc_get(&t, "PLD.POWER") + tc_get(&t, "PLD.EQUIPMENT.POWER"),
           tr = tc_get(&t, "TCRS.POWER");
    tc_run(&t, 2.0);
    assert_near(tc_get(&t, "EPS.BUS.LOAD"), 50.0 + h + pl + tr + tc_aocs_power(&t), 1e-9);
    assert_int_equal(tc_command(&t, "thermal", "hcu_disable", 2.0), 0);
    tc_run(&t, 4.0);
    assert_int_equal((int)tc_get(&t, "THM.HCU2.ENABLED"), 0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_B.ON"), 0);
    assert_near(tc_get(&t, "THM.HEATER_POWER"), tc_get(&t, "THM.HTR.TANK.ON") * 15, 1e-9);
    assert_int_not_equal(tc_command(&t, "thermal", "heater_enable", 6.0), 0);
    assert_int_equal(tc_anomaly(&t, "thermal", "thermistor_failure", false, 4.0), 0);
    tc_run(&t, 2.0);
    assert_near(tc_get(&t, "THM.BATTERY.TEMP"), thm(&t)->t_k[3] - 273.15, 0.01);
    tc_free(&t);
}

/* The SOUTH heater (4) stuck on: it heats whatever the thermostat (off above -5 degC, the panel
 * is near +15) and the commands say. Against a twin without the anomaly, the panel after 6 h is
 * warmer by about 30 W over its ~8 W/K of losses (radiation 4 e sigma A T^3 = 3.3 W/K plus
 * 5 W/K of links) times (1 - e^(-6 h / tau)), tau = C / G ~ 2 h: 2 to 5 K. */
static void test_heater_stuck_on(void **s)
{
    (void)s;
    struct tcore a, b;
    tc_build(&a, "default");
    tc_build(&b, "default");
    tc_run(&a, 10.0);
    tc_run(&b, 10.0);
    assert_int_equal((int)tc_get(&a, "THM.HTR.SOUTH.ON"), 0);
    assert_int_equal(tc_anomaly(&a, "thermal", "heater_stuck_on", true, 4.0), 0);
    assert_int_equal(tc_command(&a, "thermal", "heater_disable", 4.0), 0);
    tc_run(&a, 6 * 3600.0);
    tc_run(&b, 6 * 3600.0);
    assert_int_equal((int)tc_get(&a, "THM.HTR.SOUTH.ON"), 1);
    assert_int_equal((int)tc_get(&a, "THM.HTR.SOUTH.ENABLED"), 0);
    double dt = tc_get(&a, "THM.SOUTH_PANEL.TEMP") - tc_get(&b, "THM.SOUTH_PANEL.TEMP");
    printf("south panel warmer by %.3f K after 6 h with its heater stuck on\n", dt);
    assert_true(dt > 2.0 && dt < 5.0);
    tc_free(&a);
    tc_free(&b);
}

/* BATT_A (1) stuck off while its thermostat calls for heat (failed-cold thermistor): BATT_A
 * stays off, BATT_B comes on. */
static void test_heater_stuck_off(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    assert_int_equal(tc_anomaly(&t, "thermal", "heater_stuck_off", true, 1.0), 0);
    assert_int_equal(tc_anomaly(&t, "thermal", "thermistor_failure", true, 4.0), 0);
    tc_run(&t, 10.0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_A.ON"), 0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_B.ON"), 1);
    assert_int_equal(tc_anomaly(&t, "thermal", "heater_stuck_off", false, 1.0), 0);
    tc_run(&t, 4.0);
    assert_int_equal((int)tc_get(&t, "THM.HTR.BATT_A.ON"), 1);
    assert_true(tc_logged(&t, "thermal", "heater_stuck_off injected on BATT_A"));
    tc_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_array_equilibrium),
        cmocka_unit_test(test_heater_commands_and_thermistor),
        cmocka_unit_test(test_heater_stuck_on),
        cmocka_unit_test(test_heater_stuck_off),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

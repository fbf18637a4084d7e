/* EHT firing into the EPS (issue 12): on the default core, a ground-commanded firing of the odd
 * EHT pair (17/19, enabled at the ECA) takes the EPS into its EHT mode by itself, the battery
 * alone feeding the pair's eps.eht_power_w (I = -P / V, V of the step before); the end of the
 * firing returns it to the array. Without the ECA enable nothing fires and the EPS stays put. */
#include "aocs_core.h"

static void test_eht_firing_drives_eps(void **s)
{
    (void)s;
    struct aocs_t t;
    at_build(&t);
    at_run(&t, 600.0);
    assert_true(at_get(&t, "EPS.MODE") != 3.0);
    /* Not enabled at the ECA: rejected by the CPS, no thrust, no EHT mode. */
    assert_int_equal(at_cmd(&t, "cps", "eht_fire", 1), 0);
    at_run(&t, 4.0);
    assert_near(at_get(&t, "CPS.EHT_MASK"), 0.0, 0.0);
    assert_true(at_get(&t, "EPS.MODE") != 3.0);
    assert_int_equal(at_cmd(&t, "cps", "eht_stop", 0), 0);
    assert_int_equal(at_cmd(&t, "cps", "eca_enable", 1), 0);
    assert_int_equal(at_cmd(&t, "cps", "eht_fire", 1), 0);
    at_run(&t, 4.0);
    assert_near(at_get(&t, "CPS.EHT_MASK"), 5.0, 0.0); /* 17 and 19 */
    assert_near(at_get(&t, "EPS.MODE"), 3.0, 0.0);
    /* Sample on a 2 s EPS step: the voltage the current was set from is the step before's. */
    while (t.c->t_ns % MS_TO_NS(2000) != MS_TO_NS(1000))
        at_run(&t, 0.01);
    double vb = at_get(&t, "EPS.BATT.VOLTAGE");
    at_run(&t, 2.0);
    assert_near(at_get(&t, "EPS.BATT.CURRENT"), -600.0 / vb, 1e-9);
    assert_int_equal(at_cmd(&t, "cps", "eht_stop", 0), 0);
    at_run(&t, 4.0);
    assert_near(at_get(&t, "CPS.EHT_MASK"), 0.0, 0.0);
    /* Back to the array: charge or trickle (6 s of firing took only 0.05 % of the charge). */
    double mode = at_get(&t, "EPS.MODE");
    assert_true(mode == 1.0 || mode == 2.0);
    at_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eht_firing_drives_eps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

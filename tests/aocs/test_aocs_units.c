/* AOCS units on a core built from the real spacecraft and scenario files: sensor outputs against
 * the FDM truth, the eleven-second timer, the EHT enable logic, and every anomaly through the
 * models' anomaly() hooks, each shown the way telemetry would show the real failure. */
#include "aocs_core.h"

static struct aocs_t T;

static int setup_core(void **s)
{
    (void)s;
    at_build(&T);
    at_run(&T, 600.0); /* past the capture transient */
    return 0;
}

static int free_core(void **s)
{
    (void)s;
    at_free(&T);
    return 0;
}

/* Mean and standard deviation of (ESA - truth) over n 250 ms samples. */
static void esa_err(const char *esa, const char *truth, int n, double *mean, double *sd)
{
    double s = 0, s2 = 0;
    for (int i = 0; i < n; i++) {
        at_run(&T, 0.25);
        double e = at_get(&T, esa) - at_get(&T, truth);
        s += e;
        s2 += e * e;
    }
    *mean = s / n;
    *sd = sqrt(fmax(0.0, s2 / n - *mean * *mean));
}

static void test_esa_noise_bias_loss(void **s)
{
    (void)s;
    double m, sd;
    esa_err("ESA.ROLL", "FDM.ROLL", 4000, &m, &sd);
    printf("ESA roll error: mean %.5f sd %.5f deg\n", m, sd);
    /* sd: 0.015 deg configured, estimated from 4000 samples to ~1.1 % (1 sigma), plus the
     * 0.001 deg quantum (adds 0.0003/0.015 in quadrature): 0.0135..0.0165 is 9 sigma wide. */
    assert_true(sd > 0.0135 && sd < 0.0165);
    assert_near(m, 0.0, 0.0015); /* 6 sigma of the mean of 4000 samples (0.015/63) */
    double bias[2] = {0.2, -0.1};
    at_anomaly(&T, "esa", "bias", true, bias);
    esa_err("ESA.PITCH", "FDM.PITCH", 4000, &m, &sd);
    assert_near(m, -0.1, 0.0015);
    at_anomaly(&T, "esa", "bias", false, NULL);
    double f[1] = {5.0};
    at_anomaly(&T, "esa", "noise_increase", true, f);
    esa_err("ESA.ROLL", "FDM.ROLL", 4000, &m, &sd);
    printf("ESA roll noise x5: sd %.5f deg\n", sd);
    assert_true(sd > 0.075 * 0.96 && sd < 0.075 * 1.04); /* 3.5 sigma of the sd estimate */
    at_anomaly(&T, "esa", "noise_increase", false, NULL);
    at_anomaly(&T, "esa", "loss_of_earth", true, NULL);
    at_run(&T, 1.0);
    assert_true(at_get(&T, "ESA.VALID") == 0.0);
    assert_true(at_get(&T, "ESA.EARTH_PRESENT") == 0.0);
    at_anomaly(&T, "esa", "loss_of_earth", false, NULL);
    at_run(&T, 1.0);
    assert_true(at_get(&T, "ESA.VALID") == 1.0);
}

static double gyro_minus_truth(double seconds)
{
    double c0 = at_get(&T, "RMA.YAW_COUNT"), truth = 0.0;
    int n = (int)(seconds * 4.0);
    for (int i = 0; i < n; i++) {
        at_run(&T, 0.25);
        truth += at_get(&T, "FDM.W_B_Z") * 0.25;
    }
    return ((at_get(&T, "RMA.YAW_COUNT") - c0) * 1e-4 - truth) / seconds * 3600.0;
}

static void test_rma_drift_step(void **s)
{
    (void)s;
    assert_int_equal(at_cmd(&T, "rma", "roll_power", 1), 0);
    assert_int_equal(at_cmd(&T, "rma", "yaw_power", 1), 0);
    at_run(&T, 60.0);
    assert_true(at_get(&T, "RMA.ROLL_READY") == 0.0); /* warming up for 180 s */
    at_run(&T, 3600.0);
    assert_true(at_get(&T, "RMA.ROLL_READY") == 1.0);
    /* Mean yaw-gyro rate minus the true body yaw rate (FDM.W_B_Z, the gyro's input) over
     * 1800 s windows, before and after the step. */
    double r0 = gyro_minus_truth(1800.0);
    double a[2] = {1, 2.0};
    at_anomaly(&T, "rma", "drift_step", true, a);
    double r1 = gyro_minus_truth(1800.0);
    printf("yaw gyro drift %.4f -> %.4f deg/h after a 2 deg/h step\n", r0, r1);
    /* The warm-up transient (3 deg/h, tau 900 s) still decays between the two windows
     * [3660, 5460] and [5460, 7260] s after switch-on: its window means. */
    double w0 = 3.0 * 900.0 / 1800.0 * (exp(-3660.0 / 900.0) - exp(-5460.0 / 900.0));
    double w1 = 3.0 * 900.0 / 1800.0 * (exp(-5460.0 / 900.0) - exp(-7260.0 / 900.0));
    /* ARW over 1800 s: 5e-5 x sqrt(1800) = 0.0021 deg -> 0.0042 deg/h 1 sigma per window;
     * quantisation 1e-4 deg per window (0.0002 deg/h): 0.02 is 3.4 sigma of the difference. */
    assert_near(r1 - r0, 2.0 + w1 - w0, 0.02);
    assert_near(r0, -0.6 + w0, 0.02);
    at_anomaly(&T, "rma", "drift_step", false, NULL);
}

static void test_eleven_second_timer(void **s)
{
    (void)s;
    double f0 = at_get(&T, "CPS.FIRINGS");
    assert_int_equal(at_cmd(&T, "cps", "rea_fire", 5), 0);
    at_run(&T, 1.0);
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 4)) != 0);
    assert_true(at_get(&T, "CPS.FORCE_B_X") > 9.9);
    at_run(&T, 9.5);
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 4)) != 0);
    at_run(&T, 1.0); /* 11.5 s after the command: the timer has ended the firing */
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 4)) == 0);
    assert_true(at_get(&T, "CPS.FORCE_B_X") == 0.0);
    assert_true(at_get(&T, "CPS.FIRINGS") == f0 + 1);
    /* timer_start keeps it going */
    assert_int_equal(at_cmd(&T, "cps", "rea_fire", 5), 0);
    at_run(&T, 8.0);
    assert_int_equal(at_cmd(&T, "cps", "timer_start", 0), 0);
    at_run(&T, 8.0);
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 4)) != 0);
    at_run(&T, 4.0);
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 4)) == 0);
    /* failed timer: the manual firing is not terminated */
    at_anomaly(&T, "cps", "timer_failure", true, NULL);
    assert_int_equal(at_cmd(&T, "cps", "rea_fire", 5), 0);
    at_run(&T, 20.0);
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 4)) != 0);
    assert_int_equal(at_cmd(&T, "cps", "rea_stop", 0), 0);
    at_run(&T, 0.1);
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 4)) == 0);
    at_anomaly(&T, "cps", "timer_failure", false, NULL);
}

static void test_eht_enable(void **s)
{
    (void)s;
    double r0 = at_get(&T, "CPS.EHT_REJECTS");
    assert_int_equal(at_cmd(&T, "cps", "eht_fire", 2), 0);
    at_run(&T, 5.0);
    assert_true(at_get(&T, "CPS.EHT_MASK") == 0.0);
    assert_true(at_get(&T, "CPS.FORCE_B_Y") == 0.0);
    assert_true(at_get(&T, "CPS.EHT_REJECTS") == r0 + 1);
    assert_int_equal(at_cmd(&T, "cps", "eht_stop", 0), 0);
    /* ECA enable failure: the enable is received, the pair stays disabled */
    double a[1] = {2};
    at_anomaly(&T, "cps", "eht_enable_failure", true, a);
    assert_int_equal(at_cmd(&T, "cps", "eca_enable", 2), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "CPS.ECA_EVEN") == 0.0);
    at_anomaly(&T, "cps", "eht_enable_failure", false, NULL);
    assert_int_equal(at_cmd(&T, "cps", "eca_enable", 2), 0);
    assert_int_equal(at_cmd(&T, "cps", "eht_fire", 2), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "CPS.EHT_MASK") == 10.0); /* 14 and 16 */
    assert_near(at_get(&T, "CPS.FORCE_B_Y"), 0.8, 1e-12);
    assert_int_equal(at_cmd(&T, "cps", "eht_stop", 0), 0);
    assert_int_equal(at_cmd(&T, "cps", "eca_disable", 2), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "CPS.EHT_MASK") == 0.0);
}

static void test_rea_valve_anomalies(void **s)
{
    (void)s;
    double a[1] = {7};
    at_anomaly(&T, "cps", "rea_failed_closed", true, a);
    assert_int_equal(at_cmd(&T, "cps", "rea_fire", 7), 0);
    at_run(&T, 1.0);
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 6)) == 0);
    assert_int_equal(at_cmd(&T, "cps", "rea_stop", 0), 0);
    at_anomaly(&T, "cps", "rea_failed_closed", false, NULL);
    at_anomaly(&T, "cps", "rea_stuck_open", true, a);
    at_run(&T, 30.0); /* beyond any timer: a stuck valve does not listen to it */
    assert_true(((unsigned)at_get(&T, "CPS.REA_MASK") & (1u << 6)) != 0);
    assert_near(at_get(&T, "CPS.FORCE_B_X"), -10.0, 1e-9);
    assert_near(at_get(&T, "CPS.TORQUE_B_Z"), 0.5, 1e-9); /* 0.05 m x -10 N about yaw */
    at_anomaly(&T, "cps", "rea_stuck_open", false, NULL);
    at_run(&T, 0.1);
    assert_true(at_get(&T, "CPS.REA_MASK") == 0.0);
}

static void test_wheel_anomalies(void **s)
{
    (void)s;
    /* Pivot: commanded beyond the electrical limit stops at 2.3 deg; stuck stays put. */
    assert_int_equal(at_cmd(&T, "mwa", "pivot1", 3.0), 0);
    at_run(&T, 300.0); /* 0.01 deg/s */
    assert_near(at_get(&T, "MWA.MWA1_PIVOT"), 2.3, 1e-9);
    assert_near(at_get(&T, "FDM.MWA1_PIVOT"), 2.3, 1e-6);
    double w1[1] = {1};
    at_anomaly(&T, "mwa", "pivot_stuck", true, w1);
    assert_int_equal(at_cmd(&T, "mwa", "pivot_zero1", 0), 0);
    at_run(&T, 60.0);
    assert_near(at_get(&T, "MWA.MWA1_PIVOT"), 2.3, 1e-9);
    at_anomaly(&T, "mwa", "pivot_stuck", false, NULL);
    at_run(&T, 300.0);
    assert_near(at_get(&T, "MWA.MWA1_PIVOT"), 0.0, 1e-9);
    /* Friction increase: the drive needs more current for the same speed. */
    double i0 = at_get(&T, "MWA.MWA1_CURRENT");
    double fr[2] = {1, 5.0};
    at_anomaly(&T, "mwa", "friction_increase", true, fr);
    at_run(&T, 120.0);
    double i1 = at_get(&T, "MWA.MWA1_CURRENT");
    printf("wheel current %.3f A -> %.3f A with friction x5\n", i0, i1);
    /* friction at 5000 rpm is 0.0135 N m; x5 needs 0.054 N m more, /k_t = 2.2 A (+-0.3 A for
     * the pitch loop's demand noise) */
    assert_near(i1 - i0, 4.0 * 0.0135 / 0.025, 0.3);
    at_anomaly(&T, "mwa", "friction_increase", false, NULL);
    /* Wheel failure: no current, the wheel runs down on its friction. */
    at_anomaly(&T, "mwa", "wheel_failure", true, w1);
    double s0 = at_get(&T, "FDM.MWA1_SPEED");
    at_run(&T, 100.0);
    double s1 = at_get(&T, "FDM.MWA1_SPEED");
    assert_true(at_get(&T, "MWA.MWA1_CURRENT") == 0.0);
    /* run-down: dw/dt = -(f_v w + T_c)/J_s = -0.0135/0.0955 rad/s^2 = -1.35 rpm/s at 5000 rpm
     * (the body's pitch reaction takes < 1 % of it) */
    printf("failed wheel: %.1f -> %.1f rpm in 100 s\n", s0, s1);
    assert_near((s1 - s0) / 100.0, -0.0135 / 0.0955 / AOCS_RPM_T, 0.03);
    at_anomaly(&T, "mwa", "wheel_failure", false, NULL);
}

static void test_ryt_polarity_stuck(void **s)
{
    (void)s;
    double pol[1] = {1};
    at_anomaly(&T, "ryt", "polarity_stuck", true, pol);
    /* ground polarity -1: the stuck relay gives +1, and the dipole is along +dipole_axis */
    assert_int_equal(at_cmd(&T, "ryt", "mode", 1), 0);
    assert_int_equal(at_cmd(&T, "ryt", "polarity", -1), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "RYT.POLARITY") == 1.0);
    assert_near(at_get(&T, "RYT.DIPOLE_B_Z"), 100.0 * 0.95 / sqrt(0.31 * 0.31 + 0.95 * 0.95), 1e-9);
    at_anomaly(&T, "ryt", "polarity_stuck", false, NULL);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "RYT.POLARITY") == -1.0);
    assert_int_equal(at_cmd(&T, "ryt", "polarity", 0), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "RYT.POLARITY") == 0.0);
    assert_int_equal(at_cmd(&T, "ryt", "mode", 0), 0);
}

/* Switch-on defaults (paper: update interval 256 s when the ACE is first switched on). */
static void test_ace_defaults_and_interval(void **s)
{
    (void)s;
    assert_true(at_get(&T, "ACE.UPD_INTERVAL") == 256.0);
    assert_true(at_get(&T, "ACE.MODE") == 0.0);
    assert_int_equal(at_cmd(&T, "ace", "interval", 64), 0);
    assert_int_not_equal(at_cmd(&T, "ace", "interval", 100), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "ACE.UPD_INTERVAL") == 64.0);
    assert_int_equal(at_cmd(&T, "ace", "power", 0), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "ACE.ON") == 0.0);
    assert_int_equal(at_cmd(&T, "ace", "power", 1), 0);
    at_run(&T, 0.5);
    assert_true(at_get(&T, "ACE.UPD_INTERVAL") == 256.0);
    /* demand restarts at the measured speed: no kick to the wheel (1 rpm: two 250 ms PI steps on
     * a 0.01 deg pitch move it by ~0.1 rpm; the wheel tracks its demand within ~0.2 rpm) */
    assert_near(at_get(&T, "ACE.WHEEL_DEMAND"), at_get(&T, "FDM.MWA1_SPEED"), 1.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_esa_noise_bias_loss),
        cmocka_unit_test(test_rma_drift_step),
        cmocka_unit_test(test_eleven_second_timer),
        cmocka_unit_test(test_eht_enable),
        cmocka_unit_test(test_rea_valve_anomalies),
        cmocka_unit_test(test_wheel_anomalies),
        cmocka_unit_test(test_ryt_polarity_stuck),
        cmocka_unit_test(test_ace_defaults_and_interval),
    };
    return cmocka_run_group_tests(tests, setup_core, free_core);
}

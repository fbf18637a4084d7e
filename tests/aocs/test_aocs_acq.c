/* Earth acquisition, pitch capture and the automatic handover to normal mode on the whole
 * simulator core (tests/aocs/acq_geo.yaml: deployed, MWA1 at 5000 rpm along the orbit normal,
 * the body scanning in pitch 0.05 deg/s faster than the orbit, 10 deg from nadir). The ACE holds
 * the wheel until the ESA sees the Earth, captures pitch with the wheel and hands over by itself.
 * Physics: the capture moves the body's scan momentum into the wheel, J dOmega = I_pitch s (the
 * total angular momentum about pitch conserved), against the inertia from the data. Then a lost
 * Earth (ESA loss_of_earth) during the search: the failure reported after acq_timeout_s, the
 * search kept up, the acquisition made once the Earth is back. */
#include "aocs_core.h"

#define J_WHEEL 0.0955 /* fdm.wheels[0].spin_inertia_kgm2 */

/* Runs until ACE.MODE is mode or max_s passes; returns the time it took (-1: never). */
static double run_until_mode(struct aocs_t *t, double mode, double max_s)
{
    for (int i = 0; i < (int)(max_s / 0.25); i++) {
        if (at_get(t, "ACE.MODE") == mode)
            return i * 0.25;
        at_run(t, 0.25);
    }
    return -1.0;
}

static double mean_wheel(struct aocs_t *t, double seconds)
{
    double sum = 0.0;
    int n = (int)(seconds / 0.25);
    for (int i = 0; i < n; i++) {
        at_run(t, 0.25);
        sum += at_get(t, "FDM.MWA1_SPEED");
    }
    return sum / n;
}

static void test_acquisition_and_handover(void **s)
{
    (void)s;
    struct aocs_t t;
    at_build_scenario(&t, ARTSS_AOCS_TEST_DIR "/acq_geo.yaml");
    at_run(&t, 1.0);
    assert_near(at_get(&t, "ACE.MODE"), 0.0, 0.0);
    assert_int_equal(at_cmd(&t, "ace", "mode", 3), 0);
    assert_int_not_equal(at_cmd(&t, "ace", "mode", 4), 0); /* the ACE's own step */
    at_run(&t, 0.25);
    assert_near(at_get(&t, "ACE.ACQ_STATE"), 1.0, 0.0);
    double w0 = mean_wheel(&t, 20.0), wy0 = at_get(&t, "FDM.W_B_Y");
    double t_acq = run_until_mode(&t, 4.0, 3600.0);
    assert_true(t_acq > 0.0);
    assert_near(at_get(&t, "ACE.ACQ_STATE"), 2.0, 0.0);
    double pitch_acq = at_get(&t, "ESA.PITCH");
    /* The wheel was held while searching. */
    assert_near(at_get(&t, "FDM.MWA1_SPEED"), w0, 0.5);
    double t_cap = run_until_mode(&t, 0.0, 3600.0);
    assert_true(t_cap > 0.0);
    assert_near(at_get(&t, "ACE.ACQ_STATE"), 3.0, 0.0);
    at_run(&t, 240.0);
    double w1 = mean_wheel(&t, 60.0), wy1 = at_get(&t, "FDM.W_B_Y");
    double window = 20.0 + t_acq + t_cap + 300.0;
    /* Pitch inertia of the deployed set with its hydrazine (670 kg at 0.25 kg m^2/kg) and the
     * two wheels at their offsets (x 0.30 m, z 0.10 m; transverse inertia 0.052 kg m^2). */
    double iy = 122.5 + 0.25 * 670.0 + 2.0 * (7.5 * (0.09 + 0.01) + 0.052);
    double scan = 0.05 * M_PI / 180.0;
    double dw_theory = iy * scan / J_WHEEL / AOCS_RPM_T;
    printf("Earth acquired %.0f s after the command at pitch %.2f deg; handover %.0f s later; "
           "wheel %.2f -> %.2f rpm (%.2f, theory %.2f from I %.1f kg m^2); body pitch rate "
           "%.5f -> %.5f deg/s; pitch %.4f deg, roll %.4f deg\n",
           t_acq, pitch_acq, t_cap, w0, w1, w1 - w0, dw_theory, iy, wy0, wy1,
           at_get(&t, "FDM.PITCH"), at_get(&t, "FDM.ROLL"));
    /* Acquired as the pitch came into the ESA's 2.5 deg range: within the 2 s of confirmation
     * and a 250 ms step of it at 0.05 deg/s (plus the ESA noise, 0.015 deg). */
    assert_true(pitch_acq <= 2.5 && pitch_acq > 2.5 - 0.05 * 2.25 - 0.05);
    /* Body now at the orbit rate (nadir pointing), within the ESA-noise jitter. */
    assert_near(wy1, -7.2921e-5 * 180.0 / M_PI, 2e-4);
    assert_true(fabs(at_get(&t, "FDM.PITCH")) < 0.1);
    /* The scan momentum went into the wheel. Tolerance: the solar radiation pressure's torque
     * about the centre-of-pressure offset, at most |cop| P Cr A = 0.071 m x 4.56e-6 Pa x 1.3 x
     * 28 m^2 = 1.2e-5 N m (fdm.srp), over the window from the first wheel mean to the last, in
     * wheel rpm, and 0.1 rpm for the speed loop's hold of its demand and the ESA noise the wheel
     * still answers. */
    double srp_nm = sqrt(0.03 * 0.03 + 0.02 * 0.02 + 0.06 * 0.06) * 4.56e-6 * 1.3 * 28.0;
    double tol = srp_nm * window / J_WHEEL / AOCS_RPM_T + 0.1;
    printf("tolerance %.2f rpm (%.0f s window)\n", tol, window);
    assert_near(w1 - w0, dw_theory, tol);
    at_free(&t);
}

/* The Earth lost (loss_of_earth): no acquisition, the failure reported after acq_timeout_s
 * (3 h), the search kept up and the wheel held; the anomaly cleared, the Earth comes round and the
 * ACE hands over. */
static void test_acquisition_failure_and_recovery(void **s)
{
    (void)s;
    struct aocs_t t;
    at_build_scenario(&t, ARTSS_AOCS_TEST_DIR "/acq_geo.yaml");
    at_anomaly(&t, "esa", "loss_of_earth", true, NULL);
    assert_int_equal(at_cmd(&t, "ace", "mode", 3), 0);
    at_run(&t, 1.0);
    double w0 = at_get(&t, "FDM.MWA1_SPEED");
    double t_fail = -1.0;
    for (int i = 0; i < 4 * 3600 * 4 && t_fail < 0.0; i++) {
        at_run(&t, 0.25);
        if (at_get(&t, "ACE.ACQ_STATE") == 4.0)
            t_fail = at_get(&t, "ACE.ACQ_TIME");
        assert_near(at_get(&t, "ACE.MODE"), 3.0, 0.0);
    }
    printf("acquisition failure reported at %.1f s\n", t_fail);
    assert_near(t_fail, 10800.0, 0.25);
    assert_near(at_get(&t, "FDM.MWA1_SPEED"), w0, 0.5);
    at_anomaly(&t, "esa", "loss_of_earth", false, NULL);
    /* The scan goes on: the Earth is back within one turn relative to the orbit (7200 s). */
    assert_true(run_until_mode(&t, 0.0, 7200.0 + 600.0) > 0.0);
    assert_near(at_get(&t, "ACE.ACQ_STATE"), 3.0, 0.0);
    at_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_acquisition_and_handover),
        cmocka_unit_test(test_acquisition_failure_and_recovery),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

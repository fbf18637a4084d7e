/* Nutation on station, closed loop on the whole simulator core (tests/aocs/nut_geo.yaml: the
 * default on-station state with 0.005 deg/s of roll rate added, about 0.14 deg of nutation).
 * The roll/yaw torquer's filtered-roll loop alone pumps the nutation (it grew from 0.006 to
 * 0.78 deg of roll in four days on station before the ACE's nutation term); with the term the
 * nutation must die out. Checks against the physics: the nutation period seen in the body rates
 * against the ACE's `nutation_period_s` (its band-pass is centred there) and the momentum-bias
 * theory; the nutation down to a tenth within a day, but no faster than the torquer's capacity
 * |M| |B| can take the transverse momentum out; and 6 h later still gone, with the roll back
 * within its soft limits. */
#include "aocs_core.h"

#define AOCS_DEG_T (M_PI / 180.0)

/* Half the peak-to-peak body roll rate over the next WINDOW seconds, sampled every second. */
static double nutation_dps(struct aocs_t *t, int window, double *bmax_nt)
{
    struct at_range r;
    ar_reset(&r);
    for (int i = 0; i < window; i++) {
        at_run(t, 1.0);
        ar_add(&r, at_get(t, "FDM.W_B_X"));
        double b[3] = {at_get(t, "FDM.MAG_B_X"), at_get(t, "FDM.MAG_B_Y"),
                       at_get(t, "FDM.MAG_B_Z")};
        *bmax_nt = fmax(*bmax_nt, v3_norm(b));
    }
    return 0.5 * (r.hi - r.lo);
}

static void test_nutation_damped(void **s)
{
    (void)s;
    struct aocs_t t;
    at_build_scenario(&t, ARTSS_AOCS_TEST_DIR "/nut_geo.yaml");
    /* The period: mean spacing of the upward zero crossings of the roll rate over 30 min. */
    double prev = at_get(&t, "FDM.W_B_X"), first = -1.0, last = -1.0;
    int crossings = 0;
    for (int i = 1; i <= 180000; i++) { /* 10 ms samples */
        at_run(&t, 0.01);
        double w = at_get(&t, "FDM.W_B_X");
        if (prev < 0.0 && w >= 0.0) {
            double tc = (i - 1 + prev / (prev - w)) * 0.01;
            if (first < 0.0)
                first = tc;
            last = tc;
            crossings++;
        }
        prev = w;
    }
    assert_true(crossings >= 8);
    double period = (last - first) / (crossings - 1);
    /* Momentum-bias theory: 2 pi sqrt(Ix Iz) / h, with the on-station inertias and both wheels
     * at their offsets (mass 7.5 kg, transverse inertia 0.052 kg m^2) and MWA1's 50.0 N m s at
     * 5000 rpm: 174.73 s, the value the ACE's `nutation_period_s` holds. 1 %: the products of
     * inertia (6e-5, test_fdm_attitude), and zero crossings of a nutation that decays and rides
     * on the slow roll/yaw motion, timed to 10 ms over nine periods. */
    double ix = 1450.0 + 2.0 * (7.5 * (0.25 * 0.25 + 0.10 * 0.10) + 0.052);
    double iz = 1330.0 + 2.0 * (7.5 * (0.30 * 0.30 + 0.25 * 0.25) + 0.052);
    double theory = 2.0 * M_PI * sqrt(ix * iz) / (0.0955 * 5000.0 * AOCS_RPM_T);
    printf("nutation period %.2f s over %d periods, theory %.2f s\n", period, crossings - 1,
           theory);
    assert_near(period, theory, 0.01 * theory);

    double bmax = 0.0, a0 = nutation_dps(&t, 1200, &bmax), a = a0, t_tenth = -1.0;
    printf("nutation after 30 min: %.5f deg/s of roll rate\n", a0);
    assert_true(a0 > 0.003);
    for (int k = 1; k <= 72 && t_tenth < 0.0; k++) { /* 20 min windows, to 24 h */
        a = nutation_dps(&t, 1200, &bmax);
        if (a < 0.1 * a0)
            t_tenth = k * 1200.0;
    }
    printf("down to %.5f deg/s after %.0f s; |B| up to %.1f nT\n", a, t_tenth, bmax);
    assert_true(t_tenth > 0.0);
    /* The transverse momentum Ix w (x, the roll axis, the larger transverse inertia) cannot fall
     * faster than the torquer's largest torque, 100 A m^2 x |B|, takes it out: a faster decay would
     * not be the torquer's doing. */
    double ht0 = ix * a0 * AOCS_DEG_T;
    double t_min = 0.9 * ht0 / (100.0 * bmax * 1e-9);
    printf("transverse momentum %.4f N m s: at least %.0f s at the torquer's capacity\n", ht0,
           t_min / 0.9);
    assert_true(t_tenth >= t_min);
    /* Settled: 6 h later the nutation stays out and the roll is held within its soft limits. */
    at_run(&t, 21600.0);
    struct at_range roll;
    ar_reset(&roll);
    double late = nutation_dps(&t, 1200, &bmax);
    for (int i = 0; i < 3600; i++) {
        at_run(&t, 1.0);
        ar_add(&roll, at_get(&t, "FDM.ROLL"));
    }
    printf("6 h later: nutation %.6f deg/s, roll %.4f .. %.4f deg\n", late, roll.lo, roll.hi);
    assert_true(late < 0.1 * a0);
    assert_true(ar_abs(&roll) < 0.1);
    at_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_nutation_damped)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}

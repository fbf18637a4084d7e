/* Orbit integrator accuracy: two-body RK4 against the analytic Kepler orbit, the step-halving
 * test of the full force model over 7 days at GEO, and the accuracy cost of caching
 * ephemerides and precession-nutation. */
#include "testutil.h"

#include "orbit_util.h"

static struct fdm_harness *load(const char *epoch)
{
    struct fdm_harness *h = malloc(sizeof(*h));
    assert_non_null(h);
    assert_int_equal(fdm_h_load(h, epoch), 0);
    return h;
}

static double dist(const double a[3], const double b[3])
{
    double d[3];
    v3_sub(a, b, d);
    return v3_norm(d);
}

static void test_two_body_vs_kepler(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-15T00:00:00Z");
    struct fdm_force_model fm;
    struct fdm_orbit_caches c;
    struct fdm_orbit_load ld;
    ou_model(h, 0, 0, false, false, false, false, &fm);
    ou_caches(h, 3600, &c);
    ou_load(h, &ld);
    double gm = h->params->grav.gm_m3s2;
    /* An eccentric orbit exercises the variable step too (a GTO-like 0.73 would take longer). */
    struct fdm_kepler k0 = {30000e3, 0.3, 0.4, 1.0, 2.0, 0.5};
    double x[6], ref[6], t = 0;
    fdm_kep2rv(gm, &k0, x);
    double tend = 7 * 86400.0;
    fdm_orbit_propagate(&fm, &c, &ld, &t, x, tend, 60.0);
    /* Advance the mean anomaly analytically. */
    double e = k0.ecc, n = sqrt(gm / pow(k0.sma_m, 3));
    double E0 = 2 * atan(sqrt((1 - e) / (1 + e)) * tan(k0.ta_rad / 2));
    double M = E0 - e * sin(E0) + n * tend, E = M;
    for (int i = 0; i < 50; i++)
        E -= (E - e * sin(E) - M) / (1 - e * cos(E));
    struct fdm_kepler k1 = k0;
    k1.ta_rad = 2 * atan(sqrt((1 + e) / (1 - e)) * tan(E / 2));
    fdm_kep2rv(gm, &k1, ref);
    double err = dist(x, ref);
    printf("two-body e=0.3, 7 days, 60 s base step: position error %.3g m\n", err);
    /* The step is 60 s scaled with the angular rate, i.e. 0.0044 rad of arc per step: RK4's
     * local error (0.0044)^5/120 ~ 1.4e-14 of r per step, ~2e4 steps: ~1e-2 m at 3e7 m, with
     * perigee steps weighing more (measured 0.042 m). */
    assert_true(err < 0.05);
    fdm_h_free(h);
    free(h);
}

static void run_geo(struct fdm_harness *h, double step, double interval, double x[6])
{
    struct fdm_force_model fm;
    struct fdm_orbit_caches c;
    struct fdm_orbit_load ld;
    ou_model(h, 8, 8, true, true, true, true, &fm);
    ou_caches(h, interval, &c);
    ou_load(h, &ld);
    ou_geo_state(h, 116.0, x);
    double t = 0;
    fdm_orbit_propagate(&fm, &c, &ld, &t, x, 7 * 86400.0, step);
}

static void test_step_halving_7day(void **state)
{
    (void)state;
    /* Mid-March: the eclipse season, so the shadow transitions are inside the test. */
    struct fdm_harness *h = load("2027-03-15T00:00:00Z");
    double x60[6], x30[6], x15[6];
    run_geo(h, 60.0, 3600.0, x60);
    run_geo(h, 30.0, 3600.0, x30);
    run_geo(h, 15.0, 3600.0, x15);
    double d1 = dist(x60, x30), d2 = dist(x30, x15);
    printf("GEO 7 days, 8x8+Sun+Moon+SRP+shadow: |r60-r30| = %.3g m, |r30-r15| = %.3g m\n", d1, d2);
    /* The requirement: halving the step changes the 7-day position by < 1 m. */
    assert_true(d1 < 1.0);
    assert_true(d2 < d1); /* and the difference shrinks with the step: converging */
    fdm_h_free(h);
    free(h);
}

static void test_cache_cost_7day(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-15T00:00:00Z");
    double xc[6], xd[6];
    run_geo(h, 60.0, 3600.0, xc);
    run_geo(h, 60.0, 0.0, xd); /* ERFA at every force evaluation */
    double d = dist(xc, xd);
    printf("GEO 7 days: 1 h ephemeris/precession-nutation cache vs none: %.3g m\n", d);
    /* Hermite interpolation of the Moon over 1 h errs by ~ (w h)^4/384 r_moon = 1 cm, the Sun
     * by less; linear interpolation of the nutation matrix by < 1e-11 rad. Their effect on the
     * orbit is far below the 1 m integrator budget; 0.1 m is a strict bound. */
    assert_true(d < 0.1);
    fdm_h_free(h);
    free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_body_vs_kepler),
        cmocka_unit_test(test_step_halving_7day),
        cmocka_unit_test(test_cache_cost_7day),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

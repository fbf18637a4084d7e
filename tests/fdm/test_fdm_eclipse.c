/* Eclipse seasons of a geostationary satellite in spring 2027 against published values, with the
 * simulator's orbit (8x8, Sun, Moon, SRP) and conical shadow. Also the shadow function itself
 * against hand geometry. */
#include "testutil.h"

#include <erfa.h>

#include "orbit_util.h"

#define DEG (M_PI / 180.0)

static void test_shadow_geometry(void **state)
{
    (void)state;
    double s[3] = {FDM_AU_M, 0, 0};
    double r_day[3] = {42164e3, 0, 0}, r_mid[3] = {-42164e3, 0, 0};
    assert_near(fdm_shadow(r_day, s), 1.0, 0.0);
    assert_near(fdm_shadow(r_mid, s), 0.0, 0.0); /* anti-solar point at GEO: deep umbra */
    /* Penumbra boundaries at GEO: angles from the anti-solar direction where the Earth's disc
     * (apparent radius b) and the Sun's (a) touch: c = b + a (exit) and c = b - a (umbra). */
    double rn = 42164e3, d = FDM_AU_M + rn;
    double b = asin(FDM_R_EARTH_M / rn), a = asin(FDM_R_SUN_M / d);
    double c_out = b + a + 1e-6, c_in = b - a - 1e-6, c_mid = b;
    double r1[3] = {-rn * cos(c_out), rn * sin(c_out), 0};
    double r2[3] = {-rn * cos(c_in), rn * sin(c_in), 0};
    double r3[3] = {-rn * cos(c_mid), rn * sin(c_mid), 0};
    assert_near(fdm_shadow(r1, s), 1.0, 1e-3);
    assert_near(fdm_shadow(r2, s), 0.0, 1e-3);
    /* With the Earth's limb through the Sun's centre, half the disc is hidden (the limb is
     * almost straight across the small solar disc: to 1%). */
    assert_near(fdm_shadow(r3, s), 0.5, 0.01);
}

struct season {
    int first_day, last_day;
    double longest_min, umbra_min, longest_at_day;
};

/* Eclipses of a GEO satellite at 116 E over 70 days from `epoch`, sampled every 10 s. */
static void season(const char *epoch, struct season *out)
{
    struct fdm_harness *h = malloc(sizeof(*h));
    assert_int_equal(fdm_h_load(h, epoch), 0);
    struct fdm_force_model fm;
    struct fdm_orbit_caches c;
    struct fdm_orbit_load ld;
    ou_model(h, 8, 8, true, true, true, true, &fm);
    ou_caches(h, 3600, &c);
    ou_load(h, &ld);
    double x[6], a0[3], a1[3];
    ou_geo_state(h, 116.0, x);
    fdm_orbit_accel(&fm, &c, &ld, 0, x, a0, NULL);
    const double step = 60.0, days = 70.0;
    int first_day = -1, last_day = -1, in_ecl = 0;
    double ecl_start = 0, longest = 0, longest_umbra = 0, longest_at = 0, umbra_start = 0;
    int in_umbra = 0;
    for (double t = 0; t < days * 86400.0; t += step) {
        double xa[6];
        memcpy(xa, x, sizeof(xa));
        fdm_orbit_rk4(&fm, &c, &ld, t, step, x, a0, a1);
        for (int k = 1; k <= 6; k++) { /* 10 s sampling by cubic Hermite in position */
            double tau = k / 6.0, t2 = tau * tau, t3 = t2 * tau, r[3], sun[3];
            for (int i = 0; i < 3; i++)
                r[i] = (2 * t3 - 3 * t2 + 1) * xa[i] + (t3 - 2 * t2 + tau) * step * xa[3 + i] +
                       (-2 * t3 + 3 * t2) * x[i] + (t3 - t2) * step * x[3 + i];
            double ts = t + tau * step;
            fdm_ephem_eval(&c.ephem, &c.time, ts, sun, NULL);
            double nu = fdm_shadow(r, sun);
            if (nu < 1.0 && !in_ecl) {
                in_ecl = 1;
                ecl_start = ts;
            } else if (nu >= 1.0 && in_ecl) {
                in_ecl = 0;
                int day = (int)(ecl_start / 86400.0);
                if (first_day < 0)
                    first_day = day;
                last_day = day;
                if (ts - ecl_start > longest) {
                    longest = ts - ecl_start;
                    longest_at = ecl_start;
                }
            }
            if (nu <= 0.0 && !in_umbra) {
                in_umbra = 1;
                umbra_start = ts;
            } else if (nu > 0.0 && in_umbra) {
                in_umbra = 0;
                if (ts - umbra_start > longest_umbra)
                    longest_umbra = ts - umbra_start;
            }
        }
        memcpy(a0, a1, sizeof(a0));
    }
    out->first_day = first_day;
    out->last_day = last_day;
    out->longest_min = longest / 60;
    out->umbra_min = longest_umbra / 60;
    out->longest_at_day = longest_at / 86400;
    fdm_h_free(h);
    free(h);
}

static void test_spring_2027_season(void **state)
{
    (void)state;
    struct season s;
    season("2027-02-15T00:00:00Z", &s);
    int first_day = s.first_day, last_day = s.last_day;
    double longest = s.longest_min * 60, longest_umbra = s.umbra_min * 60,
           longest_at = s.longest_at_day * 86400;
    /* Day 0 is 15 February 2027. */
    printf("spring 2027 at 116 E: first eclipse on day %d (Feb 15 + %d), last on day %d, longest "
           "%.1f min (umbra %.1f min) on day %.1f\n",
           first_day, first_day, last_day, longest / 60, longest_umbra / 60, longest_at / 86400);
    /* Published (e.g. Soop, Handbook of Geostationary Orbits; Wertz, SMAD): seasons from about
     * 26 Feb to 13 Apr (Sun declination within the 8.7 + 0.27 deg penumbral half-angle),
     * longest eclipse about 72 min near the equinox (20 Mar 2027), umbra about 67-70 min.
     * Tolerances of +-2 days and +-1 min cover the published rounding. */
    assert_true(first_day >= 26 - 15 - 2 && first_day <= 26 - 15 + 2); /* 24-28 Feb */
    assert_true(last_day >= 28 + 31 + 13 - 15 - 2 &&
                last_day <= 28 + 31 + 13 - 15 + 2); /* 11-15 Apr */
    assert_near(longest / 60, 72.0, 1.0);
    assert_true(longest_umbra / 60 > 66.0 && longest_umbra / 60 < 70.0);
    assert_near(longest_at / 86400, 28 + 20 - 15, 3.0); /* 20 Mar +-3 days */
}

static void test_autumn_2027_season(void **state)
{
    (void)state;
    struct season s;
    season("2027-08-20T00:00:00Z", &s);
    printf("autumn 2027 at 116 E: first eclipse on day %d (Aug 20 + %d), last on day %d, longest "
           "%.1f min (umbra %.1f min) on day %.1f\n",
           s.first_day, s.first_day, s.last_day, s.longest_min, s.umbra_min, s.longest_at_day);
    /* Published: about 31 Aug to 16 Oct, longest ~72 min near the equinox (23 Sep 2027);
     * +-2 days and +-1 min as for spring. */
    assert_true(s.first_day >= 11 - 2 && s.first_day <= 11 + 2);                   /* 31 Aug */
    assert_true(s.last_day >= 11 + 30 + 16 - 2 && s.last_day <= 11 + 30 + 16 + 2); /* 16 Oct */
    assert_near(s.longest_min, 72.0, 1.0);
    assert_true(s.umbra_min > 66.0 && s.umbra_min < 70.0);
    assert_near(s.longest_at_day, 11 + 23, 3.0); /* 23 Sep +-3 days */
}

static void test_srp_force_models(void **state)
{
    (void)state;
    double u[3] = {0, 0.6, 0.8}, f[3];
    /* Cannonball at 1 au: |F| = P Cr A, away from the Sun. */
    struct fdm_srp_surface cb = {FDM_SRP_CANNONBALL, 28.0, 1.3, 0, 0, {0, 0, 0}};
    fdm_srp_force(&cb, u, FDM_AU_M, u, f);
    for (int i = 0; i < 3; i++)
        assert_near(f[i], -FDM_P_SUN_1AU * 1.3 * 28.0 * u[i], 1e-18);
    /* Flat plate facing the Sun: F = -P A (1 + rho_s + 2 rho_d / 3) u; edge-on: no force; the
     * back face pushes the same way as the front. At 2 au: a quarter. */
    struct fdm_srp_surface fp = {FDM_SRP_FLAT_PLATE, 10.0, 0, 0.3, 0.2, {0, 0, 0}};
    fdm_srp_force(&fp, u, FDM_AU_M, u, f);
    for (int i = 0; i < 3; i++)
        assert_near(f[i], -FDM_P_SUN_1AU * 10.0 * (1 + 0.3 + 0.4 / 3) * u[i], 1e-18);
    double edge[3] = {0, 0.8, -0.6}, back[3] = {0, -0.6, -0.8}, fb[3];
    fdm_srp_force(&fp, u, FDM_AU_M, edge, f);
    assert_near(v3_norm(f), 0.0, 1e-20);
    fdm_srp_force(&fp, u, 2 * FDM_AU_M, back, fb);
    for (int i = 0; i < 3; i++)
        assert_near(fb[i], -0.25 * FDM_P_SUN_1AU * 10.0 * (1 + 0.3 + 0.4 / 3) * u[i], 1e-18);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shadow_geometry),
        cmocka_unit_test(test_spring_2027_season),
        cmocka_unit_test(test_autumn_2027_season),
        cmocka_unit_test(test_srp_force_models),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* Long-term geostationary orbit evolution against published theory (orbit propagator alone, at
 * its 60 s step): luni-solar inclination drift, J22 longitude drift and the stable points, and the
 * solar-radiation-pressure eccentricity circle. */
#include "testutil.h"

#include "orbit_util.h"

#define DEG (M_PI / 180.0)

static struct fdm_harness *load(const char *epoch)
{
    struct fdm_harness *h = malloc(sizeof(*h));
    assert_non_null(h);
    assert_int_equal(fdm_h_load(h, epoch), 0);
    return h;
}

/* Unit orbit normal in TOD. */
static void normal_tod(struct fdm_orbit_caches *c, double t, const double x[6], double hn[3])
{
    double xt[6];
    ou_tod(c, t, x, xt);
    v3_cross(xt, xt + 3, hn);
    v3_unit(hn, hn);
}

static void test_inclination_drift(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-21T00:00:00Z");
    struct fdm_force_model fm;
    struct fdm_orbit_caches c, ce;
    struct fdm_orbit_load ld;
    ou_model(h, 8, 8, true, true, false, false, &fm);
    ou_caches(h, 3600, &c);
    ou_caches(h, 3600, &ce);
    ou_load(h, &ld);
    double x[6], t = 0;
    ou_geo_state(h, 116.0, x);
    double gm = h->params->grav.gm_m3s2, re = h->params->grav.r_m;
    double j2 = -sqrt(5.0) * h->params->grav.cbar20;

    /* Theory: orbit-averaged (over the satellite's day) quadrupole torque of each third body,
     * dh/dt = 3 GM_b / (2 n r_b^3) (h.b)(b x h), plus the J2 nodal precession
     * dh/dt = -3/2 n J2 (R/a)^2 (z.h)(z x h), integrated with the bodies' instantaneous ERFA
     * positions in TOD (Euler steps of 600 s; the fastest term, the Moon's, varies over 13.7 d). */
    double ht[3], hs[3];
    normal_tod(&c, 0, x, ht);
    double a = v3_norm(x), n = sqrt(gm / (a * a * a));
    const double days = 365.25, dts = 600.0; /* a year: the seasonal solar term averages out */
    double avg_sim[3] = {0, 0, 0}, avg_th[3] = {0, 0, 0};
    int nav = 0;
    for (double tt = 0; tt < days * 86400.0 - 1; tt += dts) {
        double sun[3], moon[3], m[3][3], b[3], dh[3] = {0, 0, 0};
        fdm_ephem_eval(&ce.ephem, &ce.time, tt + dts / 2, sun, moon);
        fdm_earth_tod(&ce.earth, &ce.time, tt + dts / 2, m);
        const double *bodies[2] = {sun, moon};
        const double gms[2] = {FDM_GM_SUN, FDM_GM_MOON};
        for (int k = 0; k < 2; k++) {
            m3_mul_v(m, bodies[k], b);
            double rb = v3_norm(b), bu[3], bxh[3];
            v3_scale(b, 1.0 / rb, bu);
            v3_cross(bu, ht, bxh);
            v3_axpy(dh, 1.5 * gms[k] / (n * rb * rb * rb) * v3_dot(ht, bu), bxh, dh);
        }
        double z[3] = {0, 0, 1}, zxh[3];
        v3_cross(z, ht, zxh);
        v3_axpy(dh, -1.5 * n * j2 * (re / a) * (re / a) * ht[2], zxh, dh);
        v3_axpy(ht, dts, dh, ht);
        v3_unit(ht, ht);
        /* Propagate the simulator's orbit alongside. */
        fdm_orbit_propagate(&fm, &c, &ld, &t, x, tt + dts, 60.0);
        if (tt + dts > (days - 1) * 86400.0) { /* average the last day: daily terms cancel */
            normal_tod(&c, t, x, hs);
            v3_axpy(avg_sim, 1.0, hs, avg_sim);
            v3_axpy(avg_th, 1.0, ht, avg_th);
            nav++;
        }
    }
    v3_scale(avg_sim, 1.0 / nav, avg_sim);
    v3_scale(avg_th, 1.0 / nav, avg_th);
    /* Inclination vector (i cos RAAN, i sin RAAN) = (-h_y, h_x) for small i. */
    double is[2] = {-avg_sim[1], avg_sim[0]}, it[2] = {-avg_th[1], avg_th[0]};
    double ms = hypot(is[0], is[1]), mt = hypot(it[0], it[1]);
    double dirs = atan2(is[1], is[0]) / DEG, dirt = atan2(it[1], it[0]) / DEG;
    double rate = ms / DEG / (days / 365.25);
    printf("inclination after %.0f d: sim %.4f deg toward RAAN %.2f; theory %.4f deg toward "
           "%.2f; rate %.3f deg/yr\n",
           days, ms / DEG, dirs, mt / DEG, dirt, rate);
    /* The theory leaves out the hexadecapole term of the Moon, (a/r_moon)^2 = 1.2% of the lunar
     * part, and the satellite's eccentricity (1e-4): 2% of the displacement and 1 deg of
     * direction cover that with margin. */
    assert_near(ms, mt, 0.02 * mt);
    assert_near(dirs, dirt, 1.0);
    /* Published (Soop, Handbook of Geostationary Orbits): 0.75 to 0.95 deg/yr over the 18.6-yr
     * lunar node cycle, toward RAAN near 90 deg (within about +-10 deg over the cycle). */
    assert_true(rate > 0.75 && rate < 0.95);
    assert_true(dirs > 75.0 && dirs < 105.0);
    fdm_h_free(h);
    free(h);
}

/* Longitude (deg east) of the satellite at t. */
static double longitude(struct fdm_orbit_caches *c, double t, const double x[6])
{
    double m[3][3], ri[3];
    fdm_earth_itrs(&c->earth, &c->time, t, m, NULL);
    m3_mul_v(m, x, ri);
    return atan2(ri[1], ri[0]) / DEG;
}

static void test_j22_longitude_drift(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-21T00:00:00Z");
    const struct fdm_gravity *g = &h->params->grav;
    double j22 = hypot(g->c[2][2], g->s[2][2]), l22 = 0.5 * atan2(g->s[2][2], g->c[2][2]) / DEG;
    const double lons[3] = {116.0, 30.0, -60.0};
    for (int k = 0; k < 3; k++) {
        struct fdm_force_model fm;
        struct fdm_orbit_caches c;
        struct fdm_orbit_load ld;
        ou_model(h, 2, 2, false, false, false, false, &fm);
        ou_caches(h, 3600, &c);
        ou_load(h, &ld);
        double x[6], t = 0;
        ou_geo_state(h, lons[k], x);
        double a = v3_norm(x), n2 = g->gm_m3s2 / (a * a * a);
        /* Least-squares quadratic through daily longitudes over 20 days. */
        double s[5] = {0}, sy[3] = {0};
        double l0 = lons[k];
        for (int d = 0; d <= 20; d++) {
            fdm_orbit_propagate(&fm, &c, &ld, &t, x, d * 86400.0, 60.0);
            double l = longitude(&c, t, x) - l0, td = d;
            for (int p = 0; p < 5; p++)
                s[p] += pow(td, p);
            for (int p = 0; p < 3; p++)
                sy[p] += l * pow(td, p);
        }
        /* Normal equations for l = c0 + c1 t + c2 t^2 (Cramer's rule). */
        double A[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]}, {s[2], s[3], s[4]}},
               Ai[3][3] = {{0}};
        assert_true(m3_inv(A, Ai) != 0.0);
        double cc[3];
        m3_mul_v(Ai, sy, cc);
        double acc = 2 * cc[2]; /* deg/day^2 */
        /* Theory (e.g. Soop sect. 3): lambda'' = 18 n^2 J22 (R/a)^2 sin 2(lambda - lambda22),
         * evaluated at the mean longitude of the run. */
        double lm = l0 + cc[1] * 10 + cc[2] * 100;
        double th = 18 * n2 * j22 * pow(g->r_m / a, 2) * sin(2 * (lm - l22) * DEG) / DEG * 86400.0 *
                    86400.0;
        printf("J22 drift at %.0f E: %.6f deg/day^2 (theory %.6f), lambda22 = %.2f\n", l0, acc, th,
               l22);
        /* The theory is first order in J22 and ignores J2-J22 coupling (J2 (R/a)^2 ~ 2.5e-5) and
         * the radial oscillation it excites; 1% of the acceleration. */
        assert_near(acc, th, 0.01 * fabs(th));
    }
    fdm_h_free(h);
    free(h);
}

static void test_stable_points_8x8(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-21T00:00:00Z");
    const struct fdm_gravity *g = &h->params->grav;
    double a = 42164.7e3;
    /* Along-track acceleration on the geostationary ring: lambda'' = -3 a_t / a. Stable points
     * are zeros with lambda'' falling through zero as lambda increases. */
    double prev = 0, stable[4];
    int ns = 0;
    for (int i = 0; i <= 36000; i++) {
        double l = i * 0.01 * DEG;
        double r[3] = {a * cos(l), a * sin(l), 0}, acc[3];
        fdm_gravity_accel(g, 8, 8, r, acc);
        double at = -acc[0] * sin(l) + acc[1] * cos(l);
        double ldd = -3 * at / a;
        if (i > 0 && prev > 0 && ldd <= 0 && ns < 4)
            stable[ns++] = (i - 1 + prev / (prev - ldd)) * 0.01;
        prev = ldd;
    }
    assert_int_equal(ns, 2);
    printf("stable points (8x8): %.2f E, %.2f E (= %.2f W)\n", stable[0], stable[1],
           360 - stable[1]);
    /* Published: 75.1 E and 105.3 W (e.g. Soop; values vary by ~0.3 deg between gravity
     * models and authors), hence +-0.5 deg. */
    assert_near(stable[0], 75.1, 0.5);
    assert_near(360 - stable[1], 105.3, 0.5);
    fdm_h_free(h);
    free(h);
}

static void test_srp_eccentricity_circle(void **state)
{
    (void)state;
    /* May-June: no eclipses, so the SRP acts all the time as the theory assumes. */
    struct fdm_harness *h = load("2027-05-01T00:00:00Z");
    struct fdm_force_model fm;
    struct fdm_orbit_caches c, ce;
    struct fdm_orbit_load ld;
    ou_model(h, 0, 0, false, false, true, false, &fm);
    ou_caches(h, 3600, &c);
    ou_caches(h, 3600, &ce);
    ou_load(h, &ld);
    double gm = h->params->grav.gm_m3s2, a = 42164.2e3;
    double m0[3][3], xt[6], x[6], t = 0;
    fdm_earth_tod(&c.earth, &c.time, 0, m0);
    struct fdm_kepler k = {a, 0, 0, 0, 0, 0};
    fdm_kep2rv(gm, &k, xt);
    m3t_mul_v(m0, xt, x);
    m3t_mul_v(m0, xt + 3, x + 3);
    double n = sqrt(gm / (a * a * a));
    double f0 = FDM_P_SUN_1AU * h->params->surf.cr * h->params->surf.area_m2 / ld.mass_kg;
    /* Theory: de/dt = 3 f / (2 n a) (-sin alpha, cos alpha), f the in-plane SRP acceleration
     * (cos of the Sun's declination, 1/d^2 of its distance), alpha its right ascension (TOD). */
    double et[2] = {0, 0}, es[2] = {0, 0}, avg_s[2] = {0, 0}, avg_t[2] = {0, 0};
    const double days = 60.0, dts = 600.0;
    int nav = 0;
    for (double tt = 0; tt < days * 86400.0 - 1; tt += dts) {
        double sun[3], m[3][3], s[3];
        fdm_ephem_eval(&ce.ephem, &ce.time, tt + dts / 2, sun, NULL);
        fdm_earth_tod(&ce.earth, &ce.time, tt + dts / 2, m);
        m3_mul_v(m, sun, s);
        double d = v3_norm(s), alpha = atan2(s[1], s[0]), cdec = hypot(s[0], s[1]) / d;
        double f = f0 * pow(FDM_AU_M / d, 2) * cdec;
        et[0] += dts * 1.5 * f / (n * a) * -sin(alpha);
        et[1] += dts * 1.5 * f / (n * a) * cos(alpha);
        fdm_orbit_propagate(&fm, &c, &ld, &t, x, tt + dts, 60.0);
        if (tt + dts > (days - 1) * 86400.0) {
            double y[6];
            struct fdm_kepler ke;
            ou_tod(&c, t, x, y);
            fdm_rv2kep(gm, y, &ke);
            es[0] = ke.ecc * cos(ke.raan_rad + ke.aop_rad);
            es[1] = ke.ecc * sin(ke.raan_rad + ke.aop_rad);
            for (int i = 0; i < 2; i++) {
                avg_s[i] += es[i];
                avg_t[i] += et[i];
            }
            nav++;
        }
    }
    for (int i = 0; i < 2; i++) {
        avg_s[i] /= nav;
        avg_t[i] /= nav;
    }
    double ms = hypot(avg_s[0], avg_s[1]), mt = hypot(avg_t[0], avg_t[1]);
    double ang = acos((avg_s[0] * avg_t[0] + avg_s[1] * avg_t[1]) / (ms * mt)) / DEG;
    double radius = 1.5 * f0 / (n * a) / (2 * M_PI / (365.25 * 86400.0));
    printf("SRP e-vector after %.0f d: sim (%.3e, %.3e), theory (%.3e, %.3e), %.2f deg apart; "
           "circle radius for A/m = %.4f m^2/kg: %.3e\n",
           days, avg_s[0], avg_s[1], avg_t[0], avg_t[1], ang, h->params->surf.area_m2 / ld.mass_kg,
           radius);
    /* First-order theory; neglected terms are of order e (3e-4) and f/(n^2 a) (5e-7 relative
     * short-period terms, averaged over the last day): 1% and 1 deg. */
    assert_near(ms, mt, 0.01 * mt);
    assert_true(ang < 1.0);
    fdm_h_free(h);
    free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_inclination_drift),
        cmocka_unit_test(test_j22_longitude_drift),
        cmocka_unit_test(test_stable_points_8x8),
        cmocka_unit_test(test_srp_eccentricity_circle),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

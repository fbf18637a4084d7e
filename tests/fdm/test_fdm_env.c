/* Environment models against independent references: gravity against its own potential (finite
 * differences) and the closed-form J2 field; IGRF against the closed-form dipole and an
 * independently coded potential; ERFA Sun and Moon against low-precision published series and
 * the published 2027 equinox; the cached Earth orientation against ERFA's eraC2t06a; element and
 * attitude-angle round trips. */
#include "testutil.h"

#include <erfa.h>
#include <erfam.h>
#include <string.h>

#include "orbit_util.h"

#define DEG (M_PI / 180.0)

static struct fdm_harness *load(const char *epoch)
{
    struct fdm_harness *h = malloc(sizeof(*h));
    assert_non_null(h);
    assert_int_equal(fdm_h_load(h, epoch), 0);
    return h;
}

static void test_gravity(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-15T00:00:00Z");
    const struct fdm_gravity *g = &h->params->grav;
    assert_int_equal(g->nmax, 12);
    /* Central term: exactly -GM r / r^3. */
    double r[3] = {7000e3, -1200e3, 2500e3}, a[3];
    fdm_gravity_accel(g, 0, 0, r, a);
    double rn = v3_norm(r);
    for (int i = 0; i < 3; i++)
        assert_near(a[i], -g->gm_m3s2 * r[i] / (rn * rn * rn), 1e-15 * 10);
    /* J2 alone (degree 2 order 0) against the closed form. */
    double j2 = -sqrt(5.0) * g->cbar20, a0[3], a2[3];
    fdm_gravity_accel(g, 2, 0, r, a2);
    double k = 1.5 * j2 * g->gm_m3s2 * g->r_m * g->r_m / pow(rn, 5), z2 = pow(r[2] / rn, 2);
    double ref[3] = {k * r[0] * (5 * z2 - 1), k * r[1] * (5 * z2 - 1), k * r[2] * (5 * z2 - 3)};
    v3_sub(a2, a, a0);
    for (int i = 0; i < 3; i++)
        assert_near(a0[i], ref[i], 1e-12 * v3_norm(ref)); /* rounding only */
    /* Full field: acceleration = gradient of the potential (independent formulas: V_nm sums
     * versus their derivative recursions). Central differences with 10 m steps: rounding
     * ~ 1e-15 U / 2h ~ 3e-9 m/s^2, truncation h^2 U'''/6 ~ 2e-11 m/s^2, against harmonic
     * accelerations of 1e-5..1e-2 m/s^2. */
    const double pts[3][3] = {
        {6778e3, 0, 0}, {3000e3, -4000e3, 4500e3}, {-30000e3, 29000e3, 500e3}};
    for (int p = 0; p < 3; p++) {
        double x[3], an[3], ac[3], afd[3];
        memcpy(x, pts[p], sizeof(x));
        fdm_gravity_accel(g, 12, 12, x, an);
        fdm_gravity_accel(g, 0, 0, x, ac);
        for (int i = 0; i < 3; i++) {
            double xp[3], xm[3];
            memcpy(xp, x, sizeof(xp));
            memcpy(xm, x, sizeof(xm));
            double hh = 10.0;
            xp[i] += hh;
            xm[i] -= hh;
            double up = fdm_gravity_potential(g, 12, 12, xp) -
                        g->gm_m3s2 / v3_norm(xp); /* non-central part only */
            double um = fdm_gravity_potential(g, 12, 12, xm) - g->gm_m3s2 / v3_norm(xm);
            afd[i] = (up - um) / (2 * hh);
        }
        double d[3], nc[3];
        v3_sub(an, ac, nc);
        v3_sub(nc, afd, d);
        printf("gravity at %.0f km: harmonics %.3e m/s^2, gradient mismatch %.2e\n",
               v3_norm(x) / 1e3, v3_norm(nc), v3_norm(d));
        assert_true(v3_norm(d) < 5e-9);
    }
    /* A malformed file is refused with its name and line. */
    char path[] = "/tmp/fdm_bad_cofXXXXXX", err[300];
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fprintf(f, "POTFIELD 70 70  1 3.986E+14 6.378E+06 1.0\nRECOEF    2  1   -1.0E-10\n");
    fclose(f);
    struct fdm_gravity *g2 = malloc(sizeof(*g2));
    assert_int_equal(fdm_gravity_load(path, g2, err, sizeof(err)), -1);
    assert_non_null(strstr(err, ":2: missing Snm"));
    free(g2);
    remove(path);
    fdm_h_free(h);
    free(h);
}

/* Schmidt semi-normalised P_n^m(cos t) coded independently: unnormalised Ferrers functions by
 * the textbook recurrences in x = cos t (no Condon-Shortley phase), then the Schmidt factor. */
static double schmidt_p(int n, int m, double x)
{
    double s = sqrt(1 - x * x), pmm = 1.0;
    for (int i = 1; i <= m; i++)
        pmm *= (2 * i - 1) * s;
    double p = pmm;
    if (n > m) {
        double p1 = x * (2 * m + 1) * pmm, p0 = pmm;
        p = p1;
        for (int l = m + 2; l <= n; l++) {
            p = (x * (2 * l - 1) * p1 - (l + m - 1) * p0) / (l - m);
            p0 = p1;
            p1 = p;
        }
    }
    if (m > 0) {
        double f = 1;
        for (int i = n - m + 1; i <= n + m; i++)
            f *= i;
        p *= sqrt(2.0 / f);
    }
    return p;
}

static double igrf_potential(const struct fdm_igrf_epoch *e, const double r[3])
{
    double rn = v3_norm(r), ct = r[2] / rn, ph = atan2(r[1], r[0]), a = FDM_IGRF_RADIUS_M;
    double v = 0;
    for (int n = 1; n <= e->nmax; n++)
        for (int m = 0; m <= n; m++)
            v += a * pow(a / rn, n + 1) * (e->g[n][m] * cos(m * ph) + e->h[n][m] * sin(m * ph)) *
                 schmidt_p(n, m, ct);
    return v;
}

static void test_igrf(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-15T00:00:00Z");
    const struct fdm_igrf *m = &h->params->igrf;
    assert_int_equal(m->nmax, 13);
    assert_int_equal(m->nepochs, 27);
    struct fdm_igrf_epoch e;
    /* Secular variation: IGRF-14 gives g10 = -29350.0 nT at 2025.0 with SV +12.6 nT/yr. */
    assert_int_equal(fdm_igrf_at(m, 2027.5, 13, &e), 0);
    assert_near(e.g[1][0], -29350.0 + 2.5 * 12.6, 1e-9);
    assert_int_equal(fdm_igrf_at(m, 2031.0, 13, &e), -1); /* outside the model */

    /* Dipole alone: B = (a/r)^3 [3 (m.u) u - m], m = (g11, h11, g10). */
    assert_int_equal(fdm_igrf_at(m, 2027.2, 1, &e), 0);
    double r[3] = {20000e3, -15000e3, 9000e3}, b[3];
    fdm_igrf_field(&e, r, b);
    double mv[3] = {e.g[1][1], e.h[1][1], e.g[1][0]}, u[3];
    v3_unit(r, u);
    double k = pow(FDM_IGRF_RADIUS_M / v3_norm(r), 3), mu = v3_dot(mv, u);
    for (int i = 0; i < 3; i++)
        assert_near(b[i], k * (3 * mu * u[i] - mv[i]), 1e-9 * v3_norm(b));

    /* Full degree 13: B = -grad V with V from the independent Legendre functions above. */
    assert_int_equal(fdm_igrf_at(m, 2027.2, 13, &e), 0);
    const double pts[3][3] = {{6771e3, 0, 0}, {-2000e3, 3000e3, 6000e3}, {30000e3, 30000e3, 100e3}};
    for (int p = 0; p < 3; p++) {
        double x[3], bf[3], bd[3], d[3];
        memcpy(x, pts[p], sizeof(x));
        fdm_igrf_field(&e, x, bf);
        for (int i = 0; i < 3; i++) {
            double xp[3], xm[3], hh = 10.0;
            memcpy(xp, x, sizeof(xp));
            memcpy(xm, x, sizeof(xm));
            xp[i] += hh;
            xm[i] -= hh;
            bd[i] = -(igrf_potential(&e, xp) - igrf_potential(&e, xm)) / (2 * hh);
        }
        v3_sub(bf, bd, d);
        /* Truncation h^2 B''/6 ~ 1e-10 nT; rounding 1e-16 V/h ~ 1e-6 nT at the surface. */
        printf("IGRF at %.0f km: |B| %.1f nT, finite-difference mismatch %.2g nT\n",
               v3_norm(x) / 1e3, v3_norm(bf), v3_norm(d));
        assert_true(v3_norm(d) < 1e-4 * (1 + v3_norm(bf) * 1e-3));
    }
    /* At geostationary radius the field is dipole-like, ~ 30000 nT (6371/42164)^3 ~ 104 nT,
     * between about 90 and 130 nT with longitude. */
    for (int l = 0; l < 360; l += 30) {
        double x[3] = {42164e3 * cos(l * DEG), 42164e3 * sin(l * DEG), 0}, bb[3];
        fdm_igrf_field(&e, x, bb);
        assert_true(v3_norm(bb) > 90 && v3_norm(bb) < 130);
        assert_true(bb[2] > 0); /* northward (+z) at the equator */
    }
    fdm_h_free(h);
    free(h);
}

/* Separation angle [deg] of two vectors. */
static double sep(const double a[3], const double b[3])
{
    double c[3];
    v3_cross(a, b, c);
    return atan2(v3_norm(c), v3_dot(a, b)) / DEG;
}

static void test_sun_moon(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-01-01T00:00:00Z");
    struct fdm_orbit_caches c;
    ou_caches(h, 3600, &c);
    double worst_sun = 0, worst_moon = 0, worst_r = 0, worst_cache_s = 0, worst_cache_m = 0;
    for (int d = 0; d < 365; d += 7) {
        double t = d * 86400.0 + 3600 * 5.3, pv[6], pm[6], rp[3][3], s[3], mo[3];
        fdm_ephem_sun_erfa(&c.time, t, pv);
        fdm_ephem_moon_erfa(&c.time, t, pm);
        double tt1 = c.time.tt1, tt2 = c.time.tt2 + t / 86400.0;
        eraPmat06(tt1, tt2, rp); /* GCRS -> mean equator and equinox of date */
        m3_mul_v(rp, pv, s);
        m3_mul_v(rp, pm, mo);
        double n = (tt1 - ERFA_DJ00) + tt2, T = n / 36525.0;
        /* Astronomical Almanac low-precision Sun (0.01 deg 1950-2050), mean equinox of date;
         * it gives the apparent longitude, so 20.5" of aberration is added back. */
        double L = 280.460 + 0.9856474 * n, gm = (357.528 + 0.9856003 * n) * DEG;
        double lam = (L + 1.915 * sin(gm) + 0.020 * sin(2 * gm) + 20.5 / 3600) * DEG;
        double eps = (23.439 - 0.0000004 * n) * DEG;
        double R = (1.00014 - 0.01671 * cos(gm) - 0.00014 * cos(2 * gm)) * ERFA_DAU;
        double sa[3] = {R * cos(lam), R * cos(eps) * sin(lam), R * sin(eps) * sin(lam)};
        double ds = sep(s, sa);
        if (ds > worst_sun)
            worst_sun = ds;
        double dr = fabs(v3_norm(s) - R) / ERFA_DAU;
        if (dr > worst_r)
            worst_r = dr;
        /* Low-precision Moon (Montenbruck & Pfleger, Astronomy on the Personal Computer,
         * "MiniMoon": a few arcminutes), ecliptic of date. */
        double L0 = 2 * M_PI * fmod(0.606433 + 1336.855225 * T, 1.0);
        double l = 2 * M_PI * fmod(0.374897 + 1325.552410 * T, 1.0);
        double ls = 2 * M_PI * fmod(0.993133 + 99.997361 * T, 1.0);
        double D = 2 * M_PI * fmod(0.827361 + 1236.853086 * T, 1.0);
        double F = 2 * M_PI * fmod(0.259086 + 1342.227825 * T, 1.0);
        double dl = 22640 * sin(l) - 4586 * sin(l - 2 * D) + 2370 * sin(2 * D) + 769 * sin(2 * l) -
                    668 * sin(ls) - 412 * sin(2 * F) - 212 * sin(2 * l - 2 * D) -
                    206 * sin(l + ls - 2 * D) + 192 * sin(l + 2 * D) - 165 * sin(ls - 2 * D) -
                    125 * sin(D) - 110 * sin(l + ls) + 148 * sin(l - ls) - 55 * sin(2 * F - 2 * D);
        double S = F + (dl + 412 * sin(2 * F) + 541 * sin(ls)) / 206264.806;
        double hh = F - 2 * D;
        double N = -526 * sin(hh) + 44 * sin(l + hh) - 31 * sin(-l + hh) - 23 * sin(ls + hh) +
                   11 * sin(-ls + hh) - 25 * sin(-2 * l + F) + 21 * sin(-l + F);
        double lm = L0 + dl / 206264.806, bm = (18520.0 * sin(S) + N) / 206264.806;
        double rm = (385000 - 20905 * cos(l) - 3699 * cos(2 * D - l) - 2956 * cos(2 * D) -
                     570 * cos(2 * l) + 246 * cos(2 * l - 2 * D) - 205 * cos(ls - 2 * D) -
                     171 * cos(l + 2 * D) - 152 * cos(l + ls - 2 * D)) *
                    1e3;
        double ec[3] = {rm * cos(bm) * cos(lm), rm * cos(bm) * sin(lm), rm * sin(bm)};
        double ma[3] = {ec[0], cos(eps) * ec[1] - sin(eps) * ec[2],
                        sin(eps) * ec[1] + cos(eps) * ec[2]};
        double dm = sep(mo, ma);
        if (dm > worst_moon)
            worst_moon = dm;
        /* The 1 h cache against ERFA directly. */
        double sc[3], mc[3], e1[3];
        fdm_ephem_eval(&c.ephem, &c.time, t, sc, mc);
        v3_sub(sc, pv, e1);
        if (v3_norm(e1) > worst_cache_s)
            worst_cache_s = v3_norm(e1);
        v3_sub(mc, pm, e1);
        if (v3_norm(e1) > worst_cache_m)
            worst_cache_m = v3_norm(e1);
    }
    printf("2027: ERFA Sun vs Almanac formula %.4f deg (distance %.1e au); ERFA Moon vs MiniMoon "
           "%.3f deg; 1 h cache error Sun %.2f m, Moon %.3f m\n",
           worst_sun, worst_r, worst_moon, worst_cache_s, worst_cache_m);
    assert_true(worst_sun < 0.01);    /* the Almanac formula's stated accuracy */
    assert_true(worst_r < 2e-4);      /* its distance terms stop at 1.4e-4 au */
    assert_true(worst_moon < 0.1);    /* MiniMoon: a few arcminutes */
    assert_true(worst_cache_s < 10);  /* (n h)^4/384 r ~ 0.2 m for the Sun's orbit */
    assert_true(worst_cache_m < 0.1); /* (n h)^4/384 r ~ 1 cm for the Moon, + node velocity
                                         difference quotients 1e-6 m/s x 1 h / 8 */

    /* The March 2027 equinox, published as 2027-03-20 20:25 UTC (apparent Sun); the geometric
     * ERFA Sun crosses the true equator 20.5" / 0.9856 deg/day = 8.3 min earlier. */
    double lo = 78 * 86400.0, hi = 79.5 * 86400.0;
    for (int it = 0; it < 60; it++) {
        double mid = 0.5 * (lo + hi), pv[6], tod[3][3], s[3];
        fdm_ephem_sun_erfa(&c.time, mid, pv);
        fdm_earth_tod(&c.earth, &c.time, mid, tod);
        m3_mul_v(tod, pv, s);
        if (s[2] < 0)
            lo = mid;
        else
            hi = mid;
    }
    double tz = lo + 8.3 * 60;                   /* apparent */
    double minutes = (tz - 78 * 86400.0) / 60.0; /* after 2027-03-20 00:00 UTC (day 78) */
    printf("March 2027 equinox: 20 Mar %02d:%04.1f UTC\n", (int)(minutes / 60), fmod(minutes, 60));
    /* The published minute and our 8.3 min aberration estimate: +-2 min. */
    assert_near(minutes, 20 * 60 + 25, 2.0);
    fdm_h_free(h);
    free(h);
}

static void test_earth_orientation(void **state)
{
    (void)state;
    struct fdm_harness *h = load("2027-03-15T00:00:00Z");
    struct fdm_orbit_caches c;
    ou_caches(h, 3600, &c);
    double worst = 0;
    for (double t = 0; t < 86400 * 2; t += 431.7) {
        double m[3][3], ref[3][3], tt1, tt2, u1, u2;
        fdm_earth_itrs(&c.earth, &c.time, t, m, NULL);
        simtime_tt(&h->epoch, (int64_t)(t * 1e9), &tt1, &tt2);
        simtime_ut1(&h->epoch, (int64_t)(t * 1e9), &u1, &u2);
        eraC2t06a(tt1, tt2, u1, u2, 0.0, 0.0, ref);
        /* Rotation angle of m ref^T: acos((trace - 1) / 2), by the antisymmetric part. */
        double e = 0;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double s = 0;
                for (int k = 0; k < 3; k++)
                    s += m[i][k] * ref[j][k];
                if (i != j && fabs(s) > e)
                    e = fabs(s);
            }
        if (e > worst)
            worst = e;
    }
    printf("GCRS->ITRS: 1 h nodes + exact Earth rotation vs eraC2t06a: %.2g rad\n", worst);
    /* Linear interpolation of precession-nutation over 1 h: the fortnightly nutation (0.2" at
     * 13.7 d) curves by (w h)^2/8 of its amplitude = 5e-11 rad; 1e-9 rad = 4 cm at GEO. */
    assert_true(worst < 1e-9);
    fdm_h_free(h);
    free(h);
}

static void test_round_trips(void **state)
{
    (void)state;
    double gm = 3.986004415e14, x[6];
    struct fdm_kepler k = {24400e3, 0.73, 7 * DEG, 30 * DEG, 178 * DEG, 10 * DEG}, k2;
    fdm_kep2rv(gm, &k, x);
    fdm_rv2kep(gm, x, &k2);
    assert_near(k2.sma_m, k.sma_m, 1e-6);
    assert_near(k2.ecc, k.ecc, 1e-13);
    assert_near(k2.inc_rad, k.inc_rad, 1e-13);
    assert_near(k2.raan_rad, k.raan_rad, 1e-13);
    assert_near(k2.aop_rad, k.aop_rad, 1e-12);
    assert_near(k2.ta_rad, k.ta_rad, 1e-12);
    /* Roll/pitch/yaw: LO frame of a circular equatorial orbit; x along the velocity. */
    struct fdm_kepler kc = {42164e3, 0, 0, 0, 0, 0.3};
    fdm_kep2rv(gm, &kc, x);
    double lo[3][3], gb[3][3], rpy[3] = {0.01, -0.02, 0.03}, out[3];
    fdm_lo_frame(x, lo);
    double v[3];
    v3_unit(x + 3, v);
    assert_near(v3_dot(lo[0], v), 1.0, 1e-12);
    fdm_rpy_to_dcm(rpy, M3C(lo), gb);
    fdm_rpy(M3C(gb), M3C(lo), out);
    for (int i = 0; i < 3; i++)
        assert_near(out[i], rpy[i], 1e-14);
    /* A pure roll turns the body about x: body z (nadir at zero) tilts toward +y by roll. */
    double roll[3] = {0.1, 0, 0};
    fdm_rpy_to_dcm(roll, M3C(lo), gb);
    double nadir[3], nb[3];
    v3_unit(x, nadir);
    v3_scale(nadir, -1, nadir);
    m3_mul_v(gb, nadir, nb);
    assert_near(nb[2], cos(0.1), 1e-12);
    assert_near(nb[1], sin(0.1), 1e-12);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_gravity),     cmocka_unit_test(test_igrf),
        cmocka_unit_test(test_sun_moon),    cmocka_unit_test(test_earth_orientation),
        cmocka_unit_test(test_round_trips),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

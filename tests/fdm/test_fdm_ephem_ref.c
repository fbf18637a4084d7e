/* The FDM's Sun and Moon, as the model uses them (ERFA's eraEpv00 and eraMoon98 behind a one-hour
 * cache with Hermite interpolation), against an independent implementation: libnova's VSOP87
 * (Earth) and ELP 2000-82B (Moon) series, compared in the J2000 ecliptic frame both libraries can
 * express. Tolerances are ERFA's own documented accuracy, which the independent theories exceed. */
#include "testutil.h"

#include <erfa.h>
#include <erfam.h>
#include <libnova/earth.h>
#include <libnova/lunar.h>

#include "kernel/simtime.h"
#include "models/fdm/fdm_earth.h"
#include "models/fdm/fdm_ephem.h"

#define ARCSEC (M_PI / 180.0 / 3600.0)

/* ICRS/GCRS -> mean ecliptic and equinox of J2000 (IAU 2006), the frame of both series. */
static void to_ecliptic_j2000(double v[3], double e[3])
{
    double rm[3][3];
    eraEcm06(ERFA_DJ00, 0.0, rm);
    eraRxp(rm, v, e);
}

/* Direction difference [arcsec] and position difference [km] of two vectors in metres. */
static void compare(double a[3], double b[3], double *ang, double *km)
{
    double d[3];
    eraPmp(a, b, d);
    *ang = eraSepp(a, b) / ARCSEC;
    *km = eraPm(d) / 1000.0;
}

static void test_sun_and_moon_through_2027(void **st)
{
    (void)st;
    struct simtime_epoch ep;
    char err[200];
    assert_int_equal(simtime_parse_utc("2027-01-01T00:00:00Z", 0, &ep, err, sizeof(err)), 0);
    struct fdm_time ft;
    fdm_time_init(&ep, &ft);
    struct fdm_ephem_cache cache;
    fdm_ephem_cache_init(&cache, 3600.0); /* the model's interval */
    double worst[4] = {0};
    /* Every 7 days and 5 hours through the year: all phases of the Moon and all seasons. */
    for (double t_s = 0; t_s < 365.0 * 86400.0; t_s += 7.0 * 86400.0 + 5 * 3600.0) {
        double sun[3], moon[3];
        fdm_ephem_eval(&cache, &ft, t_s, sun, moon);
        double jd = ft.tt1 + ft.tt2 + t_s / 86400.0; /* libnova takes the dynamical time JD */

        /* The Earth about the Sun is the negative of the geocentric Sun. */
        double earth[3] = {-sun[0], -sun[1], -sun[2]}, ours[3], ref[3], ang, km;
        to_ecliptic_j2000(earth, ours);
        struct ln_helio_posn h;
        ln_get_earth_helio_coords(jd, &h);
        eraS2p(h.L * ERFA_DD2R, h.B * ERFA_DD2R, h.R * ERFA_DAU, ref);
        compare(ours, ref, &ang, &km);
        worst[0] = fmax(worst[0], ang);
        /* Distance, which no frame rotation changes: the two J2000 ecliptics differ by a few
         * hundredths of an arcsecond, tens of kilometres at 1 au, in direction only. */
        worst[1] = fmax(worst[1], fabs(eraPm(ours) - eraPm(ref)) / 1000.0);

        to_ecliptic_j2000(moon, ours);
        struct ln_rect_posn m;
        ln_get_lunar_geo_posn(jd, &m, 0.0); /* km, in the J2000 ecliptic already */
        double mref[3] = {m.X * 1000.0, m.Y * 1000.0, m.Z * 1000.0};
        compare(ours, mref, &ang, &km);
        worst[2] = fmax(worst[2], ang);
        worst[3] = fmax(worst[3], km);
    }
    print_message("Earth vs VSOP87: %.3f\" in direction, %.2f km in distance\n", worst[0],
                  worst[1]);
    print_message("Moon vs ELP 2000-82B: %.2f\" in direction, %.2f km in position\n", worst[2],
                  worst[3]);
    /* eraEpv00 documents a worst-case heliocentric Earth error of 4.6 km over 1900-2100 against
     * JPL DE405 (0.006" at 1 au). libnova's VSOP87 carries its own error of about 1 km (0.01"),
     * and VSOP87's dynamical J2000 ecliptic is rotated from IAU 2006's by about 0.1" at most
     * (the VSOP87-to-FK5 rotation is 0.099" in longitude), which only the direction sees. */
    assert_true(worst[0] < 0.1);
    assert_true(worst[1] < 4.6 + 1.0);
    /* eraMoon98 documents, against ELP/MPP02 over 1950-2100, 2.9" RMS and 18.3" worst case in
     * geocentric direction and 31.7 km worst case in position; ELP 2000-82B is far better than
     * that, so ERFA's worst case is the bound. */
    assert_true(worst[2] < 18.3);
    assert_true(worst[3] < 31.7);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_sun_and_moon_through_2027)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}

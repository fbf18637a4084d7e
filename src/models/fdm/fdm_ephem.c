/* Cached Sun/Moon ephemerides and third-body attraction (see fdm_ephem.h). */
#include "models/fdm/fdm_ephem.h"

#include <erfa.h>
#include <erfam.h>
#include <math.h>
#include <string.h>

#include "models/fdm/fdm_vec.h"

static void tt_at(const struct fdm_time *t, double t_s, double *d1, double *d2)
{
    double days = floor(t_s / ERFA_DAYSEC);
    *d1 = t->tt1 + days;
    *d2 = t->tt2 + (t_s - days * ERFA_DAYSEC) / ERFA_DAYSEC;
}

/* TDB is taken as TT: they differ by < 2 ms, which moves the Moon by < 2 m. */
void fdm_ephem_sun_erfa(const struct fdm_time *t, double t_s, double pv[6])
{
    double d1, d2, pvh[2][3], pvb[2][3];
    tt_at(t, t_s, &d1, &d2);
    (void)eraEpv00(d1, d2, pvh, pvb); /* status 1 only warns of dates outside 1900-2100 */
    for (int i = 0; i < 3; i++) {
        pv[i] = -pvh[0][i] * ERFA_DAU;
        pv[3 + i] = -pvh[1][i] * ERFA_DAU / ERFA_DAYSEC;
    }
}

void fdm_ephem_moon_erfa(const struct fdm_time *t, double t_s, double pv[6])
{
    double d1, d2, m[2][3];
    tt_at(t, t_s, &d1, &d2);
    eraMoon98(d1, d2, m);
    for (int i = 0; i < 3; i++) {
        pv[i] = m[0][i] * ERFA_DAU;
        pv[3 + i] = m[1][i] * ERFA_DAU / ERFA_DAYSEC;
    }
}

void fdm_ephem_cache_init(struct fdm_ephem_cache *c, double interval_s)
{
    memset(c, 0, sizeof(*c));
    c->interval_s = interval_s;
    c->t1_s = -1.0;
}

/* Cubic Hermite interpolation between (p0, v0) at 0 and (p1, v1) at h, evaluated at tau*h. */
/* A cache node: ERFA positions, with velocities as central differences of the positions over
 * +-30 s. eraMoon98's own velocity differs from the derivative of its position by ~3e-6 (mm/s),
 * which would put ~1 m of error into the interpolation; the difference quotient errs by
 * (30 s)^2/6 r''' ~ 1e-6 m/s. */
static void node(const struct fdm_time *t, double t_s, double sun[6], double moon[6])
{
    double a[6], b[6];
    fdm_ephem_sun_erfa(t, t_s, sun);
    fdm_ephem_moon_erfa(t, t_s, moon);
    fdm_ephem_sun_erfa(t, t_s - 30.0, a);
    fdm_ephem_sun_erfa(t, t_s + 30.0, b);
    for (int i = 0; i < 3; i++)
        sun[3 + i] = (b[i] - a[i]) / 60.0;
    fdm_ephem_moon_erfa(t, t_s - 30.0, a);
    fdm_ephem_moon_erfa(t, t_s + 30.0, b);
    for (int i = 0; i < 3; i++)
        moon[3 + i] = (b[i] - a[i]) / 60.0;
}

static void hermite(const double a[6], const double b[6], double h, double tau, double out[3])
{
    double t2 = tau * tau, t3 = t2 * tau;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + tau, h01 = -2 * t3 + 3 * t2,
           h11 = t3 - t2;
    for (int i = 0; i < 3; i++)
        out[i] = h00 * a[i] + h10 * h * a[3 + i] + h01 * b[i] + h11 * h * b[3 + i];
}

void fdm_ephem_eval(struct fdm_ephem_cache *c, const struct fdm_time *t, double t_s,
                    double sun_m[3], double moon_m[3])
{
    if (c->interval_s <= 0.0) {
        double pv[6];
        if (sun_m) {
            fdm_ephem_sun_erfa(t, t_s, pv);
            v3_copy(pv, sun_m);
        }
        if (moon_m) {
            fdm_ephem_moon_erfa(t, t_s, pv);
            v3_copy(pv, moon_m);
        }
        return;
    }
    if (!(t_s >= c->t0_s && t_s <= c->t1_s)) {
        double a = floor(t_s / c->interval_s) * c->interval_s;
        if (a == c->t1_s) {
            memcpy(c->sun0, c->sun1, sizeof(c->sun0));
            memcpy(c->moon0, c->moon1, sizeof(c->moon0));
        } else {
            node(t, a, c->sun0, c->moon0);
        }
        c->t0_s = a;
        c->t1_s = a + c->interval_s;
        node(t, c->t1_s, c->sun1, c->moon1);
    }
    double tau = (t_s - c->t0_s) / c->interval_s;
    if (sun_m)
        hermite(c->sun0, c->sun1, c->interval_s, tau, sun_m);
    if (moon_m)
        hermite(c->moon0, c->moon1, c->interval_s, tau, moon_m);
}

void fdm_third_body(double gm, const double s[3], const double r[3], double a[3])
{
    double d[3];
    v3_sub(s, r, d);
    double dn = v3_norm(d), sn = v3_norm(s);
    double kd = gm / (dn * dn * dn), ks = gm / (sn * sn * sn);
    for (int i = 0; i < 3; i++)
        a[i] = kd * d[i] - ks * s[i];
}

/* Earth orientation with cached precession-nutation (see fdm_earth.h for the model). */
#include "models/fdm/fdm_earth.h"

#include <erfa.h>
#include <erfam.h>
#include <math.h>
#include <string.h>

void fdm_time_init(const struct simtime_epoch *ep, struct fdm_time *t)
{
    double tai_utc = simtime_tai_utc(ep, 0);
    t->tt1 = ep->tai1;
    t->tt2 = ep->tai2 + 32.184 / ERFA_DAYSEC;
    t->ut11 = ep->tai1;
    t->ut12 = ep->tai2 + (ep->dut1_s - tai_utc) / ERFA_DAYSEC;
}

double fdm_time_year(const struct fdm_time *t, double t_s)
{
    return 2000.0 + ((t->tt1 - ERFA_DJ00) + t->tt2 + t_s / ERFA_DAYSEC) / ERFA_DJY;
}

double fdm_earth_era(const struct fdm_time *t, double t_s)
{
    /* Split whole days off the offset so the fraction keeps full precision for long runs. */
    double days = floor(t_s / ERFA_DAYSEC);
    return eraEra00(t->ut11 + days, t->ut12 + (t_s - days * ERFA_DAYSEC) / ERFA_DAYSEC);
}

void fdm_earth_cache_init(struct fdm_earth_cache *c, double interval_s)
{
    memset(c, 0, sizeof(*c));
    c->interval_s = interval_s;
    c->t0_s = 0.0;
    c->t1_s = -1.0;
}

static void node(const struct fdm_time *t, double t_s, double npb[3][3], double *eo)
{
    double days = floor(t_s / ERFA_DAYSEC);
    double d1 = t->tt1 + days, d2 = t->tt2 + (t_s - days * ERFA_DAYSEC) / ERFA_DAYSEC;
    eraPnm06a(d1, d2, npb);
    double x, y;
    eraBpn2xy(npb, &x, &y);
    *eo = eraEors(npb, eraS06(d1, d2, x, y));
}

static void pn_at(struct fdm_earth_cache *c, const struct fdm_time *t, double t_s, double npb[3][3],
                  double *eo)
{
    if (c->interval_s <= 0.0) {
        node(t, t_s, npb, eo);
        return;
    }
    if (!(t_s >= c->t0_s && t_s <= c->t1_s)) {
        double a = floor(t_s / c->interval_s) * c->interval_s;
        if (a == c->t1_s) { /* moving forward by one node: reuse the old end */
            memcpy(c->npb0, c->npb1, sizeof(c->npb0));
            c->eo0 = c->eo1;
        } else {
            node(t, a, c->npb0, &c->eo0);
        }
        c->t0_s = a;
        c->t1_s = a + c->interval_s;
        node(t, c->t1_s, c->npb1, &c->eo1);
    }
    double f = (t_s - c->t0_s) / c->interval_s;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            npb[i][j] = c->npb0[i][j] + f * (c->npb1[i][j] - c->npb0[i][j]);
    *eo = c->eo0 + f * (c->eo1 - c->eo0);
}

void fdm_earth_tod(struct fdm_earth_cache *c, const struct fdm_time *t, double t_s,
                   double gcrs2tod[3][3])
{
    double eo;
    pn_at(c, t, t_s, gcrs2tod, &eo);
}

void fdm_earth_itrs(struct fdm_earth_cache *c, const struct fdm_time *t, double t_s,
                    double gcrs2itrs[3][3], double gcrs2tod[3][3])
{
    double npb[3][3], eo;
    pn_at(c, t, t_s, npb, &eo);
    if (gcrs2tod)
        memcpy(gcrs2tod, npb, sizeof(npb));
    double gst = fdm_earth_era(t, t_s) - eo;
    double cg = cos(gst), sg = sin(gst);
    for (int j = 0; j < 3; j++) {
        gcrs2itrs[0][j] = cg * npb[0][j] + sg * npb[1][j];
        gcrs2itrs[1][j] = -sg * npb[0][j] + cg * npb[1][j];
        gcrs2itrs[2][j] = npb[2][j];
    }
}

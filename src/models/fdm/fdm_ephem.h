/* Sun and Moon geocentric positions in GCRS from ERFA (eraEpv00, eraMoon98), evaluated at nodes a
 * fixed interval apart and interpolated by cubic Hermite polynomials in position and velocity, and
 * the third-body accelerations they cause. */
#ifndef ARTSS_FDM_EPHEM_H
#define ARTSS_FDM_EPHEM_H

#include "models/fdm/fdm_earth.h"

#define FDM_GM_SUN  1.32712440018e20 /* [m^3/s^2] (IERS Conventions 2010) */
#define FDM_GM_MOON 4.902800066e12   /* [m^3/s^2] (DE405 value used by IERS) */

struct fdm_ephem_cache {
    double interval_s; /* node spacing (0: call ERFA at every evaluation) */
    double t0_s, t1_s; /* t1 < t0 means empty */
    double sun0[6], sun1[6], moon0[6], moon1[6]; /* geocentric GCRS position [m], velocity [m/s] */
};

void fdm_ephem_cache_init(struct fdm_ephem_cache *c, double interval_s);

/* Geocentric GCRS positions [m] of the Sun and the Moon at t_s (either may be NULL). */
void fdm_ephem_eval(struct fdm_ephem_cache *c, const struct fdm_time *t, double t_s,
                    double sun_m[3], double moon_m[3]);

/* ERFA directly, no cache: geocentric GCRS position [m] and velocity [m/s]. */
void fdm_ephem_sun_erfa(const struct fdm_time *t, double t_s, double pv[6]);
void fdm_ephem_moon_erfa(const struct fdm_time *t, double t_s, double pv[6]);

/* Third-body acceleration on a satellite at r_m (geocentric) from a body of gm at s_m. */
void fdm_third_body(double gm, const double s_m[3], const double r_m[3], double a[3]);

#endif

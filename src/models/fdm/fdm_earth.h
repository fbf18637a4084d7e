/* Time and Earth orientation for the FDM: the TT and UT1 of a simulation instant, and the
 * GCRS -> true-of-date (TOD) and GCRS -> ITRS rotations (IAU 2006/2000A via ERFA, polar motion
 * taken as zero). Precession-nutation changes slowly, so it is evaluated at nodes a fixed
 * interval apart and interpolated; Earth rotation is evaluated exactly at every call. */
#ifndef ARTSS_FDM_EARTH_H
#define ARTSS_FDM_EARTH_H

#include "kernel/simtime.h"

#define FDM_OMEGA_EARTH 7.292115146706979e-5 /* ERA rate, 2 pi 1.00273781191135448 / 86400 */

/* TT and UT1 of simulation time 0 as two-part Julian dates. UT1 - TAI is held at its value at
 * the epoch (UT1-UTC from the scenario minus TAI-UTC), so UT1 advances uniformly with TAI. */
struct fdm_time {
    double tt1, tt2;
    double ut11, ut12;
};

void fdm_time_init(const struct simtime_epoch *ep, struct fdm_time *t);
/* Decimal year (TT) of t_s seconds after the epoch, for the IGRF. */
double fdm_time_year(const struct fdm_time *t, double t_s);

struct fdm_earth_cache {
    double interval_s; /* node spacing for precession-nutation (0: evaluate at every call) */
    double t0_s, t1_s; /* current node pair; t1 < t0 means empty */
    double npb0[3][3], npb1[3][3];
    double eo0, eo1; /* equation of the origins [rad] */
};

void fdm_earth_cache_init(struct fdm_earth_cache *c, double interval_s);

/* GCRS -> TOD (true equator and equinox of date) at t_s. */
void fdm_earth_tod(struct fdm_earth_cache *c, const struct fdm_time *t, double t_s,
                   double gcrs2tod[3][3]);
/* GCRS -> ITRS at t_s (and the TOD matrix as a by-product when tod is not NULL). */
void fdm_earth_itrs(struct fdm_earth_cache *c, const struct fdm_time *t, double t_s,
                    double gcrs2itrs[3][3], double gcrs2tod[3][3]);
/* Earth rotation angle [rad] at t_s. */
double fdm_earth_era(const struct fdm_time *t, double t_s);

#endif

/* Orbit dynamics (paper eq. 1): Cowell propagation in GCRS of central gravity and the Earth's
 * harmonics (evaluated in ITRS), Sun and Moon attraction, solar radiation pressure with the
 * conical Earth shadow, atmospheric drag below 1000 km (fdm_atmos.h) and a thrust acceleration.
 * Integrator: classical 4th-order Runge-Kutta with a fixed step per orbit regime (see
 * fdm_orbit_step_for). */
#ifndef ARTSS_FDM_ORBIT_H
#define ARTSS_FDM_ORBIT_H

#include <stdbool.h>

#include "models/fdm/fdm_atmos.h"
#include "models/fdm/fdm_earth.h"
#include "models/fdm/fdm_ephem.h"
#include "models/fdm/fdm_gravity.h"
#include "models/fdm/fdm_srp.h"

/* What the force model includes (constant during a run). */
struct fdm_force_model {
    const struct fdm_gravity *grav;
    int degree, order; /* 0: central gravity only */
    bool sun, moon, srp, shadow;
    struct fdm_srp_surface surf;
    /* Drag (off while atm is NULL or cd_area_m2 is 0): a = -1/2 rho Cd A / m |v_r| v_r with the
     * velocity relative to an atmosphere turning with the Earth. */
    const struct fdm_atmos *atm;
    double cd_area_m2;
};

/* The slowly varying inputs the force model needs, cached across calls (plain data). */
struct fdm_orbit_caches {
    struct fdm_time time;
    struct fdm_earth_cache earth;
    struct fdm_ephem_cache ephem;
};

/* Conditions held over one integration step. */
struct fdm_orbit_load {
    double mass_kg;
    double a_thrust_gcrs[3]; /* thrust acceleration [m/s^2] */
    double body2gcrs[3][3];  /* attitude, for a flat-plate SRP model */
};

/* The acceleration [m/s^2] at t_s for state x = (r [m], v [m/s]) in GCRS. illum, when not NULL,
 * receives the illuminated fraction used. */
void fdm_orbit_accel(const struct fdm_force_model *fm, struct fdm_orbit_caches *c,
                     const struct fdm_orbit_load *ld, double t_s, const double x[6], double a[3],
                     double *illum);

/* One RK4 step of length h from (t_s, x); a0 is the acceleration at the start (as returned by a
 * previous call's a_end or by fdm_orbit_accel) and a_end receives the acceleration at the end. */
void fdm_orbit_rk4(const struct fdm_force_model *fm, struct fdm_orbit_caches *c,
                   const struct fdm_orbit_load *ld, double t_s, double h, double x[6],
                   const double a0[3], double a_end[3]);

/* The step [s] for the current state: base_s at geostationary radius, scaled with the local
 * angular rate so that each step covers the same arc (shorter near a transfer-orbit perigee),
 * rounded down to a whole number of 10 ms ticks and at least one tick. */
double fdm_orbit_step_for(const double x[6], double base_s);

/* Propagates (t_s, x) to t_end_s with the base step (orbit-only runs: no attitude). */
void fdm_orbit_propagate(const struct fdm_force_model *fm, struct fdm_orbit_caches *c,
                         const struct fdm_orbit_load *ld, double *t_s, double x[6], double t_end_s,
                         double base_s);

#endif

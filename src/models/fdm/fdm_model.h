/* The flight dynamics model as a kernel model (`fdm`, 10 ms): orbit, attitude and environment,
 * with its state and pool bindings exposed so that tests can drive it without the scheduler. */
#ifndef ARTSS_FDM_MODEL_H
#define ARTSS_FDM_MODEL_H

#include "kernel/model.h"
#include "models/fdm/fdm_attitude.h"
#include "models/fdm/fdm_igrf.h"
#include "models/fdm/fdm_orbit.h"
#include "models/fdm/fdm_params.h"

extern const struct model_def fdm_model;

struct fdm_io {
    /* outputs */
    pool_id r[3], v[3], sma, ecc, inc, raan, aop, ta, lon, lat, alt, illum, sun_b[3], mag_b[3],
        q[4], roll, pitch, yaw, w_b[3], mwa_speed[FDM_MAX_WHEELS], h_total, mass;
    pool_id sun_gcrs[3], nadir_b[3], h_b[3], propellant, pivot[FDM_MAX_WHEELS], eclipse,
        sun_aspect[3];
    pool_id akm_prop, mass_set, nutation, spin_rpm, h_normal, wheel_normal;
    /* inputs (-1: none) */
    pool_id torque_in[FDM_MAX_INPUTS][3], force_in[FDM_MAX_INPUTS][3], dipole_in[FDM_MAX_INPUTS][3],
        mdot_in[FDM_MAX_INPUTS];
    pool_id motor_in[FDM_MAX_WHEELS], pivot_in[FDM_MAX_WHEELS];
    pool_id akm_mdot_in, burnout_in, deploy_in;
};

struct fdm_state {
    double t_s; /* time of the state (end of the last step) */
    /* Orbit: the integrator's nodes a (<= t) and b (> t while unpowered). */
    struct fdm_orbit_caches oc;
    int powered;
    double ta_s, xa[6], aa[3];
    double tb_s, xb[6], ab[3];
    double x[6]; /* state at t_s */
    double propellant_kg;
    /* Mass properties: the set in use (-1: the fixed inertia of the fdm section), the AKM grain
     * left, the events seen, and the attitude model they give. */
    int mass_set;
    double akm_kg;
    int burnout_seen, deployed_seen;
    struct fdm_att_model am;
    /* Attitude. */
    struct fdm_att_state att;
    struct fdm_att_geom geom;
    /* Environment at the tick rate, with its own caches (the orbit's run ahead of t). */
    struct fdm_earth_cache earth;
    struct fdm_ephem_cache ephem;
    double env_t_s;
    double sun_gcrs_m[3]; /* geocentric Sun */
    double b_gcrs_nt[3];
    double illum;
    double igrf_day; /* day number of the coefficient set below */
    struct fdm_igrf_epoch igrf;
};

#endif

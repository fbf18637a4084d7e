/* Attitude dynamics (paper eqs. 2 to 5): a rigid body carrying up to two momentum wheels whose
 * spin axes can be tilted about pivot axes. State (the paper's reduced state, eq. 5): body rate
 * w (body axes, inertial), wheel speeds relative to the body about their spin axes, and the
 * GCRS->body quaternion. Total angular momentum H = I_sys w + sum J_s,i W_i a_i, where I_sys is
 * the body inertia plus the wheels' inertias plus the mass-offset terms of the paper's H. */
#ifndef ARTSS_FDM_ATTITUDE_H
#define ARTSS_FDM_ATTITUDE_H

#define FDM_MAX_WHEELS 2

struct fdm_att_model {
    double i_sys[3][3]; /* system inertia about the system centre of mass, body axes [kg m^2] */
    int nwheels;
    double js[FDM_MAX_WHEELS];         /* wheel spin-axis inertia [kg m^2] */
    double axis0_b[FDM_MAX_WHEELS][3]; /* spin axis at zero pivot angle (unit, body) */
    double pivot_b[FDM_MAX_WHEELS][3]; /* pivot axis (unit, body) */
};

/* What depends on the pivot angles: the current spin axes and the inverse of the effective
 * inertia I_sys - sum J_s a a^T that the rate equation needs. */
struct fdm_att_geom {
    double pivot_rad[FDM_MAX_WHEELS];
    double axis_b[FDM_MAX_WHEELS][3];
    double ieff_inv[3][3];
};

struct fdm_att_state {
    double q[4];               /* GCRS -> body, scalar first */
    double w_b[3];             /* body angular rate [rad/s] */
    double ws[FDM_MAX_WHEELS]; /* wheel speed relative to the body [rad/s] */
};

/* Computes the geometry for the given pivot angles. Returns 0, or -1 if the effective inertia is
 * singular (a wheel larger than the body: a parameter error). */
int fdm_att_geom(const struct fdm_att_model *m, const double pivot_rad[], struct fdm_att_geom *g);

/* Moves the pivots to new angles as an internal motion: total angular momentum and each wheel's
 * spin momentum are kept, the body rate and relative wheel speeds change accordingly. */
int fdm_att_set_pivot(const struct fdm_att_model *m, struct fdm_att_geom *g,
                      struct fdm_att_state *s, const double pivot_rad[]);

/* Total angular momentum in body axes [N m s]. */
void fdm_att_momentum(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                      const struct fdm_att_state *s, double h_b[3]);
/* Rotational kinetic energy [J]. */
double fdm_att_energy(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                      const struct fdm_att_state *s);

/* One RK4 step of dt with external torque t_ext_b [N m, body] and wheel motor torques t_motor
 * [N m, about each spin axis, acting on the wheel; the body gets the reaction] held constant. */
void fdm_att_step(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                  struct fdm_att_state *s, const double t_ext_b[3], const double t_motor[],
                  double dt);

#endif

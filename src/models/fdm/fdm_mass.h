/* Mass properties that change during the launch and early orbit phase: the system inertia of a
 * mass-property set (transfer orbit, after AKM burn-out, deployed) with the propellant it holds,
 * and the first-order energy-sink model of nutation damping for the spinning phases
 * (docs/leop.md, "Dynamics"). */
#ifndef ARTSS_FDM_MASS_H
#define ARTSS_FDM_MASS_H

#include "models/fdm/fdm_attitude.h"

struct fdm_params;
struct fdm_inertia;

/* System inertia (body plus wheels with the paper's mass-offset terms) of a body with the given
 * inertia about its own centre of mass and total mass total_kg (wheels included). Returns 0, or
 * -1 when the effective inertia is singular. */
int fdm_mass_model(const struct fdm_params *p, const struct fdm_inertia *body, double total_kg,
                   struct fdm_att_model *a);

/* The body inertia of mass set `set` holding liquid_kg of hydrazine and akm_kg of AKM grain:
 * the set's dry inertia plus each propellant's inertia per kilogram times its mass. */
void fdm_mass_body(const struct fdm_params *p, int set, double liquid_kg, double akm_kg,
                   struct fdm_inertia *out);

/* Replaces the total angular momentum in body axes by h_new as an internal change: each wheel's
 * spin momentum is kept, the body rate and the relative wheel speeds follow. */
void fdm_att_set_momentum(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                          struct fdm_att_state *s, const double h_new[3]);

/* One step of the energy-sink nutation damper with relaxation time tau_s: the momentum
 * direction in body axes moves away from the body rate direction at the rate
 * (1/tau) sin(angle between them), and the attitude turns with it so that the inertial angular
 * momentum is unchanged. Energy falls; a spin about the major axis converges (nutation time
 * constant tau / (I_spin / I_transverse - 1) for an axisymmetric body), one about a minor axis
 * diverges. */
void fdm_damper_step(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                     struct fdm_att_state *s, double tau_s, double dt);

#endif

/* Sun-Earth distance for the power and thermal models: solar flux scales with 1/d^2 (about 3.4 %
 * between perihelion and aphelion). */
#ifndef ARTSS_EPS_SUN_H
#define ARTSS_EPS_SUN_H

#include <stdint.h>

#include "kernel/simtime.h"

#define EPS_SOLAR_CONSTANT_WM2 1361.0 /* total solar irradiance at 1 AU (Kopp & Lean 2011) */

/* Heliocentric distance of the Earth [AU] at t_ns (ERFA eraEpv00; the spacecraft's own offset
 * from the Earth, 3e-4 AU at most at GEO, is neglected). */
double eps_sun_distance_au(const struct simtime_epoch *ep, int64_t t_ns);

#endif

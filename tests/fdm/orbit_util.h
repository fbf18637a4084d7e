/* Helpers for the orbit-only tests: a force model from the real spacecraft parameters, caches
 * for an epoch, and the orbit normal / eccentricity vector in the true-of-date frame. */
#ifndef ARTSS_TEST_ORBIT_UTIL_H
#define ARTSS_TEST_ORBIT_UTIL_H

#include <string.h>

#include "fdm_harness.h"
#include "models/fdm/fdm_elements.h"
#include "models/fdm/fdm_orbit.h"
#include "models/fdm/fdm_vec.h"

static inline void ou_caches(const struct fdm_harness *h, double interval_s,
                             struct fdm_orbit_caches *c)
{
    fdm_time_init(&h->epoch, &c->time);
    fdm_earth_cache_init(&c->earth, interval_s);
    fdm_ephem_cache_init(&c->ephem, interval_s);
}

static inline void ou_model(const struct fdm_harness *h, int deg, int ord, bool sun, bool moon,
                            bool srp, bool shadow, struct fdm_force_model *fm)
{
    memset(fm, 0, sizeof(*fm));
    fm->grav = &h->params->grav;
    fm->degree = deg;
    fm->order = ord;
    fm->sun = sun;
    fm->moon = moon;
    fm->srp = srp;
    fm->shadow = shadow;
    fm->surf = h->params->surf;
}

static inline void ou_load(const struct fdm_harness *h, struct fdm_orbit_load *ld)
{
    memset(ld, 0, sizeof(*ld));
    ld->mass_kg = h->params->dry_mass_kg + h->params->propellant_kg;
    for (int i = 0; i < 3; i++)
        ld->body2gcrs[i][i] = 1.0;
}

/* GCRS state of a geostationary satellite at lon_deg at t_s, from the model's own reset (so the
 * tests start from exactly what the simulator would). */
static inline void ou_geo_state(struct fdm_harness *h, double lon_deg, double x[6])
{
    h->init.orbit = FDM_ORBIT_GEO;
    h->init.lon_deg = lon_deg;
    h->initp = &h->init;
    pool_clear(&h->pool);
    if (fdm_h_start(h) != 0)
        abort();
    memcpy(x, h->st.x, 6 * sizeof(double));
}

/* State in the true-of-date frame. */
static inline void ou_tod(struct fdm_orbit_caches *c, double t_s, const double x[6], double xt[6])
{
    double m[3][3];
    fdm_earth_tod(&c->earth, &c->time, t_s, m);
    m3_mul_v(m, x, xt);
    m3_mul_v(m, x + 3, xt + 3);
}

#endif

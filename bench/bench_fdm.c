/* FDM benchmark: the flight dynamics model alone, one simulated day at nominal rates (attitude
 * 10 ms, gravity 8x8, Sun, Moon, SRP, IGRF-13 at field_interval_s), as fast as possible; prints
 * simulated seconds per wall second. Then the cost of the gravity degree (orbit propagator
 * alone, where the degree matters) and of the per-tick work. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fdm_harness.h"
#include "models/fdm/fdm_orbit.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double run_model(struct fdm_harness *h, double sim_s)
{
    if (fdm_h_start(h) != 0)
        exit(1);
    long n = (long)(sim_s * 100.0 + 0.5);
    double t0 = now();
    for (long i = 0; i < n; i++)
        fdm_h_step(h);
    return now() - t0;
}

int main(void)
{
    struct fdm_harness *h = malloc(sizeof(*h));
    if (!h || fdm_h_load(h, "2027-03-15T00:00:00Z") != 0)
        return 1;
    double wall = run_model(h, 86400.0);
    printf("fdm: 1 simulated day in %.3f s wall = %.0f simulated s per wall s (%.0f ns per 10 ms "
           "tick; target 20000)\n",
           wall, 86400.0 / wall, wall / 8.64e6 * 1e9);
    printf("     check: lon %.5f deg, alt %.3f km, |H| %.4f N m s\n", fdm_h_get(h, "FDM.LON"),
           fdm_h_get(h, "FDM.ALT"), fdm_h_get(h, "FDM.H_TOTAL"));

    printf("gravity degree (full model, 0.25 day each):\n");
    const int degs[] = {0, 2, 4, 8, 12};
    for (int k = 0; k < 5; k++) {
        pool_clear(&h->pool);
        h->params->gravity_degree = h->params->gravity_order = degs[k];
        double w = run_model(h, 21600.0);
        /* The orbit-only propagator for a day shows what the degree costs per force call. */
        struct fdm_force_model fm = {&h->params->grav, degs[k], degs[k], true, true, true, true,
                                     h->params->surf,  NULL,    0.0};
        struct fdm_orbit_caches c;
        struct fdm_orbit_load ld = {1500.0, {0, 0, 0}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
        fdm_time_init(&h->epoch, &c.time);
        fdm_earth_cache_init(&c.earth, 3600);
        fdm_ephem_cache_init(&c.ephem, 3600);
        double x[6], t = 0;
        for (int i = 0; i < 6; i++)
            x[i] = h->st.x[i];
        double t0 = now();
        const int reps = 20;
        for (int r = 0; r < reps; r++) {
            t = 0;
            fdm_orbit_propagate(&fm, &c, &ld, &t, x, 86400.0, 60.0);
        }
        double wo = (now() - t0) / reps;
        printf("  %2dx%-2d: model %.0f sim s/wall s; orbit alone %.2f ms per day = %.2f us per "
               "force evaluation\n",
               degs[k], degs[k], 21600.0 / w, wo * 1e3, wo / (1440.0 * 4 + 1) * 1e6);
    }
    /* Transfer orbit, spinning: the orbit step shrinks to ~3 s at perigee. */
    pool_clear(&h->pool);
    h->params->gravity_degree = h->params->gravity_order = 8;
    struct fdm_init *in = &h->init;
    memset(in, 0, sizeof(*in));
    in->orbit = FDM_ORBIT_KEPLER;
    in->sma_km = 24400;
    in->ecc = 0.73;
    in->inc_deg = 7;
    in->aop_deg = 178;
    in->attitude = FDM_ATT_QUATERNION;
    in->q_gcrs2body[0] = 1;
    in->spin_rpm = 55;
    in->spin_axis[0] = 1;
    in->n_wheel_rpm = 2;
    h->initp = in;
    double wt = run_model(h, 86400.0);
    printf("transfer orbit (e = 0.73), spinning at 55 rpm: %.0f sim s/wall s\n", 86400.0 / wt);
    fdm_h_free(h);
    free(h);
    return 0;
}

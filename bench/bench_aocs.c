/* AOCS benchmark: the full default spacecraft (FDM + AOCS units + TM/TC service) built from the
 * real files, one simulated day as fast as the kernel's tick allows, with each model's share.
 * Target: 15,000 simulated seconds per wall second. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "kernel/sim.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(void)
{
    char err[512];
    struct evlog *log = malloc(sizeof(*log));
    if (!log || evlog_init(log, NULL, err, sizeof(err)) != 0)
        return 1;
    const char *dd = getenv("ARTSS_DATA_DIR");
    struct sim_core *c = sim_core_build(dd ? dd : ARTSS_DATA_DIR, "default", log, err, sizeof(err));
    if (!c) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    const long ticks = 8640000; /* one day of 10 ms ticks */
    double t0 = now_s();
    for (long i = 0; i < ticks; i++)
        sim_core_tick(c, log);
    double wall = now_s() - t0;
    const struct pool *p = &c->pool;
    printf("fdm+aocs: 1 simulated day in %.3f s wall = %.0f simulated s per wall s "
           "(target 15000)\n",
           wall, 86400.0 / wall);
    printf("     check: roll %.4f pitch %.4f yaw %.4f deg, wheel %.1f rpm\n",
           pool_get(p, pool_find(p, "FDM.ROLL")), pool_get(p, pool_find(p, "FDM.PITCH")),
           pool_get(p, pool_find(p, "FDM.YAW")), pool_get(p, pool_find(p, "FDM.MWA1_SPEED")));
    sim_core_free(c);
    evlog_close(log);
    free(log);
    return 0;
}

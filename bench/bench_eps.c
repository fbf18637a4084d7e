/* Cost of the EPS, thermal, TC&R and payload models: each model's step timed alone on the
 * default spacecraft, and the whole core's speed over a simulated day. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kernel/sim.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

int main(void)
{
    char err[512];
    struct evlog *log = malloc(sizeof(*log));
    if (log == NULL || evlog_init(log, NULL, err, sizeof(err)) != 0)
        return 1;
    const char *dd = getenv("ARTSS_DATA_DIR");
    struct sim_core *c = sim_core_build(dd ? dd : ARTSS_DATA_DIR, "default", log, err, sizeof(err));
    if (c == NULL) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    for (int i = 0; i < c->nmodels; i++) {
        struct sim_model *m = &c->models[i];
        if (strcmp(m->def->name, "fdm") == 0)
            continue;
        struct model_ctx ctx = {
            .t_ns = 0, .dt_ns = m->def->period_ns, .pool = &c->pool, .time = &c->epoch, .log = log};
        int n = 200000;
        double t0 = now();
        for (int k = 0; k < n; k++) {
            ctx.t_ns += m->def->period_ns;
            m->def->step(m->state, m->params, m->io, &ctx);
        }
        double per = (now() - t0) / n;
        printf("%-8s step %7.0f ns, %6.3f %% of real time budget at its %lld ms period\n",
               m->def->name, per * 1e9, 100.0 * per / NS_TO_S(m->def->period_ns),
               (long long)(m->def->period_ns / 1000000));
    }
    sim_core_free(c);
    c = sim_core_build(dd ? dd : ARTSS_DATA_DIR, "default", log, err, sizeof(err));
    double t0 = now();
    for (int k = 0; k < 8640000; k++)
        sim_core_tick(c, log);
    double w = now() - t0;
    printf("whole core (fdm + eps + thermal + tcrs + payload + tm/tc): one day in %.2f s, %.0fx "
           "real time\n",
           w, 86400.0 / w);
    sim_core_free(c);
    evlog_close(log);
    free(log);
    return 0;
}

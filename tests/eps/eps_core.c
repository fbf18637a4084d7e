/* Test helpers: a core of the real spacecraft, run and probed as the kernel would. */
#include "eps_core.h"

#include <stdlib.h>
#include <string.h>

#include "testutil.h"

void tc_build(struct tcore *t, const char *scenario)
{
    char err[512];
    t->log = malloc(sizeof(*t->log));
    assert_non_null(t->log);
    assert_int_equal(evlog_init(t->log, NULL, err, sizeof(err)), 0);
    const char *dd = getenv("ARTSS_DATA_DIR");
    t->c = sim_core_build(dd ? dd : ARTSS_DATA_DIR, scenario, t->log, err, sizeof(err));
    if (t->c == NULL)
        fail_msg("%s", err);
    t->log->epoch = &t->c->epoch;
}

void tc_free(struct tcore *t)
{
    sim_core_free(t->c);
    evlog_close(t->log);
    free(t->log);
}

void tc_run(struct tcore *t, double seconds)
{
    int64_t n = (int64_t)(seconds * 100.0 + 0.5);
    for (int64_t i = 0; i < n; i++)
        sim_core_tick(t->c, t->log);
}

double tc_get(const struct tcore *t, const char *name)
{
    pool_id id = pool_find(&t->c->pool, name);
    if (id < 0)
        fail_msg("no pool entry %s", name);
    return pool_get(&t->c->pool, id);
}

void tc_put(struct tcore *t, const char *name, double v)
{
    pool_id id = pool_find(&t->c->pool, name);
    if (id < 0)
        fail_msg("no pool entry %s", name);
    pool_put(&t->c->pool, id, v, t->c->t_ns);
}

struct sim_model *tc_model(const struct tcore *t, const char *name)
{
    for (int i = 0; i < t->c->nmodels; i++)
        if (strcmp(t->c->models[i].def->name, name) == 0)
            return &t->c->models[i];
    fail_msg("no model %s", name);
    return NULL;
}

static struct model_ctx ctx_of(struct tcore *t, const struct sim_model *m)
{
    struct model_ctx ctx = {.t_ns = t->c->t_ns,
                            .dt_ns = m->def->period_ns,
                            .pool = &t->c->pool,
                            .time = &t->c->epoch,
                            .log = t->log,
                            .seed = m->seed};
    return ctx;
}

int tc_command(struct tcore *t, const char *model, const char *handler, double value)
{
    struct sim_model *m = tc_model(t, model);
    int h = -1;
    for (int i = 0; i < m->def->ncommands; i++)
        if (strcmp(m->def->commands[i], handler) == 0)
            h = i;
    if (h < 0)
        fail_msg("model %s has no handler %s", model, handler);
    struct model_cmd cmd = {.handler = h, .value = value, .raw = (uint32_t)value, .mnemonic = "T"};
    struct model_ctx ctx = ctx_of(t, m);
    char why[200];
    return m->def->command(m->state, m->params, m->io, &cmd, &ctx, why, sizeof(why));
}

int tc_anomaly(struct tcore *t, const char *model, const char *anomaly, bool inject, double arg)
{
    struct sim_model *m = tc_model(t, model);
    for (int i = 0; i < m->def->nanomalies; i++)
        if (strcmp(m->def->anomalies[i].name, anomaly) == 0) {
            struct model_ctx ctx = ctx_of(t, m);
            char why[200];
            double args[1] = {arg};
            return m->def->anomaly(m->state, m->params, i, inject, args, &ctx, why, sizeof(why));
        }
    fail_msg("model %s has no anomaly %s", model, anomaly);
    return -1;
}

bool tc_logged(struct tcore *t, const char *source, const char *text)
{
    struct ev_entry *ev = malloc(EVLOG_RING * sizeof(*ev));
    assert_non_null(ev);
    int n = evlog_since(t->log, 0, ev, EVLOG_RING);
    bool found = false;
    for (int i = 0; i < n && !found; i++)
        found = strcmp(ev[i].source, source) == 0 && strstr(ev[i].text, text) != NULL;
    free(ev);
    return found;
}

double tc_aocs_power(const struct tcore *t)
{
    static const char *const units[] = {"ESA.POWER",      "RMA.POWER",      "SSA.POWER",
                                        "HSA.POWER",      "ACE.POWER",      "RYT.POWER",
                                        "MWA.MWA1_POWER", "MWA.MWA2_POWER", "CPS.POWER"};
    double w = 0.0;
    for (size_t i = 0; i < sizeof(units) / sizeof(units[0]); i++)
        w += tc_get(t, units[i]);
    return w;
}

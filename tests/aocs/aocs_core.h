/* Test helpers: a core built from the real spacecraft and scenario files, pool access by name,
 * telecommands and anomalies through the models' own hooks, and min/max trackers. */
#ifndef ARTSS_TEST_AOCS_CORE_H
#define ARTSS_TEST_AOCS_CORE_H

#include "testutil.h"

#include <string.h>

#include "kernel/sim.h"
#include "models/fdm/fdm_vec.h"

#define AOCS_RPM_T (2.0 * M_PI / 60.0)

struct aocs_t {
    struct evlog *log;
    struct sim_core *c;
};

static inline void at_build_scenario(struct aocs_t *t, const char *scenario)
{
    char err[512];
    t->log = malloc(sizeof(*t->log));
    assert_non_null(t->log);
    assert_int_equal(evlog_init(t->log, NULL, err, sizeof(err)), 0);
    const char *dd = getenv("ARTSS_DATA_DIR");
    t->c = sim_core_build(dd ? dd : ARTSS_DATA_DIR, scenario, t->log, err, sizeof(err));
    if (!t->c)
        fail_msg("%s", err);
}

static inline void at_build(struct aocs_t *t)
{
    at_build_scenario(t, "default");
}

static inline void at_free(struct aocs_t *t)
{
    sim_core_free(t->c);
    evlog_close(t->log);
    free(t->log);
}

static inline double at_get(struct aocs_t *t, const char *name)
{
    pool_id id = pool_find(&t->c->pool, name);
    if (id < 0)
        fail_msg("no pool entry %s", name);
    return pool_get(&t->c->pool, id);
}

static inline struct sim_model *at_model(struct aocs_t *t, const char *name)
{
    for (int i = 0; i < t->c->nmodels; i++)
        if (strcmp(t->c->models[i].def->name, name) == 0)
            return &t->c->models[i];
    fail_msg("no model %s", name);
    return NULL;
}

static inline struct model_ctx at_ctx(struct aocs_t *t, struct sim_model *m)
{
    struct model_ctx ctx = {.t_ns = t->c->t_ns,
                            .dt_ns = m->def->period_ns,
                            .pool = &t->c->pool,
                            .time = &t->c->epoch,
                            .log = t->log,
                            .seed = m->seed};
    return ctx;
}

/* A telecommand as tms.c routes it: handler by name, calibrated value. Returns the handler's rc. */
static inline int at_cmd(struct aocs_t *t, const char *model, const char *handler, double value)
{
    struct sim_model *m = at_model(t, model);
    int h = -1;
    for (int i = 0; i < m->def->ncommands; i++)
        if (strcmp(m->def->commands[i], handler) == 0)
            h = i;
    if (h < 0)
        fail_msg("%s has no handler %s", model, handler);
    struct model_cmd mc = {.handler = h,
                           .value = value,
                           .raw = value >= 0.0 && value < 4294967296.0 ? (uint32_t)value : 0u,
                           .mnemonic = handler};
    struct model_ctx ctx = at_ctx(t, m);
    char why[200] = "";
    int rc = m->def->command(m->state, m->params, m->io, &mc, &ctx, why, sizeof(why));
    if (rc != 0)
        printf("  %s.%s(%g) refused: %s\n", model, handler, value, why);
    return rc;
}

static inline void at_anomaly(struct aocs_t *t, const char *model, const char *name, bool inject,
                              const double *args)
{
    struct sim_model *m = at_model(t, model);
    int idx = -1;
    for (int i = 0; i < m->def->nanomalies; i++)
        if (strcmp(m->def->anomalies[i].name, name) == 0)
            idx = i;
    if (idx < 0)
        fail_msg("%s has no anomaly %s", model, name);
    struct model_ctx ctx = at_ctx(t, m);
    char why[200] = "";
    if (m->def->anomaly(m->state, m->params, idx, inject, args, &ctx, why, sizeof(why)) != 0)
        fail_msg("anomaly %s.%s: %s", model, name, why);
}

static inline void at_run(struct aocs_t *t, double seconds)
{
    int64_t n = (int64_t)llround(seconds * 100.0);
    for (int64_t i = 0; i < n; i++)
        sim_core_tick(t->c, t->log);
}

struct at_range {
    double lo, hi;
};

static inline void ar_reset(struct at_range *r)
{
    r->lo = 1e300;
    r->hi = -1e300;
}

static inline void ar_add(struct at_range *r, double v)
{
    r->lo = fmin(r->lo, v);
    r->hi = fmax(r->hi, v);
}

static inline double ar_abs(const struct at_range *r)
{
    return fmax(fabs(r->lo), fabs(r->hi));
}

/* The spacecraft's total angular momentum (FDM.H_B_*, body axes) in inertial axes. */
static inline void at_h_inertial(struct aocs_t *t, double hi[3])
{
    static const char *const n[3] = {"FDM.H_B_X", "FDM.H_B_Y", "FDM.H_B_Z"};
    double hb[3], q[4], a[3][3];
    for (int i = 0; i < 3; i++)
        hb[i] = at_get(t, n[i]);
    q[0] = at_get(t, "FDM.Q0"), q[1] = at_get(t, "FDM.Q1"), q[2] = at_get(t, "FDM.Q2"),
    q[3] = at_get(t, "FDM.Q3");
    q_to_dcm(q, a);
    m3t_mul_v(a, hb, hi);
}

#endif

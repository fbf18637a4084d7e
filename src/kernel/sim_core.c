/* Building a spacecraft instance from its configuration (models, pool, bindings, initial state),
 * and the multi-rate tick that runs its models. */
#include "kernel/sim.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/yamlload.h"
#include "kernel/rng.h"
#include "kernel/sim_bind.h"
#include "models/registry.h"
#include "tmtc/tms.h"

#define KERNEL_PERIOD_TICKS 25 /* the kernel's own pool entries: every 250 ms */

/* FNV-1a, so that a model's noise seed depends on its name, not on its place in the table. */
static uint64_t name_hash(const char *s)
{
    uint64_t h = 1469598103934665603ULL;
    for (; *s != '\0'; s++) {
        h ^= (unsigned char)*s;
        h *= 1099511628211ULL;
    }
    return h;
}

static struct model_ctx ctx_for(struct sim_core *c, const struct sim_model *m, struct evlog *log)
{
    struct model_ctx ctx = {
        .t_ns = c->t_ns,
        .dt_ns = m->def->period_ns,
        .pool = &c->pool,
        .time = &c->epoch,
        .log = log,
        .sc = sim_core_log_name(c),
        .seed = m->seed,
    };
    return ctx;
}

/* Creates the instances of N models with their parameter and initial-condition sections (NULL:
 * zeroed memory), and lays their states out in one arena. */
static int instantiate(struct sim_core *c, const struct model_def *const *defs, void *const *params,
                       void *const *inits, int n, uint64_t seed, char *err, size_t errlen)
{
    size_t arena = 0;
    for (int k = 0; k < n; k++) {
        const struct model_def *d = defs[k];
        if (d->period_ns <= 0 || d->period_ns % MODEL_TICK_NS != 0) {
            snprintf(err, errlen, "model '%s': period %lld ns is not a multiple of the 10 ms tick",
                     d->name, (long long)d->period_ns);
            return -1;
        }
        struct sim_model *m = &c->models[c->nmodels++];
        m->def = d;
        m->period_ticks = d->period_ns / MODEL_TICK_NS;
        m->seed = seed ^ name_hash(d->name);
        m->params = params[k];
        if (m->params == NULL) {
            m->params = calloc(1, d->params_size > 0 ? d->params_size : 1);
            m->params_owned = true;
        }
        m->init = inits[k];
        if (m->init == NULL) {
            m->init = calloc(1, d->init_size > 0 ? d->init_size : 1);
            m->init_owned = true;
        }
        m->io = calloc(1, d->io_size > 0 ? d->io_size : 1);
        if (m->params == NULL || m->init == NULL || m->io == NULL) {
            snprintf(err, errlen, "out of memory instantiating model '%s'", d->name);
            return -1;
        }
        arena += (d->state_size + 15) & ~(size_t)15;
    }
    /* All model states in one block: saving the simulation is copying it. */
    c->state_bytes = arena;
    c->state_arena = calloc(1, arena > 0 ? arena : 1);
    if (c->state_arena == NULL) {
        snprintf(err, errlen, "out of memory for model states (%zu bytes)", arena);
        return -1;
    }
    size_t off = 0;
    for (int i = 0; i < c->nmodels; i++) {
        c->models[i].state = c->state_arena + off;
        off += (c->models[i].def->state_size + 15) & ~(size_t)15;
    }
    return 0;
}

/* The enabled registry models, in registry order, with their sections from the files. */
static int instantiate_from_cfg(struct sim_core *c, char *err, size_t errlen)
{
    int n, k = 0;
    const struct model_def *const *reg = registry_models(&n);
    const struct model_def *defs[SIM_MAX_MODELS];
    void *params[SIM_MAX_MODELS], *inits[SIM_MAX_MODELS];
    for (int r = 0; r < n && k < SIM_MAX_MODELS; r++) {
        if (!c->cfg.enabled[r])
            continue;
        defs[k] = reg[r];
        params[k] = c->cfg.sc->sections[r];
        inits[k] = c->cfg.scen->initial != NULL ? c->cfg.scen->initial[r] : NULL;
        k++;
    }
    return instantiate(c, defs, params, inits, k, c->cfg.scen->seed, err, errlen);
}

static int prepare_models(struct sim_core *c, char *err, size_t errlen)
{
    for (int i = 0; i < c->nmodels; i++) {
        struct sim_model *m = &c->models[i];
        if (m->def->prepare == NULL)
            continue;
        char why[300] = "";
        if (m->def->prepare(m->params, c->cfg.data_dir, why, sizeof(why)) != 0) {
            snprintf(err, errlen, "%s: %s: %s", c->cfg.spacecraft_path, m->def->name, why);
            return -1;
        }
        m->prepared = true;
    }
    return 0;
}

static int setup_models(struct sim_core *c, char *err, size_t errlen)
{
    struct model_setup *s = malloc(sizeof(*s));
    if (s == NULL) {
        snprintf(err, errlen, "out of memory binding models");
        return -1;
    }
    bind_begin(s, &c->pool);
    s->model = "kernel";
    model_out(s, &c->kio.time_s, "SIM.TIME", "s");
    model_out(s, &c->kio.speed, "SIM.SPEED", "");
    model_out(s, &c->kio.load, "SIM.LOAD", "%");
    model_out(s, &c->kio.ticks, "SIM.TICKS", "");
    int rc = 0;
    for (int i = 0; i < c->nmodels && rc == 0; i++) {
        struct sim_model *m = &c->models[i];
        s->model = m->def->name;
        if (m->def->setup != NULL && m->def->setup(m->io, m->params, s) != 0 && !s->failed)
            snprintf(s->err, sizeof(s->err), "model '%s': setup failed", m->def->name);
        rc = s->failed ? -1 : 0;
    }
    if (rc == 0 && c->tms != NULL)
        rc = tms_define(c->tms, s);
    if (rc == 0)
        rc = bind_resolve(s);
    if (rc == 0) { /* valid from the epoch on, not only after the first 250 ms */
        pool_put(&c->pool, c->kio.time_s, 0.0, 0);
        pool_put(&c->pool, c->kio.speed, 0.0, 0);
        pool_put(&c->pool, c->kio.load, 0.0, 0);
        pool_put(&c->pool, c->kio.ticks, 0.0, 0);
    }
    if (rc != 0)
        snprintf(err, errlen, "%s: %s", c->cfg.spacecraft_path, s->err);
    free(s);
    return rc;
}

static int reset_models(struct sim_core *c, struct evlog *log, char *err, size_t errlen)
{
    for (int i = 0; i < c->nmodels; i++) {
        struct sim_model *m = &c->models[i];
        if (m->def->reset == NULL)
            continue;
        struct model_ctx ctx = ctx_for(c, m, log);
        char why[300] = "";
        if (m->def->reset(m->state, m->params, m->init, m->io, &ctx, why, sizeof(why)) != 0) {
            snprintf(err, errlen, "%s: initial.%s: %s", c->cfg.scenario_path, m->def->name, why);
            return -1;
        }
    }
    return 0;
}

struct sim_core *sim_core_build(const char *data_dir, const char *scenario, struct evlog *log,
                                char *err, size_t errlen)
{
    return sim_core_build_at(data_dir, scenario, 0, NULL, log, err, errlen);
}

/* A fleet member's spacecraft id and APID offset (docs/fleet.md, shared ports). */
static int identity(struct sim_core *c, char *err, size_t errlen)
{
    if (c->tms == NULL || (!c->cfg.has_scid && c->cfg.apid_offset == 0))
        return 0;
    char why[240];
    if (tms_identity(c->tms, c->cfg.has_scid, c->cfg.scid, c->cfg.apid_offset, why, sizeof(why)) !=
        0) {
        char kp[48];
        snprintf(kp, sizeof(kp), "fleet[%d].apid_offset", c->cfg.member);
        return yl_fail(err, errlen, c->cfg.scenario_path, kp, "%s", why);
    }
    return 0;
}

struct sim_core *sim_core_build_at(const char *data_dir, const char *scenario, int member,
                                   const struct cfg_overrides *ov, struct evlog *log, char *err,
                                   size_t errlen)
{
    struct sim_core *c = calloc(1, sizeof(*c));
    if (c == NULL) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (cfg_load_at(&c->cfg, data_dir, scenario, member, ov, err, errlen) != 0) {
        free(c);
        return NULL;
    }
    c->phase = c->cfg.phase_ms * 1000000LL / MODEL_TICK_NS;
    char why[200];
    if (simtime_parse_utc(c->cfg.scen->epoch, c->cfg.scen->ut1_utc, &c->epoch, why, sizeof(why)) !=
        0) {
        snprintf(err, errlen, "%s: epoch: %s", c->cfg.scenario_path, why);
        goto fail;
    }
    pool_clear(&c->pool);
    if (instantiate_from_cfg(c, err, errlen) != 0 || prepare_models(c, err, errlen) != 0 ||
        tms_load(c->cfg.spacecraft_dir, c->cfg.scen->link, &c->tms, err, errlen) != 0 ||
        identity(c, err, errlen) != 0 || setup_models(c, err, errlen) != 0 ||
        (c->tms != NULL && tms_bind(c->tms, c, err, errlen) != 0) ||
        reset_models(c, log, err, errlen) != 0)
        goto fail;
    return c;
fail:
    sim_core_free(c);
    return NULL;
}

struct sim_core *sim_core_from_defs(const struct model_def *const *defs, int n, const char *epoch,
                                    uint64_t seed, struct evlog *log, char *err, size_t errlen)
{
    struct sim_core *c = calloc(1, sizeof(*c));
    if (c == NULL || n > SIM_MAX_MODELS) {
        snprintf(err, errlen, c == NULL ? "out of memory" : "too many models");
        free(c);
        return NULL;
    }
    void *none[SIM_MAX_MODELS] = {NULL};
    pool_clear(&c->pool);
    if (simtime_parse_utc(epoch, 0.0, &c->epoch, err, errlen) != 0 ||
        instantiate(c, defs, none, none, n, seed, err, errlen) != 0 ||
        setup_models(c, err, errlen) != 0 || reset_models(c, log, err, errlen) != 0) {
        sim_core_free(c);
        return NULL;
    }
    return c;
}

void sim_core_free(struct sim_core *c)
{
    if (c == NULL)
        return;
    for (int i = 0; i < c->nmodels; i++) {
        struct sim_model *m = &c->models[i];
        if (m->prepared && m->def->release != NULL)
            m->def->release(m->params);
        if (m->params_owned)
            free(m->params);
        if (m->init_owned)
            free(m->init);
        free(m->io);
    }
    free(c->state_arena);
    tms_free(c->tms);
    cfg_free(&c->cfg);
    free(c);
}

/* A model whose state went bad would spread NaN through the pool into telemetry and the other
 * models: this spacecraft stops, said once in the log, and nothing else of the fleet is touched
 * (the cores share nothing). The check only reads, so a healthy run stays bit-identical. */
static void health(struct sim_core *c, struct evlog *log)
{
    for (int i = 0; i < c->nmodels; i++) {
        const struct sim_model *m = &c->models[i];
        char why[200];
        if (m->def->state_ok == NULL ||
            m->def->state_ok(m->state, m->params, why, sizeof(why)) == 0)
            continue;
        c->halted = true;
        c->halt_model = i;
        evlog_add(log, c->t_ns, EV_ERROR, "kernel", NULL,
                  "spacecraft %s halted: model %s: %s; its models and telemetry stop, the rest of "
                  "the fleet runs on (init %s: restarts it alone; restore or init resumes all)",
                  c->cfg.sc_name[0] != '\0' ? c->cfg.sc_name : "(unnamed)", m->def->name, why,
                  c->cfg.sc_name[0] != '\0' ? c->cfg.sc_name : "NAME");
        return;
    }
}

void sim_core_tick(struct sim_core *c, struct evlog *log)
{
    c->tick++;
    c->t_ns = c->tick * MODEL_TICK_NS;
    /* The kernel's clock entries first, so that what this tick telemeters carries this tick's
     * time (SIM.SPEED and SIM.LOAD describe the last interval and follow it: sim_run.c). */
    if (c->tick % 25 == 0) {
        pool_put(&c->pool, c->kio.time_s, NS_TO_S(c->t_ns), c->t_ns);
        pool_put(&c->pool, c->kio.ticks, (double)c->tick, c->t_ns);
    }
    if (c->halted)
        return;
    for (int i = 0; i < c->nmodels; i++) {
        struct sim_model *m = &c->models[i];
        if (!sim_core_due(c, m->period_ticks))
            continue;
        struct model_ctx ctx = ctx_for(c, m, log);
        m->def->step(m->state, m->params, m->io, &ctx);
        m->runs++;
    }
    /* Before the TM/TC service: a state found bad is not formatted into telemetry. */
    if (sim_core_due(c, SIM_HEALTH_TICKS)) /* spread over the ticks in a fleet, as the models */
        health(c, log);
    if (c->tms != NULL && !c->halted)
        tms_tick(c->tms, c, log);
}

/* The test models of probe_model.h. */
#include "probe_model.h"

#include <stdio.h>
#include <string.h>

static int setup(void *io, const void *params, struct model_setup *s, const char *prefix)
{
    (void)params;
    struct probe_io *p = io;
    char n[3][40];
    snprintf(n[0], sizeof(n[0]), "%s.LEVEL", prefix);
    snprintf(n[1], sizeof(n[1]), "%s.NOISE", prefix);
    snprintf(n[2], sizeof(n[2]), "%s.BIAS", prefix);
    return model_out(s, &p->level, n[0], "V") | model_out(s, &p->noise, n[1], "V") |
           model_out(s, &p->bias, n[2], "V");
}

static int setup1(void *io, const void *params, struct model_setup *s)
{
    return setup(io, params, s, "PROBE");
}

static int setup2(void *io, const void *params, struct model_setup *s)
{
    return setup(io, params, s, "PROBE2");
}

static int reset(void *state, const void *params, const void *init, const void *io,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    (void)params, (void)init, (void)io, (void)err, (void)errlen;
    struct probe_state *st = state;
    memset(st, 0, sizeof(*st));
    rng_seed(&st->rng, ctx->seed);
    return 0;
}

static void step(void *state, const void *params, const void *io, const struct model_ctx *ctx)
{
    (void)params;
    struct probe_state *st = state;
    const struct probe_io *p = io;
    if (!st->stuck)
        st->level += NS_TO_S(ctx->dt_ns);
    st->noise = rng_gauss(&st->rng);
    pool_put(ctx->pool, p->level, st->level + st->bias, ctx->t_ns);
    pool_put(ctx->pool, p->noise, st->noise, ctx->t_ns);
    pool_put(ctx->pool, p->bias, st->bias, ctx->t_ns);
}

static const struct model_anomaly_param bias_params[] = {{"offset", "V", 1.0, -10.0, 10.0}};
static const struct model_anomaly anomalies1[] = {
    {"stuck", "the level output freezes at its present value", NULL, 0},
    {"bias", "the level output reads OFFSET too high", bias_params, 1},
};
static const struct model_anomaly anomalies2[] = {
    {"stuck", "the level output freezes at its present value", NULL, 0},
};

static int anomaly(void *state, const void *params, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    (void)params, (void)ctx;
    struct probe_state *st = state;
    if (index == 0) {
        st->stuck = inject;
    } else if (index == 1) {
        if (inject && args[0] == 7.0) { /* a model may refuse a value for its own reasons */
            snprintf(why, whylen, "offset 7 is refused by the model");
            return -1;
        }
        st->bias = inject ? args[0] : 0.0;
    }
    return 0;
}

const struct model_def probe_model = {
    .name = "probe",
    .title = "test probe",
    .period_ns = MODEL_TICK_NS,
    .state_size = sizeof(struct probe_state),
    .io_size = sizeof(struct probe_io),
    .setup = setup1,
    .reset = reset,
    .step = step,
    .anomalies = anomalies1,
    .nanomalies = 2,
    .anomaly = anomaly,
};

const struct model_def probe2_model = {
    .name = "probe2",
    .title = "second test probe",
    .period_ns = 5 * MODEL_TICK_NS,
    .state_size = sizeof(struct probe_state),
    .io_size = sizeof(struct probe_io),
    .setup = setup2,
    .reset = reset,
    .step = step,
    .anomalies = anomalies2,
    .nanomalies = 1,
    .anomaly = anomaly,
};

/* ---- the test simulator ---- */
#include <stdlib.h>

#include "ctl/ctl_exec.h"
#include "kernel/sim.h"
#include "ops/ops.h"

struct sim *probe_sim(bool both)
{
    struct sim *s = calloc(1, sizeof(*s));
    char err[300];
    if (s == NULL || evlog_init(&s->log, NULL, err, sizeof(err)) != 0)
        return NULL;
    const struct model_def *defs[] = {&probe_model, &probe2_model};
    s->core = sim_core_from_defs(defs, both ? 2 : 1, "2027-03-15T00:00:00Z", 42, &s->log, err,
                                 sizeof(err));
    if (s->core == NULL) {
        fprintf(stderr, "probe_sim: %s\n", err);
        return NULL;
    }
    s->log.epoch = &s->core->epoch;
    pthread_mutex_init(&s->mu, NULL);
    pthread_cond_init(&s->wake, NULL);
    s->state = SIM_RUNNING;
    /* The unit tests' files live in directories of their own under /tmp. */
    snprintf(s->files_dir, sizeof(s->files_dir), "/tmp");
    if (ops_attach(s, false, err, sizeof(err)) != 0)
        return NULL;
    return s;
}

void probe_sim_free(struct sim *s)
{
    ops_detach(s);
    sim_destroy(s);
    free(s);
}

void probe_ticks(struct sim *s, int n)
{
    for (int i = 0; i < n; i++) {
        sim_core_tick(s->core, &s->log);
        s->tick_hook(s);
    }
}

int probe_cmd(struct sim *s, const char *line, char *reply, size_t len)
{
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    struct ctl_out out;
    ctl_out_init(&out);
    char err[600] = "";
    int rc = cl_parse(line, cmd, err, sizeof(err));
    if (rc == 0)
        rc = ctl_exec(s, cmd, "test", &out, err, sizeof(err));
    snprintf(reply, len, "%s", rc == 0 ? (out.sb.p != NULL ? out.sb.p : "") : err);
    ctl_out_free(&out);
    free(cmd);
    return rc;
}

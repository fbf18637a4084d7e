/* Rate measuring assemblies (paper IV.1.B): single-axis rate-integrating gyros on the roll (x)
 * and yaw (z) body axes. Each integrates the inertial body rate plus its drift and angle random
 * walk and emits quantised angle increments, counted here as a running pulse count that the ACE
 * differences. Powered by command; after switch-on the output is invalid for warmup_s and the
 * drift carries a transient that decays with warm_tau_s (why the paper wants the RMA on an hour
 * before a manoeuvre). Runs at the 250 ms subsystem rate. */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "kernel/rng.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"

struct rma_params {
    double quantum_deg;    /* angle per output pulse */
    double arw_deg_rts;    /* angle random walk [deg/sqrt(s)] */
    double drift_dph[2];   /* stable drift, roll and yaw [deg/h] */
    double warm_drift_dph; /* extra drift at switch-on, decaying */
    double warm_tau_s;
    double warmup_s; /* output invalid this long after switch-on */
    double power_w;  /* electrical draw of one gyro while on (spin motor, electronics) */
};

struct rma_io {
    pool_id w_b[3];
    pool_id count[2], on[2], ready[2], rate[2], power;
};

struct rma_state {
    struct rng rng;
    int on[2];
    double t_on_s[2];
    double angle_deg[2]; /* integrated, not yet emitted as pulses */
    double count[2];
    double step_dph[2]; /* anomaly: drift step */
};

static const char *const axis_name[2] = {"roll", "yaw"};

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t rma_fields[] = {
    CYAML_FIELD_FLOAT("quantum_deg", CYAML_FLAG_DEFAULT, struct rma_params, quantum_deg),
    CYAML_FIELD_FLOAT("arw_deg_rts", CYAML_FLAG_DEFAULT, struct rma_params, arw_deg_rts),
    CYAML_FIELD_SEQUENCE_FIXED("drift_dph", CYAML_FLAG_DEFAULT, struct rma_params, drift_dph,
                               &f64_entry, 2),
    CYAML_FIELD_FLOAT("warm_drift_dph", CYAML_FLAG_DEFAULT, struct rma_params, warm_drift_dph),
    CYAML_FIELD_FLOAT("warm_tau_s", CYAML_FLAG_DEFAULT, struct rma_params, warm_tau_s),
    CYAML_FIELD_FLOAT("warmup_s", CYAML_FLAG_DEFAULT, struct rma_params, warmup_s),
    AOCS_POWER_FIELD("power_w", struct rma_params, power_w),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct rma_params *p = pv;
    if (!aocs_range(p->quantum_deg, 1e-7, 0.1))
        AOCS_BAD("quantum_deg", "must be between 1e-7 and 0.1 deg");
    if (!aocs_range(p->arw_deg_rts, 0.0, 0.1))
        AOCS_BAD("arw_deg_rts", "must be between 0 and 0.1 deg/sqrt(s)");
    for (int i = 0; i < 2; i++)
        if (!aocs_range(p->drift_dph[i], -100.0, 100.0))
            AOCS_BAD("drift_dph", "drifts must be within +-100 deg/h");
    if (!aocs_range(p->warm_drift_dph, -100.0, 100.0))
        AOCS_BAD("warm_drift_dph", "must be within +-100 deg/h");
    if (!aocs_range(p->warm_tau_s, 1.0, 1e5) || !aocs_range(p->warmup_s, 0.0, 1e4))
        AOCS_BAD("warm_tau_s", "warm_tau_s 1..1e5 s, warmup_s 0..1e4 s");
    if (!aocs_range(p->power_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("power_w", "must be 0 to %g W", AOCS_POWER_W_MAX);
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct rma_io *io = iov;
    (void)pv;
    int rc = aocs_in3(s, io->w_b, "FDM.W_B");
    rc |= model_out(s, &io->count[0], "RMA.ROLL_COUNT", "");
    rc |= model_out(s, &io->count[1], "RMA.YAW_COUNT", "");
    rc |= model_out(s, &io->on[0], "RMA.ROLL_ON", "");
    rc |= model_out(s, &io->on[1], "RMA.YAW_ON", "");
    rc |= model_out(s, &io->power, "RMA.POWER", "W");
    rc |= model_out(s, &io->ready[0], "RMA.ROLL_READY", "");
    rc |= model_out(s, &io->ready[1], "RMA.YAW_READY", "");
    rc |= model_out(s, &io->rate[0], "RMA.ROLL_RATE", "deg/s");
    rc |= model_out(s, &io->rate[1], "RMA.YAW_RATE", "deg/s");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct rma_state *st = sv;
    (void)pv, (void)iv, (void)iov, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    rng_seed(&st->rng, ctx->seed);
    return 0; /* both gyros off: they are switched on for a manoeuvre */
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct rma_state *st = sv;
    const struct rma_params *p = pv;
    const struct rma_io *io = iov;
    struct pool *pool = ctx->pool;
    double dt = NS_TO_S(ctx->dt_ns);
    static const int axis[2] = {0, 2};
    for (int k = 0; k < 2; k++) {
        double before = st->count[k];
        if (st->on[k]) {
            st->t_on_s[k] += dt;
            double drift = p->drift_dph[k] + st->step_dph[k] +
                           p->warm_drift_dph * exp(-st->t_on_s[k] / p->warm_tau_s);
            double w = pool_get(pool, io->w_b[axis[k]]);
            st->angle_deg[k] +=
                (w + drift / 3600.0) * dt + p->arw_deg_rts * sqrt(dt) * rng_gauss(&st->rng);
            /* Whole quanta leave as pulses; the remainder stays in the integrator. */
            double n = trunc(st->angle_deg[k] / p->quantum_deg);
            st->count[k] += n;
            st->angle_deg[k] -= n * p->quantum_deg;
        }
        int ready = st->on[k] && st->t_on_s[k] >= p->warmup_s;
        pool_put(pool, io->count[k], st->count[k], ctx->t_ns);
        pool_put(pool, io->on[k], st->on[k], ctx->t_ns);
        pool_put(pool, io->ready[k], ready, ctx->t_ns);
        pool_put(pool, io->rate[k], (st->count[k] - before) * p->quantum_deg / dt, ctx->t_ns);
    }
    pool_put(pool, io->power, (st->on[0] + st->on[1]) * p->power_w, ctx->t_ns);
}

static const char *const rma_commands[] = {"roll_power", "yaw_power"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct rma_state *st = sv;
    (void)pv, (void)iov;
    if (cmd->handler < 0 || cmd->handler > 1)
        AOCS_WHY("rma has no handler %d", cmd->handler);
    int k = cmd->handler, on = cmd->value != 0.0;
    if (on && !st->on[k]) {
        st->t_on_s[k] = 0.0;
        st->angle_deg[k] = 0.0;
        st->count[k] = 0.0;
    }
    st->on[k] = on;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "rma", NULL, "%s RMA %s", axis_name[k],
                 on ? "on (warming up)" : "off");
    return 0;
}

static const struct model_anomaly_param drift_args[] = {{"axis", "0 roll, 1 yaw", 0, 0, 1},
                                                        {"step_dph", "deg/h", 1.0, -50, 50}};
static const struct model_anomaly rma_anomalies[] = {
    {"drift_step", "gyro drift rate steps by step_dph on one axis", drift_args, 2},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct rma_state *st = sv;
    (void)pv;
    if (index != 0)
        AOCS_WHY("rma has no anomaly %d", index);
    int k = args && args[0] >= 0.5 ? 1 : 0;
    if (inject)
        st->step_dph[k] = args[1];
    else
        st->step_dph[0] = st->step_dph[1] = 0.0;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "rma", NULL,
                 "anomaly drift_step %s (%s)", inject ? "injected" : "cleared",
                 inject ? axis_name[k] : "both axes");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct rma_state *st = state;
    MC_REQUIRE(MC_IN(st->on, 0, 1), "power flags out of range");
    MC_REQUIRE(MC_FINITE(st->t_on_s) && MC_FINITE(st->angle_deg) && MC_FINITE(st->count) &&
                   MC_FINITE(st->step_dph),
               "gyro state not finite");
    (void)params;
    return 0;
}

const struct model_def rma_model = {
    .name = "rma",
    .title = "Rate measuring assemblies: roll and yaw rate-integrating gyros",
    .period_ns = MS_TO_NS(250),
    .params_size = sizeof(struct rma_params),
    .params_fields = rma_fields,
    .check_params = check,
    .state_size = sizeof(struct rma_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct rma_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = rma_commands,
    .ncommands = 2,
    .command = command,
    .anomalies = rma_anomalies,
    .nanomalies = 1,
    .anomaly = anomaly,
};

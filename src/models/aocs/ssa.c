/* Sun sensor assembly (paper IV.1.B), redundant heads A and B, for the spinning transfer orbit:
 * the Sun's angle to the spin axis and the sun pulse, emitted when the Sun crosses the sensor's
 * slit plane (which contains the spin axis) as the body spins; the pulse time is interpolated
 * inside the 10 ms tick from the Sun's azimuth change, the spin period is the time between
 * pulses. Runs every 10 ms (at 60 rpm the Sun moves 3.6 deg per tick). */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "kernel/rng.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"
#include "models/fdm/fdm_vec.h"

struct ssa_params {
    double spin_axis[3], ref_axis[3]; /* body; ref_axis: azimuth 0, perpendicular to spin */
    double slit_azimuth_deg[2];       /* heads A and B */
    double fov_deg;                   /* Sun seen within +-fov_deg of the spin-normal plane */
    double noise_deg;                 /* sun angle, 1 sigma */
    double power_w;                   /* both heads' electronics: the SSA has no power switch */
};

struct ssa_io {
    pool_id sun[3];
    pool_id angle, pulse_t, period, valid, head, power;
};

struct ssa_state {
    struct rng rng;
    int head, failed[2], have_prev;
    double prev_rel_deg;
    double last_pulse_s, period_s;
};

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t ssa_fields[] = {
    CYAML_FIELD_SEQUENCE_FIXED("spin_axis", CYAML_FLAG_DEFAULT, struct ssa_params, spin_axis,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("ref_axis", CYAML_FLAG_DEFAULT, struct ssa_params, ref_axis,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("slit_azimuth_deg", CYAML_FLAG_DEFAULT, struct ssa_params,
                               slit_azimuth_deg, &f64_entry, 2),
    CYAML_FIELD_FLOAT("fov_deg", CYAML_FLAG_DEFAULT, struct ssa_params, fov_deg),
    CYAML_FIELD_FLOAT("noise_deg", CYAML_FLAG_DEFAULT, struct ssa_params, noise_deg),
    AOCS_POWER_FIELD("power_w", struct ssa_params, power_w),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct ssa_params *p = pv;
    if (v3_norm(p->spin_axis) < 1e-6 || v3_norm(p->ref_axis) < 1e-6)
        AOCS_BAD("spin_axis", "spin_axis and ref_axis must be non-zero");
    double s[3], r[3];
    v3_unit(p->spin_axis, s);
    v3_unit(p->ref_axis, r);
    if (fabs(v3_dot(s, r)) > 1e-3)
        AOCS_BAD("ref_axis", "must be perpendicular to spin_axis");
    if (!aocs_range(p->fov_deg, 1.0, 90.0) || !aocs_range(p->noise_deg, 0.0, 5.0))
        AOCS_BAD("fov_deg", "fov_deg 1..90, noise_deg 0..5");
    if (!aocs_range(p->power_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("power_w", "must be 0 to %g W", AOCS_POWER_W_MAX);
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct ssa_io *io = iov;
    (void)pv;
    int rc = aocs_in3(s, io->sun, "FDM.SUN_B");
    rc |= model_out(s, &io->angle, "SSA.SUN_ANGLE", "deg");
    rc |= model_out(s, &io->pulse_t, "SSA.PULSE_TIME", "s");
    rc |= model_out(s, &io->period, "SSA.SPIN_PERIOD", "s");
    rc |= model_out(s, &io->valid, "SSA.VALID", "");
    rc |= model_out(s, &io->head, "SSA.HEAD", "");
    rc |= model_out(s, &io->power, "SSA.POWER", "W");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct ssa_state *st = sv;
    (void)pv, (void)iv, (void)iov, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    rng_seed(&st->rng, ctx->seed);
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct ssa_state *st = sv;
    const struct ssa_params *p = pv;
    const struct ssa_io *io = iov;
    struct pool *pool = ctx->pool;
    double u[3], s[3], r[3], t3[3];
    aocs_get3(pool, io->sun, u);
    v3_unit(p->spin_axis, s);
    v3_unit(p->ref_axis, r);
    v3_cross(s, r, t3);
    double c = aocs_clamp(v3_dot(u, s), -1.0, 1.0);
    double angle = acos(c) / AOCS_DEG;
    double az = atan2(v3_dot(u, t3), v3_dot(u, r)) / AOCS_DEG;
    int ok = !st->failed[st->head] && fabs(angle - 90.0) <= p->fov_deg;
    /* Sun azimuth relative to the slit, wrapped to (-180, 180]; a pulse when it passes zero. */
    double rel = remainder(az - p->slit_azimuth_deg[st->head], 360.0);
    double now = NS_TO_S(ctx->t_ns), dt = NS_TO_S(ctx->dt_ns);
    if (ok && st->have_prev && fabs(rel - st->prev_rel_deg) < 180.0 &&
        ((st->prev_rel_deg > 0.0 && rel <= 0.0) || (st->prev_rel_deg < 0.0 && rel >= 0.0))) {
        double f = st->prev_rel_deg / (st->prev_rel_deg - rel);
        double tp = now - dt + f * dt;
        if (st->last_pulse_s > 0.0)
            st->period_s = tp - st->last_pulse_s;
        st->last_pulse_s = tp;
    }
    st->prev_rel_deg = rel;
    st->have_prev = 1;
    pool_put(pool, io->angle, ok ? angle + p->noise_deg * rng_gauss(&st->rng) : 0.0, ctx->t_ns);
    pool_put(pool, io->pulse_t, st->last_pulse_s, ctx->t_ns);
    pool_put(pool, io->period, st->period_s, ctx->t_ns);
    pool_put(pool, io->valid, ok, ctx->t_ns);
    pool_put(pool, io->head, st->head, ctx->t_ns);
    pool_put(pool, io->power, p->power_w, ctx->t_ns);
}

static const char *const ssa_commands[] = {"select"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct ssa_state *st = sv;
    (void)pv, (void)iov, (void)ctx;
    if (cmd->handler != 0 || (cmd->value != 0.0 && cmd->value != 1.0))
        AOCS_WHY("head %g: 0 (A) or 1 (B)", cmd->value);
    st->head = (int)cmd->value;
    st->have_prev = 0;
    st->last_pulse_s = st->period_s = 0.0; /* a new slit: the period needs two of its pulses */
    return 0;
}

static const struct model_anomaly_param head_arg[] = {{"head", "0 A, 1 B", 0, 0, 1}};
static const struct model_anomaly ssa_anomalies[] = {
    {"head_failure", "sun sensor head gives no output (switch to the other head)", head_arg, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct ssa_state *st = sv;
    (void)pv;
    if (index != 0)
        AOCS_WHY("ssa has no anomaly %d", index);
    int h = args && args[0] >= 0.5 ? 1 : 0;
    if (!inject && !args)
        st->failed[0] = st->failed[1] = 0;
    else
        st->failed[h] = inject;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "ssa", NULL, "anomaly head_failure %s",
                 inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct ssa_state *st = state;
    MC_REQUIRE(MC_IN(st->head, 0, 1) && MC_IN(st->failed, 0, 1) && MC_IN(st->have_prev, 0, 1),
               "head or flags out of range");
    MC_REQUIRE(MC_FINITE(st->prev_rel_deg) && MC_FINITE(st->last_pulse_s) &&
                   MC_FINITE(st->period_s),
               "sensor state not finite");
    (void)params;
    return 0;
}

const struct model_def ssa_model = {
    .name = "ssa",
    .title = "Sun sensor assembly: sun angle and sun pulse (transfer orbit)",
    .period_ns = MODEL_TICK_NS,
    .params_size = sizeof(struct ssa_params),
    .params_fields = ssa_fields,
    .check_params = check,
    .state_size = sizeof(struct ssa_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct ssa_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = ssa_commands,
    .ncommands = 1,
    .command = command,
    .anomalies = ssa_anomalies,
    .nanomalies = 1,
    .anomaly = anomaly,
};

/* Roll/yaw torquer (paper IV.1.D, eq. 6): an electromagnet whose dipole has the polarity of the
 * applied voltage and a constant magnitude (constant torque capacity). The FDM forms
 * T = M x B with B from IGRF (its dipole_inputs). Commanded by the ACE (polarity -1/0/+1 every
 * 250 ms) or from the ground. Runs at the 250 ms subsystem rate. */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"
#include "models/fdm/fdm_vec.h"

struct ryt_params {
    double dipole_am2;
    double dipole_axis[3]; /* body axes, positive polarity */
    double power_w;        /* drive electronics while on */
    double coil_w;         /* extra while the coil is energised (polarity +-1) */
};

struct ryt_io {
    pool_id ace_cmd;
    pool_id dipole[3], on, polarity, mode, power;
};

struct ryt_state {
    int on;
    int ground; /* 1: ground polarity, ACE ignored */
    int gnd_polarity;
    int stuck; /* anomaly: 0 none, else the stuck polarity */
};

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t ryt_fields[] = {
    CYAML_FIELD_FLOAT("dipole_am2", CYAML_FLAG_DEFAULT, struct ryt_params, dipole_am2),
    CYAML_FIELD_SEQUENCE_FIXED("dipole_axis", CYAML_FLAG_DEFAULT, struct ryt_params, dipole_axis,
                               &f64_entry, 3),
    AOCS_POWER_FIELD("power_w", struct ryt_params, power_w),
    AOCS_POWER_FIELD("coil_w", struct ryt_params, coil_w), CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct ryt_params *p = pv;
    if (!aocs_range(p->dipole_am2, 0.0, 2000.0))
        AOCS_BAD("dipole_am2", "must be between 0 and 2000 A m^2");
    if (v3_norm(p->dipole_axis) < 1e-6)
        AOCS_BAD("dipole_axis", "must be a non-zero vector");
    if (!aocs_range(p->power_w, 0.0, AOCS_POWER_W_MAX) ||
        !aocs_range(p->coil_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("power_w", "power_w and coil_w must be 0 to %g W", AOCS_POWER_W_MAX);
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct ryt_io *io = iov;
    (void)pv;
    int rc = model_in(s, &io->ace_cmd, "ACE.RYT_CMD");
    rc |= aocs_out3(s, io->dipole, "RYT.DIPOLE_B", "A m^2");
    rc |= model_out(s, &io->on, "RYT.ON", "");
    rc |= model_out(s, &io->polarity, "RYT.POLARITY", "");
    rc |= model_out(s, &io->mode, "RYT.MODE", "");
    rc |= model_out(s, &io->power, "RYT.POWER", "W");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct ryt_state *st = sv;
    (void)pv, (void)iv, (void)iov, (void)ctx, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    st->on = 1;
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct ryt_state *st = sv;
    const struct ryt_params *p = pv;
    const struct ryt_io *io = iov;
    double c = st->ground ? st->gnd_polarity : pool_get(ctx->pool, io->ace_cmd);
    int pol = !st->on ? 0 : (c > 0.5 ? 1 : (c < -0.5 ? -1 : 0));
    if (pol != 0 && st->stuck)
        pol = st->stuck; /* the polarity relay no longer changes over */
    double u[3], m[3];
    v3_unit(p->dipole_axis, u);
    v3_scale(u, pol * p->dipole_am2, m);
    aocs_put3(ctx->pool, io->dipole, m, ctx->t_ns);
    pool_put(ctx->pool, io->on, st->on, ctx->t_ns);
    pool_put(ctx->pool, io->polarity, pol, ctx->t_ns);
    pool_put(ctx->pool, io->mode, st->ground, ctx->t_ns);
    pool_put(ctx->pool, io->power, st->on ? p->power_w + (pol != 0 ? p->coil_w : 0.0) : 0.0,
             ctx->t_ns);
}

static const char *const ryt_commands[] = {"power", "mode", "polarity"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct ryt_state *st = sv;
    (void)pv, (void)iov, (void)ctx;
    double v = cmd->value;
    switch (cmd->handler) {
    case 0:
        st->on = v != 0.0;
        break;
    case 1:
        st->ground = v != 0.0;
        break;
    case 2:
        if (v != -1.0 && v != 0.0 && v != 1.0)
            AOCS_WHY("polarity %g: -1, 0 (off) or +1", v);
        st->gnd_polarity = (int)v;
        break;
    default:
        AOCS_WHY("ryt has no handler %d", cmd->handler);
    }
    return 0;
}

static const struct model_anomaly_param stuck_args[] = {{"polarity", "-1 or +1", 1, -1, 1}};
static const struct model_anomaly ryt_anomalies[] = {
    {"polarity_stuck", "polarity relay stuck: energised dipole always of this polarity", stuck_args,
     1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct ryt_state *st = sv;
    (void)pv;
    if (index != 0)
        AOCS_WHY("ryt has no anomaly %d", index);
    st->stuck = inject ? (args[0] < 0.0 ? -1 : 1) : 0;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "ryt", NULL, "anomaly polarity_stuck %s",
                 inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct ryt_state *st = state;
    MC_REQUIRE(MC_IN(st->on, 0, 1) && MC_IN(st->ground, 0, 1) && MC_IN(st->gnd_polarity, -1, 1) &&
                   MC_IN(st->stuck, -1, 1),
               "torquer flags or polarity out of range");
    (void)params;
    return 0;
}

const struct model_def ryt_model = {
    .name = "ryt",
    .title = "Roll/yaw torquer: commanded-polarity magnetic dipole",
    .period_ns = MS_TO_NS(250),
    .params_size = sizeof(struct ryt_params),
    .params_fields = ryt_fields,
    .check_params = check,
    .state_size = sizeof(struct ryt_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct ryt_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = ryt_commands,
    .ncommands = 3,
    .command = command,
    .anomalies = ryt_anomalies,
    .nanomalies = 1,
    .anomaly = anomaly,
};

/* Apogee kick motor (paper IV.1.D): a solid motor fired once in transfer orbit. Constant thrust
 * for burn_s once armed and fired, mass flow thrust / (Isp g0), the thrust line tilted by
 * misalignment_deg from its nominal direction and offset from the centre of mass by lever_m, so
 * the burn also gives the misalignment torque the ACE must live with. Every 10 ms (the burn's
 * start and end fall on ticks, as the FDM honours thrust on/off). */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"
#include "models/fdm/fdm_vec.h"

#define G0 9.80665

struct akm_params {
    double thrust_n, burn_s, isp_s;
    double direction[3];     /* nominal thrust direction on the spacecraft, body */
    double misalignment_deg; /* tilt of the thrust line ... */
    double misalign_axis[3]; /* ... about this body axis */
    double lever_m[3];       /* thrust line offset from the centre of mass */
    double propellant_kg;    /* 0: spent (on station) */
};

struct akm_io {
    pool_id force[3], torque[3], mdot, state, burn_t;
};

enum { AKM_SAFE = 0, AKM_ARMED = 1, AKM_BURNING = 2, AKM_SPENT = 3 };

struct akm_state {
    int state;
    double burn_t_s, left_kg;
    double f_b[3], t_b[3];
};

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t akm_fields[] = {
    CYAML_FIELD_FLOAT("thrust_n", CYAML_FLAG_DEFAULT, struct akm_params, thrust_n),
    CYAML_FIELD_FLOAT("burn_s", CYAML_FLAG_DEFAULT, struct akm_params, burn_s),
    CYAML_FIELD_FLOAT("isp_s", CYAML_FLAG_DEFAULT, struct akm_params, isp_s),
    CYAML_FIELD_SEQUENCE_FIXED("direction", CYAML_FLAG_DEFAULT, struct akm_params, direction,
                               &f64_entry, 3),
    CYAML_FIELD_FLOAT("misalignment_deg", CYAML_FLAG_DEFAULT, struct akm_params, misalignment_deg),
    CYAML_FIELD_SEQUENCE_FIXED("misalign_axis", CYAML_FLAG_DEFAULT, struct akm_params,
                               misalign_axis, &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("lever_m", CYAML_FLAG_DEFAULT, struct akm_params, lever_m,
                               &f64_entry, 3),
    CYAML_FIELD_FLOAT("propellant_kg", CYAML_FLAG_DEFAULT, struct akm_params, propellant_kg),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct akm_params *p = pv;
    if (!aocs_range(p->thrust_n, 0.0, 1e5) || !aocs_range(p->burn_s, 0.0, 1000.0) ||
        !aocs_range(p->isp_s, 100.0, 400.0))
        AOCS_BAD("thrust_n", "thrust_n 0..1e5 N, burn_s 0..1000 s, isp_s 100..400 s");
    if (v3_norm(p->direction) < 1e-6 || v3_norm(p->misalign_axis) < 1e-6)
        AOCS_BAD("direction", "direction and misalign_axis must be non-zero");
    if (!aocs_range(p->misalignment_deg, 0.0, 5.0))
        AOCS_BAD("misalignment_deg", "must be 0..5 deg");
    if (!aocs_range(p->propellant_kg, 0.0, 5000.0))
        AOCS_BAD("propellant_kg", "must be 0..5000 kg");
    for (int k = 0; k < 3; k++)
        if (!aocs_range(p->lever_m[k], -1.0, 1.0))
            AOCS_BAD("lever_m", "components within +-1 m");
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct akm_io *io = iov;
    (void)pv;
    int rc = aocs_out3(s, io->force, "AKM.FORCE_B", "N");
    rc |= aocs_out3(s, io->torque, "AKM.TORQUE_B", "N m");
    rc |= model_out(s, &io->mdot, "AKM.MASS_FLOW", "kg/s");
    rc |= model_out(s, &io->state, "AKM.STATE", "");
    rc |= model_out(s, &io->burn_t, "AKM.BURN_TIME", "s");
    return rc ? -1 : 0;
}

/* Rodrigues rotation of the nominal direction by the misalignment about its axis. */
static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct akm_state *st = sv;
    const struct akm_params *p = pv;
    (void)iv, (void)iov, (void)ctx, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    st->left_kg = p->propellant_kg;
    st->state = p->propellant_kg > 0.0 ? AKM_SAFE : AKM_SPENT;
    double d[3], k[3], kxd[3];
    v3_unit(p->direction, d);
    v3_unit(p->misalign_axis, k);
    v3_cross(k, d, kxd);
    double a = p->misalignment_deg * AOCS_DEG, kd = v3_dot(k, d);
    for (int i = 0; i < 3; i++)
        st->f_b[i] = p->thrust_n * (d[i] * cos(a) + kxd[i] * sin(a) + k[i] * kd * (1 - cos(a)));
    v3_cross(p->lever_m, st->f_b, st->t_b);
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct akm_state *st = sv;
    const struct akm_params *p = pv;
    const struct akm_io *io = iov;
    double dt = NS_TO_S(ctx->dt_ns);
    static const double zero[3] = {0, 0, 0};
    int burning = st->state == AKM_BURNING;
    double mdot = burning ? p->thrust_n / (p->isp_s * G0) : 0.0;
    if (burning) {
        st->burn_t_s += dt;
        st->left_kg -= mdot * dt;
        if (st->burn_t_s >= p->burn_s - 1e-9 || st->left_kg <= 0.0) {
            st->state = AKM_SPENT;
            evlog_add(ctx->log, ctx->t_ns, EV_INFO, "akm", NULL, "AKM burn out after %.2f s",
                      st->burn_t_s);
        }
    }
    aocs_put3(ctx->pool, io->force, burning ? st->f_b : zero, ctx->t_ns);
    aocs_put3(ctx->pool, io->torque, burning ? st->t_b : zero, ctx->t_ns);
    pool_put(ctx->pool, io->mdot, mdot, ctx->t_ns);
    pool_put(ctx->pool, io->state, st->state, ctx->t_ns);
    pool_put(ctx->pool, io->burn_t, st->burn_t_s, ctx->t_ns);
}

static const char *const akm_commands[] = {"arm", "fire"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct akm_state *st = sv;
    (void)pv, (void)iov;
    if (st->state == AKM_SPENT)
        AOCS_WHY("the AKM is spent");
    if (cmd->handler == 0) {
        st->state = cmd->value != 0.0 ? AKM_ARMED : AKM_SAFE;
    } else if (cmd->handler == 1) {
        if (st->state != AKM_ARMED)
            AOCS_WHY("the AKM is not armed");
        st->state = AKM_BURNING;
        evlog_add(ctx->log, ctx->t_ns, EV_INFO, "akm", NULL, "AKM ignition");
    } else {
        AOCS_WHY("akm has no handler %d", cmd->handler);
    }
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct akm_state *st = state;
    MC_REQUIRE(st->state >= AKM_SAFE && st->state <= AKM_SPENT, "motor state %d", st->state);
    MC_REQUIRE(MC_FINITE(st->burn_t_s) && MC_FINITE(st->left_kg) && st->left_kg >= 0.0 &&
                   MC_FINITE(st->f_b) && MC_FINITE(st->t_b),
               "burn state not finite");
    (void)params;
    return 0;
}

const struct model_def akm_model = {
    .name = "akm",
    .title = "Apogee kick motor: thrust, burn, mass flow, misalignment torque",
    .period_ns = MODEL_TICK_NS,
    .params_size = sizeof(struct akm_params),
    .params_fields = akm_fields,
    .check_params = check,
    .state_size = sizeof(struct akm_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct akm_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = akm_commands,
    .ncommands = 2,
    .command = command,
};

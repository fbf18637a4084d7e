/* Combined propulsion system (paper IV.1.D): sixteen rocket engine assemblies (REA 1-12 for
 * attitude and orbit, 13-16 the transfer-orbit spin-control couples; pulse and steady-state) and
 * four electrothermal hydrazine thrusters (EHT 17-20, steady state only, fired in odd 17/19 or
 * even 18/20 pairs after the EHT control assembly has enabled the pair).
 * Forces and torques come from the torque-force table built at start-up from each thruster's
 * position and direction. Ground-commanded REA firings run under the eleven-second timer (set by
 * a manual firing or TIMER_START; ACE firings are not limited by it). Runs every 10 ms tick so
 * pulses are resolved to the FDM's tick. */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"
#include "models/fdm/fdm_vec.h"

#define G0 9.80665

struct cps_thruster {
    double position_m[3];
    double direction[3]; /* of the force on the spacecraft, body axes */
    double thrust_n, isp_s;
};

struct cps_params {
    struct cps_thruster thrusters[CPS_MAX_THRUSTERS];
    unsigned n_thrusters;
    double timer_s;
    char sync_mask_input[48]; /* pool entry: REAs (bit 0 = REA 1) held on this tick; "" none */
    double valve_w;           /* drive of one open REA valve (CPS.POWER; the EHTs: the EPS) */
    /* torque-force table, filled by prepare() */
    double force_b[CPS_MAX_THRUSTERS][3], torque_b[CPS_MAX_THRUSTERS][3], mdot[CPS_MAX_THRUSTERS];
};

struct cps_io {
    pool_id ace_on[CPS_NUM_REA], ace_eht, sync;
    pool_id force[3], torque[3], mdot, rea_mask, eht_mask, timer, eca[2], rejects, impulse, firings,
        power;
};

struct cps_state {
    unsigned manual; /* REAs fired from the ground (bits 0..11) */
    double ace_left[CPS_NUM_REA];
    double timer_left_s;
    int timer_failed;
    unsigned stuck_open, failed_closed;
    int eca[2], eca_fail[2];
    int eht_gnd; /* ground-commanded pair, 0 none */
    int ace_eht_prev;
    double rejects, impulse_ns, firings;
    unsigned prev_mask;
    int ace_any; /* an ACE pulse is pending */
};

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t thr_fields[] = {
    CYAML_FIELD_SEQUENCE_FIXED("position_m", CYAML_FLAG_DEFAULT, struct cps_thruster, position_m,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("direction", CYAML_FLAG_DEFAULT, struct cps_thruster, direction,
                               &f64_entry, 3),
    CYAML_FIELD_FLOAT("thrust_n", CYAML_FLAG_DEFAULT, struct cps_thruster, thrust_n),
    CYAML_FIELD_FLOAT("isp_s", CYAML_FLAG_DEFAULT, struct cps_thruster, isp_s), CYAML_FIELD_END};
static const cyaml_schema_value_t thr_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct cps_thruster, thr_fields)};
static const cyaml_schema_field_t cps_fields[] = {
    CYAML_FIELD_SEQUENCE_COUNT("thrusters", CYAML_FLAG_DEFAULT, struct cps_params, thrusters,
                               n_thrusters, &thr_entry, CPS_MAX_THRUSTERS, CPS_MAX_THRUSTERS),
    CYAML_FIELD_FLOAT("timer_s", CYAML_FLAG_DEFAULT, struct cps_params, timer_s),
    CYAML_FIELD_STRING("sync_mask_input", CYAML_FLAG_OPTIONAL, struct cps_params, sync_mask_input,
                       0),
    AOCS_POWER_FIELD("valve_w", struct cps_params, valve_w), CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct cps_params *p = pv;
    for (unsigned i = 0; i < p->n_thrusters; i++) {
        const struct cps_thruster *t = &p->thrusters[i];
        char f[48];
        snprintf(f, sizeof(f), "thrusters[%u]", i);
        if (v3_norm(t->direction) < 1e-6)
            AOCS_BAD(f, "direction must be a non-zero vector");
        if (!aocs_range(t->thrust_n, 0.0, 500.0) || !aocs_range(t->isp_s, 50.0, 1000.0))
            AOCS_BAD(f, "thrust_n 0..500 N, isp_s 50..1000 s");
        for (int k = 0; k < 3; k++)
            if (!aocs_range(t->position_m[k], -10.0, 10.0))
                AOCS_BAD(f, "position_m components within +-10 m");
    }
    if (!aocs_range(p->timer_s, 0.01, 600.0))
        AOCS_BAD("timer_s", "must be 0.01..600 s");
    if (!aocs_range(p->valve_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("valve_w", "must be 0 to %g W", AOCS_POWER_W_MAX);
    return 0;
}

/* The torque-force table: force and torque (position x force, about the body origin, which the
 * FDM takes as the centre of mass) of each thruster at full thrust. */
static int prepare(void *pv, const char *data_dir, char *err, size_t errlen)
{
    struct cps_params *p = pv;
    (void)data_dir, (void)err, (void)errlen;
    for (unsigned i = 0; i < p->n_thrusters; i++) {
        const struct cps_thruster *t = &p->thrusters[i];
        double u[3];
        v3_unit(t->direction, u);
        v3_scale(u, t->thrust_n, p->force_b[i]);
        v3_cross(t->position_m, p->force_b[i], p->torque_b[i]);
        p->mdot[i] = t->thrust_n / (t->isp_s * G0);
    }
    return 0;
}

static void release(void *pv)
{
    (void)pv;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct cps_io *io = iov;
    const struct cps_params *p = pv;
    int rc = 0;
    io->sync = -1;
    if (p->sync_mask_input[0])
        rc |= model_in(s, &io->sync, p->sync_mask_input);
    for (int i = 0; i < CPS_NUM_REA; i++) {
        char n[32];
        snprintf(n, sizeof(n), "ACE.REA%d_ON", i + 1);
        rc |= model_in(s, &io->ace_on[i], n);
    }
    rc |= model_in(s, &io->ace_eht, "ACE.EHT_CMD");
    rc |= aocs_out3(s, io->force, "CPS.FORCE_B", "N");
    rc |= aocs_out3(s, io->torque, "CPS.TORQUE_B", "N m");
    rc |= model_out(s, &io->mdot, "CPS.MASS_FLOW", "kg/s");
    rc |= model_out(s, &io->rea_mask, "CPS.REA_MASK", "");
    rc |= model_out(s, &io->eht_mask, "CPS.EHT_MASK", "");
    rc |= model_out(s, &io->timer, "CPS.TIMER", "s");
    rc |= model_out(s, &io->eca[0], "CPS.ECA_ODD", "");
    rc |= model_out(s, &io->eca[1], "CPS.ECA_EVEN", "");
    rc |= model_out(s, &io->rejects, "CPS.EHT_REJECTS", "");
    rc |= model_out(s, &io->impulse, "CPS.IMPULSE", "N s");
    rc |= model_out(s, &io->firings, "CPS.FIRINGS", "");
    rc |= model_out(s, &io->power, "CPS.POWER", "W");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    (void)pv, (void)iv, (void)iov, (void)ctx, (void)err, (void)errlen;
    memset(sv, 0, sizeof(struct cps_state));
    return 0;
}

static void eht_reject(struct cps_state *st, const struct model_ctx *ctx, int pair, const char *who)
{
    st->rejects += 1.0;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "cps", NULL,
                 "EHT %s pair fired by %s but not enabled by the ECA: no thrust",
                 pair == 1 ? "odd (17/19)" : "even (18/20)", who);
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct cps_state *st = sv;
    const struct cps_params *p = pv;
    const struct cps_io *io = iov;
    struct pool *pool = ctx->pool;
    double dt = NS_TO_S(ctx->dt_ns);
    /* The ACE writes its pulse on-times every 250 ms, in the same tick before us. */
    int cycle = ctx->t_ns % MS_TO_NS(250) == 0;
    /* Pulses of the transfer-orbit control, tick by tick. */
    unsigned sync = io->sync >= 0 ? (unsigned)pool_get(pool, io->sync) : 0u;
    /* Nothing firing or about to: the outputs already say so (most ticks on station). */
    if (!cycle && !sync && !st->prev_mask && !st->manual && !st->stuck_open && !st->eht_gnd &&
        !st->ace_eht_prev && !st->ace_any)
        return;
    st->ace_any = 0;
    if (cycle)
        for (int i = 0; i < CPS_NUM_REA; i++)
            st->ace_any |= (st->ace_left[i] = pool_get(pool, io->ace_on[i])) > 0.0;
    if (st->manual) {
        st->timer_left_s -= dt;
        if (st->timer_left_s <= 1e-9 && !st->timer_failed) {
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "cps", NULL,
                         "eleven-second timer expired: manual REA firing terminated");
            st->manual = 0;
        }
    }
    if (st->timer_left_s < 0.0)
        st->timer_left_s = 0.0;
    unsigned mask = st->manual | sync;
    for (int i = 0; i < CPS_NUM_REA; i++)
        if (st->ace_left[i] > 1e-9) {
            mask |= 1u << i;
            st->ace_left[i] -= dt;
            st->ace_any = 1;
        }
    mask = (mask | st->stuck_open) & ~st->failed_closed & ((1u << CPS_NUM_REA) - 1u);
    int ace_pair = (int)pool_get(pool, io->ace_eht);
    if (ace_pair && ace_pair != st->ace_eht_prev && !st->eca[ace_pair - 1])
        eht_reject(st, ctx, ace_pair, "the ACE");
    st->ace_eht_prev = ace_pair;
    unsigned eht = 0;
    for (int pair = 1; pair <= 2; pair++)
        if ((ace_pair == pair || st->eht_gnd == pair) && st->eca[pair - 1])
            eht |= pair == 1 ? 0x5u : 0xAu; /* odd: 17, 19; even: 18, 20 */
    double f[3] = {0, 0, 0}, t[3] = {0, 0, 0}, mdot = 0.0;
    unsigned all = mask | (eht << CPS_NUM_REA);
    for (unsigned i = 0; i < p->n_thrusters; i++)
        if (all & (1u << i)) {
            v3_axpy(f, 1.0, p->force_b[i], f);
            v3_axpy(t, 1.0, p->torque_b[i], t);
            mdot += p->mdot[i];
            st->impulse_ns += p->thrusters[i].thrust_n * dt;
            if (!(st->prev_mask & (1u << i)))
                st->firings += 1.0;
        }
    st->prev_mask = all;
    aocs_put3(pool, io->force, f, ctx->t_ns);
    aocs_put3(pool, io->torque, t, ctx->t_ns);
    pool_put(pool, io->mdot, mdot, ctx->t_ns);
    pool_put(pool, io->rea_mask, mask, ctx->t_ns);
    pool_put(pool, io->eht_mask, eht, ctx->t_ns);
    pool_put(pool, io->timer, st->timer_left_s, ctx->t_ns);
    pool_put(pool, io->eca[0], st->eca[0], ctx->t_ns);
    pool_put(pool, io->eca[1], st->eca[1], ctx->t_ns);
    pool_put(pool, io->rejects, st->rejects, ctx->t_ns);
    pool_put(pool, io->impulse, st->impulse_ns, ctx->t_ns);
    pool_put(pool, io->firings, st->firings, ctx->t_ns);
    unsigned open = 0;
    for (unsigned m = mask; m; m &= m - 1u)
        open++;
    pool_put(pool, io->power, open * p->valve_w, ctx->t_ns);
}

static const char *const cps_commands[] = {"rea_fire",    "rea_stop", "timer_start", "eca_enable",
                                           "eca_disable", "eht_fire", "eht_stop"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct cps_state *st = sv;
    const struct cps_params *p = pv;
    (void)iov;
    /* Out-of-range values become -1 (refused below) rather than an undefined conversion. */
    int v = cmd->value >= 0.0 && cmd->value <= 100.0 ? (int)cmd->value : -1;
    switch (cmd->handler) {
    case 0:
        if (v < 1 || v > CPS_NUM_REA)
            AOCS_WHY("REA %d: 1..%d", v, CPS_NUM_REA);
        st->manual |= 1u << (v - 1);
        st->timer_left_s = p->timer_s;
        break;
    case 1:
        if (v < 0 || v > CPS_NUM_REA)
            AOCS_WHY("REA %d: 0 (all) or 1..%d", v, CPS_NUM_REA);
        st->manual &= v == 0 ? 0u : ~(1u << (v - 1));
        break;
    case 2:
        st->timer_left_s = p->timer_s;
        break;
    case 3:
    case 4:
    case 5:
        if (v != 1 && v != 2)
            AOCS_WHY("EHT pair %d: 1 odd (17/19), 2 even (18/20)", v);
        if (cmd->handler == 3) {
            if (st->eca_fail[v - 1])
                evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "cps", NULL,
                             "ECA enable received");
            else
                st->eca[v - 1] = 1;
        } else if (cmd->handler == 4) {
            st->eca[v - 1] = 0;
        } else {
            st->eht_gnd = v;
            if (!st->eca[v - 1])
                eht_reject(st, ctx, v, "ground command");
        }
        break;
    case 6:
        st->eht_gnd = 0;
        break;
    default:
        AOCS_WHY("cps has no handler %d", cmd->handler);
    }
    return 0;
}

static const struct model_anomaly_param rea_arg[] = {{"rea", "1..16", 1, 1, CPS_NUM_REA}};
static const struct model_anomaly_param pair_arg[] = {{"pair", "1 odd, 2 even", 1, 1, 2}};
static const struct model_anomaly cps_anomalies[] = {
    {"rea_stuck_open", "REA valve stuck open: fires continuously", rea_arg, 1},
    {"rea_failed_closed", "REA valve fails closed: never fires", rea_arg, 1},
    {"timer_failure", "eleven-second timer fails: manual firings are not terminated", NULL, 0},
    {"eht_enable_failure", "ECA does not enable the EHT pair when commanded", pair_arg, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct cps_state *st = sv;
    (void)pv;
    int a = args && args[0] >= 0.0 && args[0] <= 100.0 ? (int)args[0] : (args ? -1 : 1);
    switch (index) {
    case 0:
    case 1: {
        if (a < 1 || a > CPS_NUM_REA)
            AOCS_WHY("REA %d: 1..%d", a, CPS_NUM_REA);
        unsigned *m = index == 0 ? &st->stuck_open : &st->failed_closed;
        /* clearing without arguments clears every REA of that failure */
        *m = inject ? (*m | (1u << (a - 1))) : (args ? (*m & ~(1u << (a - 1))) : 0u);
        break;
    }
    case 2:
        st->timer_failed = inject;
        break;
    case 3:
        if (a != 1 && a != 2)
            AOCS_WHY("pair %d: 1 or 2", a);
        if (!inject && !args)
            st->eca_fail[0] = st->eca_fail[1] = 0;
        else
            st->eca_fail[a - 1] = inject;
        break;
    default:
        AOCS_WHY("cps has no anomaly %d", index);
    }
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "cps", NULL, "anomaly %s %s",
                 cps_anomalies[index].name, inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct cps_state *st = state;
    const unsigned all = (1u << CPS_NUM_REA) - 1u;
    /* prev_mask holds what fired last tick, EHTs (17-20) included. */
    const unsigned any = (1u << CPS_MAX_THRUSTERS) - 1u;
    MC_REQUIRE((st->manual & ~all) == 0 && (st->stuck_open & ~all) == 0 &&
                   (st->failed_closed & ~all) == 0,
               "REA masks name thrusters beyond %d", CPS_NUM_REA);
    MC_REQUIRE((st->prev_mask & ~any) == 0, "the firing mask names thrusters beyond %d",
               CPS_MAX_THRUSTERS);
    MC_REQUIRE(MC_IN(st->timer_failed, 0, 1) && MC_IN(st->eca, 0, 1) && MC_IN(st->eca_fail, 0, 1) &&
                   MC_IN(st->eht_gnd, 0, 2) && MC_IN(st->ace_eht_prev, 0, 2) &&
                   MC_IN(st->ace_any, 0, 1),
               "flags or EHT pair out of range");
    MC_REQUIRE(MC_FINITE(st->ace_left) && MC_FINITE(st->timer_left_s) && MC_FINITE(st->rejects) &&
                   MC_FINITE(st->impulse_ns) && MC_FINITE(st->firings),
               "thruster state not finite");
    (void)params;
    return 0;
}

const struct model_def cps_model = {
    .name = "cps",
    .title = "Combined propulsion: REAs, EHTs, ECA and the eleven-second timer",
    .period_ns = MODEL_TICK_NS,
    .params_size = sizeof(struct cps_params),
    .params_fields = cps_fields,
    .check_params = check,
    .prepare = prepare,
    .release = release,
    .state_size = sizeof(struct cps_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct cps_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = cps_commands,
    .ncommands = 7,
    .command = command,
    .anomalies = cps_anomalies,
    .nanomalies = 4,
    .anomaly = anomaly,
};

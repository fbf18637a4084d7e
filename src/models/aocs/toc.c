/* Transfer-orbit control of the ACE (paper IV.1.C, pre-operational phase).
 *
 * Sun-synchronous precession of the spin axis: once per spin an REA fires a pulse of the
 * commanded width whose centre lies the commanded phase (degrees of spin) after the SSA sun
 * pulse, for the commanded number of spins: each pulse's torque is body-fixed across the spin
 * axis, so firing it at the same inertial azimuth every spin turns the angular momentum toward
 * that azimuth.
 *
 * Spin-rate control to a commanded rate: pulses of a spin couple (torque about the spin axis)
 * every other spin, so that the spin period the SSA measures between two pulses is clean, the
 * rate from it decides the next pulse, and the rate change per pulse it shows (the controller
 * needs no inertia) stops the manoeuvre within half a pulse of the target. Successive pulses
 * start half a spin apart: the couple's small torque across the momentum (the spin axis is a
 * principal axis ~0.6 deg off pitch) then cancels pulse by pulse instead of precessing it.
 *
 * A lost sun pulse (SSA invalid or a head switch) suspends either manoeuvre and says so.
 *
 * Runs every 10 ms, after the SSA and before the CPS, which fires the REAs of TOC.REA_MASK in the
 * same tick (the FDM applies them over the next 10 ms: a tick fires when its middle lies in the
 * pulse). */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"

#define SPIN_REAS 2 /* thrusters of one spin couple */

struct toc_params {
    double max_width_ms;                /* longest pulse allowed */
    unsigned max_count;                 /* most pulses one manoeuvre may command */
    double min_period_s;                /* spin periods accepted from the SSA ... */
    double max_period_s;                /* ... (outside: no valid sun pulse) */
    unsigned spin_up_reas[SPIN_REAS];   /* couple with a torque along +spin axis */
    unsigned spin_down_reas[SPIN_REAS]; /* and along -spin axis */
    double spin_width_ms;               /* spin-control pulse (at most 0.4 of a spin) */
    double spin_deadband_rpm;           /* no first pulse within this of the target */
};

struct toc_io {
    pool_id pulse_t, period, valid;
    pool_id mask, mode, left, done, phase, width, rea, spin_target, spin_sel, spin_meas;
};

/* TOC.MODE; the names are the TM database's (TOC_MODE states). */
enum { TOC_IDLE = 0, TOC_PRECESSION = 1, TOC_SPIN = 2 };
/* Spin couple selection (TOC.SPIN_SEL): both thrusters, or one of them when the other failed. */
enum { SEL_PAIR = 0, SEL_FIRST = 1, SEL_SECOND = 2 };

struct toc_state {
    int mode;
    double phase_deg, width_s;
    int count, left, done, rea;
    double fired_tp; /* centre time of the last pulse fired (-1e9 none) */
    int firing;
    int spin_delay_ticks; /* ticks before the pulse starts */
    /* spin-rate control */
    double spin_target_rpm;
    int spin_sel, spin_dir; /* selection; +1 spin up, -1 down */
    double spin_seen_tp;    /* the sun pulse last acted on */
    int spin_skip;          /* sun pulses to let pass (the period holds a pulse) */
    int spin_ticks;         /* ticks of the pulse still to fire */
    double spin_before_rpm; /* clean rate before the last pulse (0: none yet) */
    double spin_step_rpm;   /* rate change the last pulse gave */
    double spin_meas_rpm;   /* last clean rate from the SSA */
};

static const cyaml_schema_value_t u_entry = {CYAML_VALUE_UINT(CYAML_FLAG_DEFAULT, unsigned)};
static const cyaml_schema_field_t toc_fields[] = {
    CYAML_FIELD_FLOAT("max_width_ms", CYAML_FLAG_DEFAULT, struct toc_params, max_width_ms),
    CYAML_FIELD_UINT("max_count", CYAML_FLAG_DEFAULT, struct toc_params, max_count),
    CYAML_FIELD_FLOAT("min_period_s", CYAML_FLAG_DEFAULT, struct toc_params, min_period_s),
    CYAML_FIELD_FLOAT("max_period_s", CYAML_FLAG_DEFAULT, struct toc_params, max_period_s),
    CYAML_FIELD_SEQUENCE_FIXED("spin_up_reas", CYAML_FLAG_DEFAULT, struct toc_params, spin_up_reas,
                               &u_entry, SPIN_REAS),
    CYAML_FIELD_SEQUENCE_FIXED("spin_down_reas", CYAML_FLAG_DEFAULT, struct toc_params,
                               spin_down_reas, &u_entry, SPIN_REAS),
    CYAML_FIELD_FLOAT("spin_width_ms", CYAML_FLAG_DEFAULT, struct toc_params, spin_width_ms),
    CYAML_FIELD_FLOAT("spin_deadband_rpm", CYAML_FLAG_DEFAULT, struct toc_params,
                      spin_deadband_rpm),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct toc_params *p = pv;
    if (!aocs_range(p->max_width_ms, 10.0, 1000.0))
        AOCS_BAD("max_width_ms", "must be 10..1000 ms");
    if (p->max_count < 1 || p->max_count > 100000)
        AOCS_BAD("max_count", "must be 1..100000");
    if (!aocs_range(p->min_period_s, 0.1, 60.0) || !(p->max_period_s > p->min_period_s) ||
        !aocs_range(p->max_period_s, 0.1, 600.0))
        AOCS_BAD("min_period_s", "needs 0.1 <= min_period_s < max_period_s <= 600 s");
    for (int i = 0; i < SPIN_REAS; i++)
        if (p->spin_up_reas[i] < 1 || p->spin_up_reas[i] > CPS_NUM_REA ||
            p->spin_down_reas[i] < 1 || p->spin_down_reas[i] > CPS_NUM_REA)
            AOCS_BAD("spin_up_reas", "spin couple REAs must be 1..%d", CPS_NUM_REA);
    if (!aocs_range(p->spin_width_ms, 10.0, p->max_width_ms))
        AOCS_BAD("spin_width_ms", "must be 10 ms..max_width_ms");
    if (!aocs_range(p->spin_deadband_rpm, 0.0, 10.0))
        AOCS_BAD("spin_deadband_rpm", "must be 0..10 rpm");
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct toc_io *io = iov;
    (void)pv;
    int rc = model_in(s, &io->pulse_t, "SSA.PULSE_TIME");
    rc |= model_in(s, &io->period, "SSA.SPIN_PERIOD");
    rc |= model_in(s, &io->valid, "SSA.VALID");
    rc |= model_out(s, &io->mask, "TOC.REA_MASK", "");
    rc |= model_out(s, &io->mode, "TOC.MODE", "");
    rc |= model_out(s, &io->left, "TOC.PULSES_LEFT", "");
    rc |= model_out(s, &io->done, "TOC.PULSES_DONE", "");
    rc |= model_out(s, &io->phase, "TOC.PHASE", "deg");
    rc |= model_out(s, &io->width, "TOC.WIDTH", "ms");
    rc |= model_out(s, &io->rea, "TOC.REA", "");
    rc |= model_out(s, &io->spin_target, "TOC.SPIN_TARGET", "rpm");
    rc |= model_out(s, &io->spin_sel, "TOC.SPIN_SEL", "");
    rc |= model_out(s, &io->spin_meas, "TOC.SPIN_MEAS", "rpm");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct toc_state *st = sv;
    (void)pv, (void)iv, (void)iov, (void)ctx, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    st->width_s = 0.1;
    st->count = 1;
    st->rea = 1;
    st->fired_tp = -1e9;
    st->spin_target_rpm = 60.0;
    return 0;
}

static int sun_ok(const struct toc_params *p, const struct pool *pool, const struct toc_io *io)
{
    double per = pool_get(pool, io->period);
    return pool_get(pool, io->valid) > 0.5 && per >= p->min_period_s && per <= p->max_period_s;
}

/* The REAs of the selected couple for the manoeuvre's direction. */
static unsigned spin_mask(const struct toc_params *p, const struct toc_state *st)
{
    const unsigned *c = st->spin_dir > 0 ? p->spin_up_reas : p->spin_down_reas;
    unsigned m = 0;
    for (int i = 0; i < SPIN_REAS; i++)
        if (st->spin_sel == SEL_PAIR || st->spin_sel == i + 1)
            m |= 1u << (c[i] - 1);
    return m;
}

/* Spin-rate control, one 10 ms tick: returns the REAs to fire. */
static unsigned spin_step(struct toc_state *st, const struct toc_params *p, const struct toc_io *io,
                          const struct model_ctx *ctx)
{
    const struct pool *pool = ctx->pool;
    double tp = pool_get(pool, io->pulse_t), per = pool_get(pool, io->period);
    if (tp != st->spin_seen_tp) {
        st->spin_seen_tp = tp;
        if (st->spin_skip > 0) {
            st->spin_skip--;
        } else {
            double w = 60.0 / per, err = st->spin_target_rpm - w;
            st->spin_meas_rpm = w;
            if (st->spin_before_rpm > 0.0)
                st->spin_step_rpm = fabs(w - st->spin_before_rpm);
            /* Done once the target is reached or passed, or when the next pulse would leave
             * more error than there is now. */
            int done = err * st->spin_dir <= 0.0 ||
                       (st->spin_step_rpm > 0.0 && fabs(err) < 0.5 * st->spin_step_rpm) ||
                       (st->done == 0 && fabs(err) < p->spin_deadband_rpm);
            if (done) {
                st->mode = TOC_IDLE;
                st->spin_ticks = 0;
                evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "toc", NULL,
                             "spin-rate control complete: %.3f rpm (target %.2f) after %d pulses",
                             w, st->spin_target_rpm, st->done);
                return 0;
            }
            /* Even pulses start at the sun pulse, odd ones half a spin later; a pulse ends
             * within 0.9 of the spin, before the next sun pulse. */
            double width = fmin(p->spin_width_ms * 1e-3, 0.4 * per);
            st->spin_ticks = (int)lround(width / NS_TO_S(ctx->dt_ns));
            st->spin_delay_ticks = st->done % 2 ? (int)lround(0.5 * per / NS_TO_S(ctx->dt_ns)) : 0;
            st->spin_before_rpm = w;
            st->spin_skip = 1;
            st->done++;
        }
    }
    if (st->spin_delay_ticks > 0) {
        st->spin_delay_ticks--;
        return 0;
    }
    if (st->spin_ticks > 0) {
        st->spin_ticks--;
        return spin_mask(p, st);
    }
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct toc_state *st = sv;
    const struct toc_params *p = pv;
    const struct toc_io *io = iov;
    struct pool *pool = ctx->pool;
    double now = NS_TO_S(ctx->t_ns), mid = now + 0.5 * NS_TO_S(ctx->dt_ns);
    unsigned mask = 0;
    if (st->mode == TOC_SPIN) {
        if (!sun_ok(p, pool, io)) {
            st->mode = TOC_IDLE;
            st->spin_ticks = st->spin_delay_ticks = 0;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "toc", NULL,
                         "spin-rate control suspended after %d pulses: no valid sun pulse",
                         st->done);
        } else {
            mask = spin_step(st, p, io, ctx);
        }
    } else if (st->mode == TOC_PRECESSION) {
        if (!sun_ok(p, pool, io)) {
            st->mode = TOC_IDLE;
            st->firing = 0;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "toc", NULL,
                         "precession suspended after %d pulses: no valid sun pulse", st->done);
        } else {
            double tp = pool_get(pool, io->pulse_t), per = pool_get(pool, io->period);
            /* Pulse centre phase_deg of spin after the last sun pulse, or after the next one
             * (predicted from the period) for a pulse that starts before that pulse comes. */
            int in = 0;
            double centre = 0.0;
            for (int k = 0; k < 2 && !in; k++) {
                centre = tp + (k + st->phase_deg / 360.0) * per;
                in = fabs(mid - centre) < 0.5 * st->width_s;
            }
            int fresh = fabs(centre - st->fired_tp) > 0.5 * per;
            if (in && fresh && st->left > 0) {
                st->fired_tp = centre;
                st->left--;
                st->done++;
                st->firing = 1;
                fresh = 0;
            }
            if (st->firing && in && !fresh)
                mask = 1u << (st->rea - 1);
            else
                st->firing = 0;
            if (!st->firing && st->left == 0) {
                st->mode = TOC_IDLE;
                evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "toc", NULL,
                             "precession complete: %d pulses", st->done);
            }
        }
    }
    pool_put(pool, io->mask, mask, ctx->t_ns);
    pool_put(pool, io->mode, st->mode, ctx->t_ns);
    pool_put(pool, io->left, st->left, ctx->t_ns);
    pool_put(pool, io->done, st->done, ctx->t_ns);
    pool_put(pool, io->phase, st->phase_deg, ctx->t_ns);
    pool_put(pool, io->width, st->width_s * 1e3, ctx->t_ns);
    pool_put(pool, io->rea, st->rea, ctx->t_ns);
    pool_put(pool, io->spin_target, st->spin_target_rpm, ctx->t_ns);
    pool_put(pool, io->spin_sel, st->spin_sel, ctx->t_ns);
    pool_put(pool, io->spin_meas, st->spin_meas_rpm, ctx->t_ns);
}

enum {
    CMD_PHASE,
    CMD_WIDTH,
    CMD_COUNT,
    CMD_REA,
    CMD_START,
    CMD_SPIN_RATE,
    CMD_SPIN_SEL,
    CMD_SPIN_START
};
static const char *const toc_commands[] = {"prec_phase", "prec_width", "prec_count", "prec_rea",
                                           "prec_start", "spin_rate",  "spin_sel",   "spin_start"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct toc_state *st = sv;
    const struct toc_params *p = pv;
    const struct toc_io *io = iov;
    double v = cmd->value;
    int start = cmd->handler == CMD_START || cmd->handler == CMD_SPIN_START;
    if (!start && st->mode != TOC_IDLE)
        AOCS_WHY("a %s manoeuvre is running (stop it first)",
                 st->mode == TOC_SPIN ? "spin-rate" : "precession");
    switch (cmd->handler) {
    case CMD_PHASE:
        if (!aocs_range(v, 0.0, 360.0))
            AOCS_WHY("phase %g deg: 0..360", v);
        st->phase_deg = v;
        break;
    case CMD_WIDTH:
        if (!aocs_range(v, 10.0, p->max_width_ms))
            AOCS_WHY("pulse width %g ms: 10..%g", v, p->max_width_ms);
        st->width_s = v * 1e-3;
        break;
    case CMD_COUNT:
        if (!(v >= 1.0 && v <= (double)p->max_count) || v != floor(v))
            AOCS_WHY("pulse count %g: 1..%u", v, p->max_count);
        st->count = (int)v;
        break;
    case CMD_REA:
        if (!(v >= 1.0 && v <= CPS_NUM_REA) || v != floor(v))
            AOCS_WHY("REA %g: 1..%d", v, CPS_NUM_REA);
        st->rea = (int)v;
        break;
    case CMD_SPIN_RATE:
        if (!aocs_range(v, 60.0 / p->max_period_s, 60.0 / p->min_period_s))
            AOCS_WHY("spin rate %g rpm: %.1f..%.1f (the SSA's period range)", v,
                     60.0 / p->max_period_s, 60.0 / p->min_period_s);
        st->spin_target_rpm = v;
        break;
    case CMD_SPIN_SEL:
        if (v != SEL_PAIR && v != SEL_FIRST && v != SEL_SECOND)
            AOCS_WHY("spin couple selection %g: 0 pair, 1 first, 2 second REA", v);
        st->spin_sel = (int)v;
        break;
    case CMD_SPIN_START:
        if (v == 0.0) {
            if (st->mode == TOC_SPIN) {
                evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "toc", NULL,
                             "spin-rate control stopped after %d pulses", st->done);
                st->mode = TOC_IDLE;
                st->spin_ticks = st->spin_delay_ticks = 0;
            }
            break;
        }
        if (st->mode == TOC_PRECESSION)
            AOCS_WHY("a precession is running (stop it first: ACE_PREC_START STOP)");
        if (!sun_ok(p, ctx->pool, io))
            AOCS_WHY("no valid sun pulse and spin period from the SSA");
        {
            double w = 60.0 / pool_get(ctx->pool, io->period);
            st->mode = TOC_SPIN;
            st->spin_dir = st->spin_target_rpm >= w ? 1 : -1;
            st->spin_seen_tp = pool_get(ctx->pool, io->pulse_t);
            st->spin_skip = 0;
            st->spin_ticks = st->spin_delay_ticks = 0;
            st->spin_before_rpm = st->spin_step_rpm = 0.0;
            st->done = 0;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "toc", NULL,
                         "spin-rate control: %.2f to %.2f rpm, REAs 0x%x", w, st->spin_target_rpm,
                         spin_mask(p, st));
        }
        break;
    case CMD_START:
        if (v == 0.0) {
            if (st->mode == TOC_SPIN)
                break; /* a spin manoeuvre is stopped by ACE_SPIN_START STOP */
            if (st->mode != TOC_IDLE)
                evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "toc", NULL,
                             "precession stopped after %d pulses", st->done);
            st->mode = TOC_IDLE;
            st->firing = 0;
            break;
        }
        if (st->mode == TOC_SPIN)
            AOCS_WHY("spin-rate control is running (stop it first: ACE_SPIN_START STOP)");
        if (!sun_ok(p, ctx->pool, io))
            AOCS_WHY("no valid sun pulse and spin period from the SSA");
        /* A pulse longer than half a spin would cancel itself. */
        if (st->width_s > 0.5 * pool_get(ctx->pool, io->period))
            AOCS_WHY("pulse width %.0f ms is more than half the spin period", st->width_s * 1e3);
        st->mode = TOC_PRECESSION;
        st->left = st->count;
        st->done = 0;
        st->fired_tp = -1e9;
        st->firing = 0;
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "toc", NULL,
                     "precession: REA %d, %d pulses of %.0f ms at %.1f deg after the sun pulse",
                     st->rea, st->count, st->width_s * 1e3, st->phase_deg);
        break;
    default:
        AOCS_WHY("toc has no handler %d", cmd->handler);
    }
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, counts and numbers in range. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct toc_state *st = state;
    MC_REQUIRE(MC_IN(st->mode, TOC_IDLE, TOC_SPIN) && MC_IN(st->firing, 0, 1) && st->rea >= 1 &&
                   st->rea <= CPS_NUM_REA && st->count >= 0 && st->left >= 0 &&
                   st->left <= st->count && st->done >= 0,
               "mode, REA or counts out of range");
    MC_REQUIRE(MC_FINITE(st->phase_deg) && MC_FINITE(st->width_s) && MC_FINITE(st->fired_tp) &&
                   st->width_s > 0.0 && st->width_s <= 1.0,
               "pulse parameters not finite or out of range");
    MC_REQUIRE(MC_IN(st->spin_sel, SEL_PAIR, SEL_SECOND) && MC_IN(st->spin_dir, -1, 1) &&
                   st->spin_skip >= 0 && st->spin_skip <= 1 && st->spin_ticks >= 0 &&
                   st->spin_ticks <= 100000 && st->spin_delay_ticks >= 0 &&
                   st->spin_delay_ticks <= 100000,
               "spin-rate control state out of range");
    MC_REQUIRE(MC_FINITE(st->spin_target_rpm) && MC_FINITE(st->spin_seen_tp) &&
                   MC_FINITE(st->spin_before_rpm) && MC_FINITE(st->spin_step_rpm) &&
                   MC_FINITE(st->spin_meas_rpm),
               "spin-rate control state not finite");
    (void)params;
    return 0;
}

const struct model_def toc_model = {
    .name = "toc",
    .title = "ACE transfer-orbit control: sun-synchronous precession, spin-rate control",
    .period_ns = MODEL_TICK_NS,
    .params_size = sizeof(struct toc_params),
    .params_fields = toc_fields,
    .check_params = check,
    .state_size = sizeof(struct toc_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct toc_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = toc_commands,
    .ncommands = 8,
    .command = command,
};

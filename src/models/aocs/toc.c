/* Transfer-orbit control of the ACE (paper IV.1.C, pre-operational phase): sun-synchronous
 * precession of the spin axis. Once per spin an REA fires a pulse of the commanded width whose
 * centre lies the commanded phase (degrees of spin) after the SSA sun pulse, for the commanded
 * number of spins: each pulse's torque is body-fixed across the spin axis, so firing it at the
 * same inertial azimuth every spin turns the angular momentum toward that azimuth. A lost sun
 * pulse (SSA invalid or a head switch) suspends the manoeuvre and says so.
 *
 * Runs every 10 ms, after the SSA and before the CPS, which fires the REAs of TOC.REA_MASK in the
 * same tick (the FDM applies them over the next 10 ms: a tick fires when its middle lies in the
 * pulse). */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"

struct toc_params {
    double max_width_ms; /* longest pulse allowed */
    unsigned max_count;  /* most pulses one manoeuvre may command */
    double min_period_s; /* spin periods accepted from the SSA ... */
    double max_period_s; /* ... (outside: no valid sun pulse) */
};

struct toc_io {
    pool_id pulse_t, period, valid;
    pool_id mask, mode, left, done, phase, width, rea;
};

enum { TOC_IDLE = 0, TOC_PRECESSION = 1 };

struct toc_state {
    int mode;
    double phase_deg, width_s;
    int count, left, done, rea;
    double fired_tp; /* centre time of the last pulse fired (-1e9 none) */
    int firing;
};

static const cyaml_schema_field_t toc_fields[] = {
    CYAML_FIELD_FLOAT("max_width_ms", CYAML_FLAG_DEFAULT, struct toc_params, max_width_ms),
    CYAML_FIELD_UINT("max_count", CYAML_FLAG_DEFAULT, struct toc_params, max_count),
    CYAML_FIELD_FLOAT("min_period_s", CYAML_FLAG_DEFAULT, struct toc_params, min_period_s),
    CYAML_FIELD_FLOAT("max_period_s", CYAML_FLAG_DEFAULT, struct toc_params, max_period_s),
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
    return 0;
}

static int sun_ok(const struct toc_params *p, const struct pool *pool, const struct toc_io *io)
{
    double per = pool_get(pool, io->period);
    return pool_get(pool, io->valid) > 0.5 && per >= p->min_period_s && per <= p->max_period_s;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct toc_state *st = sv;
    const struct toc_params *p = pv;
    const struct toc_io *io = iov;
    struct pool *pool = ctx->pool;
    double now = NS_TO_S(ctx->t_ns), mid = now + 0.5 * NS_TO_S(ctx->dt_ns);
    unsigned mask = 0;
    if (st->mode == TOC_PRECESSION) {
        if (!sun_ok(p, pool, io)) {
            st->mode = TOC_IDLE;
            st->firing = 0;
            evlog_add(ctx->log, ctx->t_ns, EV_WARNING, "toc", NULL,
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
                evlog_add(ctx->log, ctx->t_ns, EV_INFO, "toc", NULL,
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
}

enum { CMD_PHASE, CMD_WIDTH, CMD_COUNT, CMD_REA, CMD_START };
static const char *const toc_commands[] = {"prec_phase", "prec_width", "prec_count", "prec_rea",
                                           "prec_start"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct toc_state *st = sv;
    const struct toc_params *p = pv;
    const struct toc_io *io = iov;
    double v = cmd->value;
    if (cmd->handler != CMD_START && st->mode != TOC_IDLE)
        AOCS_WHY("a precession is running (stop it first: ACE_PREC_START STOP)");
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
    case CMD_START:
        if (v == 0.0) {
            if (st->mode != TOC_IDLE)
                evlog_add(ctx->log, ctx->t_ns, EV_INFO, "toc", NULL,
                          "precession stopped after %d pulses", st->done);
            st->mode = TOC_IDLE;
            st->firing = 0;
            break;
        }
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
        evlog_add(ctx->log, ctx->t_ns, EV_INFO, "toc", NULL,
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
    MC_REQUIRE(MC_IN(st->mode, TOC_IDLE, TOC_PRECESSION) && MC_IN(st->firing, 0, 1) &&
                   st->rea >= 1 && st->rea <= CPS_NUM_REA && st->count >= 0 && st->left >= 0 &&
                   st->left <= st->count && st->done >= 0,
               "mode, REA or counts out of range");
    MC_REQUIRE(MC_FINITE(st->phase_deg) && MC_FINITE(st->width_s) && MC_FINITE(st->fired_tp) &&
                   st->width_s > 0.0 && st->width_s <= 1.0,
               "pulse parameters not finite or out of range");
    (void)params;
    return 0;
}

const struct model_def toc_model = {
    .name = "toc",
    .title = "ACE transfer-orbit control: sun-synchronous precession pulses",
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
    .ncommands = 5,
    .command = command,
};

/* The space link's training faults (see lnk_model.h). */
#include "models/link/lnk_model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kernel/model_check.h"

/* Totals a snapshot may hold: whole numbers, at most a thousand frames per injection for far
 * longer than any session, and exact in a double. */
#define LNK_TOTAL_MAX 1e12

static const char *const pool_names[LNK_NFAULTS] = {"LINK.ANOM_TM_LOSS", "LINK.ANOM_TM_CORRUPT",
                                                    "LINK.ANOM_TC_LOSS", "LINK.ANOM_LOCKOUT"};

static const struct model_anomaly_param count_arg[] = {{"frames", "", 1, 1, 1000}};
static const struct model_anomaly anomalies[] = {
    {"tm_frame_loss", "the next FRAMES TM transfer frames are lost (the ground sees a gap)",
     count_arg, 1},
    {"tm_frame_corrupt", "the next FRAMES TM transfer frames arrive with a bit error (bad FECF)",
     count_arg, 1},
    {"tc_frame_loss", "the next FRAMES TC transfer frames received are lost before the FARM",
     count_arg, 1},
    {"farm_lockout", "FARM-1 goes into Lockout now (the ground must send Unlock)", NULL, 0},
};

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    (void)pv;
    struct lnk_io *io = iov;
    int rc = 0;
    for (int i = 0; i < LNK_NFAULTS; i++)
        rc |= model_out(s, &io->total[i], pool_names[i], "");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *init, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    (void)pv, (void)init, (void)err, (void)errlen;
    struct lnk_state *st = sv;
    const struct lnk_io *io = iov;
    memset(st, 0, sizeof(*st));
    for (int i = 0; i < LNK_NFAULTS; i++)
        pool_put(ctx->pool, io->total[i], 0.0, ctx->t_ns);
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    (void)pv;
    const struct lnk_state *st = sv;
    const struct lnk_io *io = iov;
    for (int i = 0; i < LNK_NFAULTS; i++)
        pool_put(ctx->pool, io->total[i], st->total[i], ctx->t_ns);
}

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    (void)pv, (void)ctx, (void)why, (void)whylen;
    struct lnk_state *st = sv;
    /* One-shot: injecting asks for more faults; clearing only ends the entry in `status`. */
    if (inject)
        st->total[index] += index == LNK_LOCKOUT ? 1.0 : args[0];
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): every total a whole number of faults in range,
 * since the TM/TC service takes what a total grew by as a count of frames to lose. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    (void)params;
    const struct lnk_state *st = state;
    for (int i = 0; i < LNK_NFAULTS; i++)
        MC_REQUIRE(isfinite(st->total[i]) && st->total[i] >= 0.0 && st->total[i] <= LNK_TOTAL_MAX &&
                       st->total[i] == floor(st->total[i]),
                   "%s total %g is not a whole number of faults from 0 to %g", anomalies[i].name,
                   st->total[i], LNK_TOTAL_MAX);
    return 0;
}

const struct model_def link_model = {
    .name = "link",
    .title = "space link faults for training: lost or damaged frames, FARM lockout",
    .period_ns = MS_TO_NS(10),
    .state_size = sizeof(struct lnk_state),
    .io_size = sizeof(struct lnk_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .anomalies = anomalies,
    .nanomalies = 4,
    .anomaly = anomaly,
    .state_ok = state_ok,
};

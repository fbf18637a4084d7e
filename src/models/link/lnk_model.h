/* Frame-level faults of the space link, for training (docs/link.md): the anomaly framework's way
 * into the link layer. Each anomaly asks the link for so many more lost or damaged frames (or one
 * FARM lockout); the model publishes the running totals as LINK.ANOM_*, which the TM/TC service
 * takes up on its next tick. Works in the ccsds profile; the packet profile has no frames. */
#ifndef ARTSS_LNK_MODEL_H
#define ARTSS_LNK_MODEL_H

#include "kernel/model.h"

enum lnk_fault { LNK_TM_LOSS, LNK_TM_CORRUPT, LNK_TC_LOSS, LNK_LOCKOUT, LNK_NFAULTS };

struct lnk_state {
    double total[LNK_NFAULTS]; /* frames (or lockouts) asked for since the start */
};

struct lnk_io {
    pool_id total[LNK_NFAULTS];
};

extern const struct model_def link_model;

#endif

/* COP-1's receiving end, FARM-1 (CCSDS 232.1-B), for one virtual channel: the receiver frame
 * sequence number V(R), the sliding window, the Open, Wait and Lockout states, and the CLCW that
 * reports them to the ground in every TM frame. Type-AD frames are accepted in sequence only,
 * Type-BD frames always, Type-BC frames carry Unlock and Set V(R). Plain data. */
#ifndef ARTSS_LK_FARM_H
#define ARTSS_LK_FARM_H

#include <stdbool.h>
#include <stdint.h>

#include "link/lk_tcframe.h"

enum lk_farm_state { LK_FARM_OPEN = 1, LK_FARM_WAIT = 2, LK_FARM_LOCKOUT = 3 };

struct lk_farm {
    uint8_t state; /* enum lk_farm_state */
    uint8_t vr;    /* V(R): N(S) of the next frame expected */
    uint8_t window;
    bool retransmit, wait, lockout;
    uint8_t farm_b; /* FARM-B counter, 2 bits */
    uint32_t ad_accepted, bd_accepted, bc_accepted, discarded;
};

/* What became of a frame, with the event of 232.1-B's state table it was. */
enum lk_farm_result {
    LK_FARM_ACCEPT_AD,  /* E1: N(S) = V(R), buffer free: pass on, V(R) + 1 */
    LK_FARM_ACCEPT_BD,  /* E6: bypass: pass on */
    LK_FARM_UNLOCK,     /* E7 */
    LK_FARM_SET_VR,     /* E8 */
    LK_FARM_NO_BUFFER,  /* E2: in sequence but nowhere to put it: Wait, retransmit */
    LK_FARM_AHEAD,      /* E3: in the positive window: a frame was lost, retransmit */
    LK_FARM_BEHIND,     /* E4: in the negative window: already had it */
    LK_FARM_LOCKED_OUT, /* E5: outside the window: Lockout */
    LK_FARM_IN_LOCKOUT, /* an AD frame while locked out, or one while waiting: discarded */
    LK_FARM_BC_INVALID, /* E9: a control command that is neither */
    LK_FARM_RESULT_N
};
const char *lk_farm_result_name(enum lk_farm_result r);
static inline bool lk_farm_passes(enum lk_farm_result r)
{
    return r == LK_FARM_ACCEPT_AD || r == LK_FARM_ACCEPT_BD;
}

void lk_farm_init(struct lk_farm *f, uint8_t window);
/* A valid frame (lk_tcf_parse said OK) with its data field; buffer_free says whether the
 * on-board command queue can take what it carries. */
enum lk_farm_result lk_farm_frame(struct lk_farm *f, const struct lk_tcf_hdr *h,
                                  const uint8_t *data, size_t n, bool buffer_free);
/* The 232.1-B buffer release: leaves Wait once the queue has room again. */
void lk_farm_buffer_free(struct lk_farm *f);
/* The CLCW (232.0-B 4.2.1) of virtual channel vcid. */
uint32_t lk_farm_clcw(const struct lk_farm *f, uint8_t vcid);

/* A CLCW taken apart, for the ground's side and the tests. */
struct lk_clcw {
    uint8_t type, version, status, cop, vcid;
    bool no_rf, no_bitlock, lockout, wait, retransmit;
    uint8_t farm_b, report;
};
void lk_clcw_decode(uint32_t w, struct lk_clcw *c);

#endif

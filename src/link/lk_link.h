/* The spacecraft's end of the space link for the `ccsds` profile: its profile, the TM frame
 * multiplexer, the FARM-1 of the TC virtual channel and the counters telemetered as LINK.*. The
 * TM/TC service owns one per spacecraft instance; plain data. */
#ifndef ARTSS_LK_LINK_H
#define ARTSS_LK_LINK_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "link/lk_code.h"
#include "link/lk_farm.h"
#include "link/lk_profile.h"
#include "link/lk_rs.h"
#include "link/lk_tcframe.h"
#include "link/lk_tmframe.h"

/* Reasons a CLTU or frame was refused, as telemetered in LINK.LAST_REJECT: the codes of
 * lk_tcf_err (1-8), then the CLTU's own and the FARM's discards. Never renumbered. */
enum lk_reject {
    LK_REJ_NONE = 0,
    LK_REJ_CLTU_BCH = 20,  /* CLTU with no decodable codeblock */
    LK_REJ_CLTU_LONG = 21, /* CLTU longer than a longest frame */
    LK_REJ_FARM_WAIT = 30, /* FARM discards (lk_farm_reject): no buffer, ahead, behind ... */
    LK_REJ_FARM_AHEAD = 31,
    LK_REJ_FARM_BEHIND = 32,
    LK_REJ_FARM_LOCKOUT = 33,
    LK_REJ_FARM_DISCARD = 34,
    LK_REJ_FARM_BC = 35,
    LK_REJ_NOT_PACKETS = 40, /* an accepted frame whose data is not whole TC packets */
};

struct lk_counters {
    uint32_t cltu_ok, cltu_rej, frame_ok, frame_rej;
    uint64_t skipped;     /* octets of the TC streams skipped while hunting */
    uint32_t last_reject; /* enum lk_reject or an lk_tcf_err code */
};

struct lk_link {
    struct lk_profile prof;
    struct lk_tm tm;
    struct lk_farm farm;
    struct lk_counters n;
    /* Frame-level anomalies (training): frames still to lose or damage. */
    uint32_t drop_tm, corrupt_tm, drop_tc;
};

void lk_link_init(struct lk_link *l, const struct lk_profile *p);
uint32_t lk_link_clcw(const struct lk_link *l);
/* The longest unit a TCP stream carries: marker, frame and Reed-Solomon check symbols. */
#define LK_CADU_MAX (LK_ASM_LEN + LK_TMF_MAX + LK_RS_PARITY_MAX)
/* Octets of one frame's unit on a TCP stream in this profile. */
size_t lk_link_unit_len(const struct lk_profile *p);
/* The octets of one frame on a TCP stream: the attached sync marker, then the frame with its
 * Reed-Solomon check symbols when the profile has the code, randomised when the profile says so
 * (the marker never is). out must hold lk_link_unit_len(p) octets; n is the profile's frame
 * length. Returns how many were written. */
size_t lk_link_wrap(const struct lk_profile *p, const uint8_t *frame, size_t n, uint8_t *out);
const char *lk_reject_name(uint32_t code);
enum lk_reject lk_farm_reject(enum lk_farm_result r);

#endif

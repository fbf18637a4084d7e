/* The spacecraft's link endpoint (see lk_link.h). */
#include "link/lk_link.h"

#include <string.h>

#include "tmtc/ccsds.h"

void lk_link_init(struct lk_link *l, const struct lk_profile *p)
{
    memset(l, 0, sizeof(*l));
    l->prof = *p;
    lk_tm_init(&l->tm, p);
    lk_farm_init(&l->farm, p->farm_window);
}

uint32_t lk_link_clcw(const struct lk_link *l)
{
    return lk_farm_clcw(&l->farm, l->prof.tc_vc);
}

size_t lk_link_unit_len(const struct lk_profile *p)
{
    return LK_ASM_LEN + p->tm_frame_len + (size_t)LK_RS_PARITY * p->tm_rs_depth;
}

size_t lk_link_wrap(const struct lk_profile *p, const uint8_t *frame, size_t n, uint8_t *out)
{
    ccsds_put32(out, LK_ASM);
    memcpy(out + LK_ASM_LEN, frame, n);
    if (p->tm_rs_depth != 0) {
        lk_rs_encode(out + LK_ASM_LEN, p->tm_rs_depth);
        n += (size_t)LK_RS_PARITY * p->tm_rs_depth;
    }
    if (p->tm_randomise) /* the whole codeblock, check symbols included (131.0-B 10.4) */
        lk_tm_randomise(out + LK_ASM_LEN, n);
    return LK_ASM_LEN + n;
}

enum lk_reject lk_farm_reject(enum lk_farm_result r)
{
    switch (r) {
    case LK_FARM_NO_BUFFER:
        return LK_REJ_FARM_WAIT;
    case LK_FARM_AHEAD:
        return LK_REJ_FARM_AHEAD;
    case LK_FARM_BEHIND:
        return LK_REJ_FARM_BEHIND;
    case LK_FARM_LOCKED_OUT:
        return LK_REJ_FARM_LOCKOUT;
    case LK_FARM_IN_LOCKOUT:
        return LK_REJ_FARM_DISCARD;
    case LK_FARM_BC_INVALID:
        return LK_REJ_FARM_BC;
    default:
        return LK_REJ_NONE;
    }
}

const char *lk_reject_name(uint32_t code)
{
    if (code > 0 && code < LK_TCF_ERR_N)
        return lk_tcf_err_name((enum lk_tcf_err)code);
    switch (code) {
    case LK_REJ_NONE:
        return "none";
    case LK_REJ_CLTU_BCH:
        return "CLTU: uncorrectable codeblock";
    case LK_REJ_CLTU_LONG:
        return "CLTU too long";
    case LK_REJ_FARM_WAIT:
        return lk_farm_result_name(LK_FARM_NO_BUFFER);
    case LK_REJ_FARM_AHEAD:
        return lk_farm_result_name(LK_FARM_AHEAD);
    case LK_REJ_FARM_BEHIND:
        return lk_farm_result_name(LK_FARM_BEHIND);
    case LK_REJ_FARM_LOCKOUT:
        return lk_farm_result_name(LK_FARM_LOCKED_OUT);
    case LK_REJ_FARM_DISCARD:
        return lk_farm_result_name(LK_FARM_IN_LOCKOUT);
    case LK_REJ_FARM_BC:
        return lk_farm_result_name(LK_FARM_BC_INVALID);
    case LK_REJ_NOT_PACKETS:
        return "frame data is not whole telecommand packets";
    default:
        return "?";
    }
}

/* FARM-1 state machine and the CLCW (see lk_farm.h). */
#include "link/lk_farm.h"

#include <string.h>

const char *lk_farm_result_name(enum lk_farm_result r)
{
    static const char *const names[] = {
        "accepted (AD)",
        "accepted (BD)",
        "unlock",
        "set V(R)",
        "no buffer: wait",
        "ahead of V(R): retransmit",
        "behind V(R): duplicate",
        "outside the window: lockout",
        "discarded in lockout or wait",
        "invalid control command",
    };
    return (unsigned)r < LK_FARM_RESULT_N ? names[r] : "?";
}

void lk_farm_init(struct lk_farm *f, uint8_t window)
{
    memset(f, 0, sizeof(*f));
    f->state = LK_FARM_OPEN;
    f->window = window;
}

void lk_farm_buffer_free(struct lk_farm *f)
{
    if (f->state == LK_FARM_WAIT) {
        f->wait = false;
        f->state = LK_FARM_OPEN;
    }
}

static enum lk_farm_result type_ad(struct lk_farm *f, uint8_t ns, bool buffer_free)
{
    unsigned d = (uint8_t)(ns - f->vr), pw = f->window / 2u, nw = f->window / 2u;
    if (f->state == LK_FARM_LOCKOUT)
        return LK_FARM_IN_LOCKOUT;
    if (d == 0) {
        if (f->state == LK_FARM_WAIT) /* until the buffer is released */
            return LK_FARM_IN_LOCKOUT;
        if (!buffer_free) {
            f->retransmit = f->wait = true;
            f->state = LK_FARM_WAIT;
            return LK_FARM_NO_BUFFER;
        }
        f->vr++;
        f->retransmit = false;
        return LK_FARM_ACCEPT_AD;
    }
    if (d < pw) {
        f->retransmit = true;
        return LK_FARM_AHEAD;
    }
    if (d >= 256u - nw)
        return LK_FARM_BEHIND;
    f->lockout = true;
    f->state = LK_FARM_LOCKOUT;
    return LK_FARM_LOCKED_OUT;
}

static enum lk_farm_result type_bc(struct lk_farm *f, const uint8_t *data, size_t n)
{
    uint8_t vr = 0;
    enum lk_bc bc = lk_bc_decode(data, n, &vr);
    if (bc == LK_BC_INVALID)
        return LK_FARM_BC_INVALID;
    f->farm_b = (uint8_t)((f->farm_b + 1u) & 3u);
    if (bc == LK_BC_UNLOCK) {
        f->lockout = f->wait = f->retransmit = false;
        f->state = LK_FARM_OPEN;
        return LK_FARM_UNLOCK;
    }
    if (f->state != LK_FARM_LOCKOUT) { /* Set V(R) does not lift a lockout: Unlock does */
        f->vr = vr;
        f->wait = f->retransmit = false;
        f->state = LK_FARM_OPEN;
    }
    return LK_FARM_SET_VR;
}

enum lk_farm_result lk_farm_frame(struct lk_farm *f, const struct lk_tcf_hdr *h,
                                  const uint8_t *data, size_t n, bool buffer_free)
{
    enum lk_farm_result r;
    if (buffer_free)
        lk_farm_buffer_free(f);
    if (!h->bypass) {
        r = type_ad(f, h->seq, buffer_free);
    } else if (h->ctrl) {
        r = type_bc(f, data, n);
    } else if (!buffer_free) {
        r = LK_FARM_NO_BUFFER; /* a BD frame has no retransmission: the ground must resend */
    } else {
        f->farm_b = (uint8_t)((f->farm_b + 1u) & 3u);
        r = LK_FARM_ACCEPT_BD;
    }
    if (r == LK_FARM_ACCEPT_AD)
        f->ad_accepted++;
    else if (r == LK_FARM_ACCEPT_BD)
        f->bd_accepted++;
    else if (r == LK_FARM_UNLOCK || r == LK_FARM_SET_VR)
        f->bc_accepted++;
    else
        f->discarded++;
    return r;
}

uint32_t lk_farm_clcw(const struct lk_farm *f, uint8_t vcid)
{
    /* type 0, version 00, status 000, COP in effect 01 (COP-1), VCID, spare 00 | flags: no RF
     * available 0, no bit lock 0 (a simulated link always has both), lockout, wait,
     * retransmit, FARM-B counter, spare | report value V(R). */
    return (1u << 24) | ((uint32_t)(vcid & 0x3Fu) << 18) | ((f->lockout ? 1u : 0u) << 13) |
           ((f->wait ? 1u : 0u) << 12) | ((f->retransmit ? 1u : 0u) << 11) |
           ((uint32_t)(f->farm_b & 3u) << 9) | f->vr;
}

void lk_clcw_decode(uint32_t w, struct lk_clcw *c)
{
    c->type = (uint8_t)(w >> 31);
    c->version = (uint8_t)((w >> 29) & 3u);
    c->status = (uint8_t)((w >> 26) & 7u);
    c->cop = (uint8_t)((w >> 24) & 3u);
    c->vcid = (uint8_t)((w >> 18) & 0x3Fu);
    c->no_rf = ((w >> 15) & 1u) != 0;
    c->no_bitlock = ((w >> 14) & 1u) != 0;
    c->lockout = ((w >> 13) & 1u) != 0;
    c->wait = ((w >> 12) & 1u) != 0;
    c->retransmit = ((w >> 11) & 1u) != 0;
    c->farm_b = (uint8_t)((w >> 9) & 3u);
    c->report = (uint8_t)(w & 0xFFu);
}

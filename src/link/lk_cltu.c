/* CLTU encoding and the receiver's hunt/decode state machine (see lk_cltu.h). */
#include "link/lk_cltu.h"

#include <string.h>

static const uint8_t start_seq[LK_CLTU_START_LEN] = {0xEB, 0x90};
static const uint8_t tail_seq[LK_CLTU_TAIL_LEN] = {0xC5, 0xC5, 0xC5, 0xC5, 0xC5, 0xC5, 0xC5, 0x79};

size_t lk_cltu_encode(const struct lk_profile *p, const uint8_t *data, size_t n, uint8_t *out,
                      size_t outlen)
{
    size_t nblk = (n + LK_BCH_INFO - 1) / LK_BCH_INFO;
    size_t total = LK_CLTU_START_LEN + nblk * LK_BCH_BLOCK + LK_CLTU_TAIL_LEN;
    if (total > outlen || n > LK_CLTU_INFO_MAX)
        return 0;
    uint8_t info[LK_CLTU_INFO_MAX + LK_BCH_INFO];
    memcpy(info, data, n);
    memset(info + n, LK_CLTU_FILL, nblk * LK_BCH_INFO - n);
    if (p->tc_randomise) /* over the whole information, fill included (231.0-B 6.2) */
        lk_tc_randomise(info, nblk * LK_BCH_INFO);
    memcpy(out, start_seq, LK_CLTU_START_LEN);
    uint8_t *o = out + LK_CLTU_START_LEN;
    for (size_t i = 0; i < nblk; i++, o += LK_BCH_BLOCK) {
        memcpy(o, info + i * LK_BCH_INFO, LK_BCH_INFO);
        o[LK_BCH_INFO] = lk_bch_parity(o);
    }
    memcpy(o, tail_seq, LK_CLTU_TAIL_LEN);
    return total;
}

const char *lk_cltu_ev_name(enum lk_cltu_ev e)
{
    static const char *const names[] = {"more", "complete", "uncorrectable codeblock",
                                        "CLTU too long"};
    return (unsigned)e <= LK_CLTU_TOO_LONG ? names[e] : "?";
}

void lk_cltu_rx_init(struct lk_cltu_rx *rx)
{
    memset(rx, 0, sizeof(*rx));
}

/* One complete codeblock: its data kept, or the CLTU ended. */
static bool codeblock(struct lk_cltu_rx *rx, const struct lk_profile *p, enum lk_cltu_ev *ev)
{
    rx->nblk = 0;
    rx->in_cltu = false; /* unless the block turns out to be data */
    if (memcmp(rx->blk, tail_seq, LK_BCH_BLOCK) == 0) {
        if (p->tc_randomise)
            lk_tc_randomise(rx->info, rx->ninfo);
        *ev = LK_CLTU_DONE;
        return true;
    }
    int rc = lk_bch_decode(rx->blk);
    if (rc < 0) {
        /* The tail is built to be uncorrectable, so a damaged tail lands here too: what was
         * received is still whole codeblocks, and the frame checks downstream judge it. */
        if (p->tc_randomise)
            lk_tc_randomise(rx->info, rx->ninfo);
        *ev = rx->ninfo > 0 ? LK_CLTU_DONE : LK_CLTU_BCH;
        return true;
    }
    if (rx->ninfo + LK_BCH_INFO > LK_CLTU_INFO_MAX) {
        *ev = LK_CLTU_TOO_LONG;
        return true;
    }
    rx->corrected += (uint64_t)rc;
    memcpy(rx->info + rx->ninfo, rx->blk, LK_BCH_INFO);
    rx->ninfo += LK_BCH_INFO;
    rx->in_cltu = true;
    return false;
}

size_t lk_cltu_rx_feed(struct lk_cltu_rx *rx, const struct lk_profile *p, const uint8_t *b,
                       size_t n, enum lk_cltu_ev *ev)
{
    *ev = LK_CLTU_MORE;
    for (size_t i = 0; i < n; i++) {
        if (!rx->in_cltu) {
            if (rx->have_prev && rx->prev == start_seq[0] && b[i] == start_seq[1]) {
                rx->in_cltu = true;
                rx->have_prev = false;
                rx->ninfo = rx->nblk = 0;
                rx->skipped--; /* the first octet of the start sequence was counted */
            } else {
                rx->prev = b[i];
                rx->have_prev = true;
                rx->skipped++;
            }
            continue;
        }
        rx->blk[rx->nblk++] = b[i];
        if (rx->nblk == LK_BCH_BLOCK && codeblock(rx, p, ev))
            return i + 1;
    }
    return n;
}

/* Communications Link Transmission Units (CCSDS 231.0-B): the start sequence, BCH codeblocks and
 * the tail sequence; encoding for the ground tools and tests, and the on-board receiver that hunts
 * for the start sequence in a byte stream, decodes codeblocks (correcting single bit errors) and
 * ends the CLTU at the tail sequence or at the first uncorrectable codeblock. */
#ifndef ARTSS_LK_CLTU_H
#define ARTSS_LK_CLTU_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "link/lk_code.h"
#include "link/lk_profile.h"

#define LK_CLTU_START_LEN 2
#define LK_CLTU_TAIL_LEN  8
#define LK_CLTU_FILL      0x55 /* completes the last codeblock (231.0-B 3.3.2.3) */
/* Information octets the receiver keeps: a longest frame and a codeblock of fill. */
#define LK_CLTU_INFO_MAX (LK_TCF_MAX + LK_BCH_INFO)
#define LK_CLTU_MAX                                                                                \
    (LK_CLTU_START_LEN + (LK_CLTU_INFO_MAX / LK_BCH_INFO + 1) * LK_BCH_BLOCK + LK_CLTU_TAIL_LEN)

/* Encodes n octets (randomised first when the profile says so). Returns the CLTU's length, or 0
 * when it does not fit outlen. */
size_t lk_cltu_encode(const struct lk_profile *p, const uint8_t *data, size_t n, uint8_t *out,
                      size_t outlen);

enum lk_cltu_ev {
    LK_CLTU_MORE,    /* all input taken, nothing finished */
    LK_CLTU_DONE,    /* a CLTU ended with its tail sequence: info/ninfo hold its data */
    LK_CLTU_BCH,     /* an uncorrectable codeblock that is not the tail: the CLTU is abandoned */
    LK_CLTU_TOO_LONG /* more codeblocks than a longest frame needs: abandoned */
};
const char *lk_cltu_ev_name(enum lk_cltu_ev e);

struct lk_cltu_rx {
    bool in_cltu;
    uint8_t prev; /* last octet while hunting (start sequence spans two) */
    bool have_prev;
    uint8_t blk[LK_BCH_BLOCK];
    size_t nblk;
    uint8_t info[LK_CLTU_INFO_MAX];
    size_t ninfo;
    uint64_t skipped;   /* octets outside any CLTU */
    uint64_t corrected; /* codeblocks with a corrected bit */
};

void lk_cltu_rx_init(struct lk_cltu_rx *rx);
/* Takes octets until something happens; returns how many it took and sets *ev. After DONE the
 * data (derandomised when the profile says so) is in rx->info, rx->ninfo octets, until the next
 * call. */
size_t lk_cltu_rx_feed(struct lk_cltu_rx *rx, const struct lk_profile *p, const uint8_t *b,
                       size_t n, enum lk_cltu_ev *ev);

#endif

/* Attached sync marker, randomisers and BCH(63,56) (see lk_code.h). */
#include "link/lk_code.h"

static void xor_seq(uint8_t *buf, size_t n, const uint8_t seq[255])
{
    /* A period at a time: a plain loop the compiler can vectorise. */
    for (size_t off = 0; off < n; off += 255) {
        size_t m = n - off < 255 ? n - off : 255;
        for (size_t i = 0; i < m; i++)
            buf[off + i] ^= seq[i];
    }
}

void lk_tm_randomise(uint8_t *buf, size_t n)
{
    xor_seq(buf, n, lk_tm_pn);
}

void lk_tc_randomise(uint8_t *buf, size_t n)
{
    xor_seq(buf, n, lk_tc_pn);
}

/* Remainder (7 bits) of the 56 information bits times x^7 divided by g(x); g without its x^7 term
 * is x^6 + x^2 + 1 = 0x45. */
static unsigned bch_remainder(const uint8_t info[LK_BCH_INFO])
{
    unsigned r = 0;
    for (int i = 0; i < LK_BCH_INFO; i++)
        for (int b = 7; b >= 0; b--) {
            unsigned fb = ((r >> 6) ^ ((unsigned)info[i] >> b)) & 1u;
            r = (r << 1) & 0x7Fu;
            if (fb)
                r ^= 0x45u;
        }
    return r;
}

uint8_t lk_bch_parity(const uint8_t info[LK_BCH_INFO])
{
    return (uint8_t)((~bch_remainder(info) & 0x7Fu) << 1);
}

int lk_bch_decode(uint8_t block[LK_BCH_BLOCK])
{
    /* The code is linear and the complement cancels in the XOR, so the syndrome of a block with
     * one error is the remainder of that error alone. */
    unsigned syn = ((unsigned)(block[7] ^ lk_bch_parity(block)) >> 1) & 0x7Fu;
    if (syn == 0)
        return 0;
    for (int j = 0; j < 7; j++)
        if (syn == (1u << j)) { /* the error is in parity bit j (bit j+1 of the octet) */
            block[7] ^= (uint8_t)(1u << (j + 1));
            return 1;
        }
    uint8_t e[LK_BCH_INFO] = {0};
    for (int i = 0; i < LK_BCH_INFO * 8; i++) {
        e[i / 8] = (uint8_t)(0x80u >> (i % 8));
        if (bch_remainder(e) == syn) {
            block[i / 8] ^= e[i / 8];
            return 1;
        }
        e[i / 8] = 0;
    }
    return -1;
}

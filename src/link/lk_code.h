/* Channel coding of the space link: the attached sync marker (CCSDS 131.0-B), the TM and TC
 * pseudo-randomisers (CCSDS 131.0-B section 10, CCSDS 231.0-B section 6) and the BCH(63,56)
 * code of the CLTU codeblocks (CCSDS 231.0-B section 3). Pure functions on byte buffers. */
#ifndef ARTSS_LK_CODE_H
#define ARTSS_LK_CODE_H

#include <stddef.h>
#include <stdint.h>

#define LK_ASM_LEN 4
#define LK_ASM     0x1ACFFC1Du /* attached sync marker of an uncoded or RS-coded TM frame */

/* One period of each sequence (lk_pn.c). */
extern const uint8_t lk_tm_pn[255];
extern const uint8_t lk_tc_pn[255];

/* XOR with the 255-bit sequence of h(x) = x^8 + x^7 + x^5 + x^3 + 1 from the all-ones state
 * (131.0-B); randomising and derandomising are the same operation. */
void lk_tm_randomise(uint8_t *buf, size_t n);
/* The same with the TC sequence, h(x) = x^8 + x^6 + x^4 + x^3 + x^2 + x + 1 (231.0-B). */
void lk_tc_randomise(uint8_t *buf, size_t n);

#define LK_BCH_INFO  7 /* information octets of a codeblock */
#define LK_BCH_BLOCK 8 /* with the parity octet: 7 complemented parity bits and a filler 0 */

/* The parity octet of 56 information bits: the remainder of info(x) x^7 by
 * g(x) = x^7 + x^6 + x^2 + 1, complemented, then the filler bit 0. */
uint8_t lk_bch_parity(const uint8_t info[LK_BCH_INFO]);

/* Checks a codeblock and corrects a single bit error in place (the filler bit is ignored).
 * Returns 0 when it was clean, 1 when one bit was corrected, -1 when it is uncorrectable. */
int lk_bch_decode(uint8_t block[LK_BCH_BLOCK]);

#endif

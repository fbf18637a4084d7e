/* The Reed-Solomon (255,223) code of CCSDS 131.0-B section 4 on TM transfer frames, as an option
 * of the link profile: E = 16 (16 symbol errors corrected per codeword), dual-basis symbols,
 * interleaving depth I of 1 to 5 or 8, no virtual fill (the frame is exactly 223 x I octets).
 * The arithmetic is libfec's (encode_rs_ccsds / decode_rs_ccsds); this module interleaves. */
#ifndef ARTSS_LK_RS_H
#define ARTSS_LK_RS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define LK_RS_K          223 /* information symbols of a codeword */
#define LK_RS_PARITY     32  /* check symbols of a codeword (2E) */
#define LK_RS_DEPTH_MAX  8
#define LK_RS_PARITY_MAX (LK_RS_PARITY * LK_RS_DEPTH_MAX)

/* Whether depth is one 131.0-B allows. */
bool lk_rs_depth_ok(unsigned depth);
/* Appends the 32 x depth check symbols, interleaved, after the 223 x depth octets of cb. */
void lk_rs_encode(uint8_t *cb, unsigned depth);
/* Corrects the codeblock of 255 x depth octets in place. Returns the symbols corrected, or -1
 * when a codeword held more errors than the code corrects (cb is then left as it came). */
int lk_rs_decode(uint8_t *cb, unsigned depth);

#endif

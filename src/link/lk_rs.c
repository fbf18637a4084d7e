/* Reed-Solomon coding of TM frames (see lk_rs.h). Codeword j of a codeblock takes octets j,
 * j + I, j + 2I ... of the frame and its check symbols likewise after it (131.0-B 4.3). */
#include "link/lk_rs.h"

#include <fec.h>
#include <string.h>

bool lk_rs_depth_ok(unsigned depth)
{
    return (depth >= 1 && depth <= 5) || depth == 8;
}

void lk_rs_encode(uint8_t *cb, unsigned depth)
{
    uint8_t word[LK_RS_K + LK_RS_PARITY];
    for (unsigned j = 0; j < depth; j++) {
        for (unsigned k = 0; k < LK_RS_K; k++)
            word[k] = cb[j + depth * k];
        encode_rs_ccsds(word, word + LK_RS_K, 0);
        for (unsigned k = 0; k < LK_RS_PARITY; k++)
            cb[LK_RS_K * depth + j + depth * k] = word[LK_RS_K + k];
    }
}

int lk_rs_decode(uint8_t *cb, unsigned depth)
{
    uint8_t word[LK_RS_DEPTH_MAX][LK_RS_K + LK_RS_PARITY];
    int fixed = 0;
    for (unsigned j = 0; j < depth; j++) {
        for (unsigned k = 0; k < LK_RS_K + LK_RS_PARITY; k++)
            word[j][k] = cb[j + depth * k];
        int n = decode_rs_ccsds(word[j], NULL, 0, 0);
        if (n < 0)
            return -1;
        fixed += n;
    }
    /* Only a codeblock whose every codeword decoded is written back. */
    for (unsigned j = 0; j < depth; j++)
        for (unsigned k = 0; k < LK_RS_K + LK_RS_PARITY; k++)
            cb[j + depth * k] = word[j][k];
    return fixed;
}

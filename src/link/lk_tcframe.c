/* TC transfer frame header, checks and building (see lk_tcframe.h). */
#include "link/lk_tcframe.h"

#include <string.h>

#include "tmtc/ccsds.h"

const char *lk_tcf_err_name(enum lk_tcf_err e)
{
    static const char *const names[] = {
        "ok",
        "frame too short",
        "length field past the data",
        "frame too long",
        "bad FECF",
        "bad version or frame type",
        "wrong spacecraft id",
        "unknown virtual channel",
        "segmented or MAP not 0",
    };
    return (unsigned)e < LK_TCF_ERR_N ? names[e] : "?";
}

static size_t overhead(const struct lk_profile *p, bool ctrl)
{
    /* Control commands travel without a segment header (232.0-B 4.1.3.2.3). */
    return LK_TCF_HDR + (p->tc_segment_header && !ctrl ? 1u : 0u) + (p->tc_fecf ? 2u : 0u);
}

enum lk_tcf_err lk_tcf_parse(const struct lk_profile *p, const uint8_t *b, size_t n,
                             struct lk_tcf_hdr *h, const uint8_t **data, size_t *datalen)
{
    memset(h, 0, sizeof(*h));
    if (n < LK_TCF_HDR)
        return LK_TCF_SHORT;
    uint16_t w0 = ccsds_get16(b), w1 = ccsds_get16(b + 2);
    h->version = (uint8_t)(w0 >> 14);
    h->bypass = ((w0 >> 13) & 1u) != 0;
    h->ctrl = ((w0 >> 12) & 1u) != 0;
    h->scid = (uint16_t)(w0 & 0x3FFu);
    h->vcid = (uint8_t)(w1 >> 10);
    h->len = (uint16_t)((w1 & 0x3FFu) + 1u);
    h->seq = b[4];
    if (h->len > n)
        return LK_TCF_LENGTH;
    if (h->len > p->tc_frame_max)
        return LK_TCF_LONG;
    if (h->len <= overhead(p, h->ctrl))
        return LK_TCF_SHORT;
    if (p->tc_fecf && ccsds_crc16(b, h->len - 2u, 0xFFFF) != ccsds_get16(b + h->len - 2))
        return LK_TCF_CRC;
    if (h->version != 0 || (h->ctrl && !h->bypass))
        return LK_TCF_VERSION;
    if (h->scid != p->scid)
        return LK_TCF_SCID;
    if (h->vcid != p->tc_vc)
        return LK_TCF_VCID;
    size_t off = LK_TCF_HDR;
    if (p->tc_segment_header && !h->ctrl) {
        if (b[off] != 0xC0) /* sequence flags 11 (unsegmented), MAP ID 0 */
            return LK_TCF_SEGMENT;
        off++;
    }
    *data = b + off;
    *datalen = h->len - overhead(p, h->ctrl);
    return LK_TCF_OK;
}

size_t lk_tcf_build(const struct lk_profile *p, const struct lk_tcf_hdr *h, const uint8_t *data,
                    size_t n, uint8_t *out, size_t outlen)
{
    size_t total = overhead(p, h->ctrl) + n;
    if (total > outlen || total > p->tc_frame_max || total > LK_TCF_MAX)
        return 0;
    ccsds_put16(out, (uint16_t)(((h->version & 3u) << 14) | ((h->bypass ? 1u : 0u) << 13) |
                                ((h->ctrl ? 1u : 0u) << 12) | (h->scid & 0x3FFu)));
    ccsds_put16(out + 2, (uint16_t)(((h->vcid & 0x3Fu) << 10) | ((total - 1u) & 0x3FFu)));
    out[4] = h->seq;
    size_t off = LK_TCF_HDR;
    if (p->tc_segment_header && !h->ctrl)
        out[off++] = 0xC0;
    memcpy(out + off, data, n);
    off += n;
    if (p->tc_fecf) {
        ccsds_put16(out + off, ccsds_crc16(out, off, 0xFFFF));
        off += 2;
    }
    return off;
}

enum lk_bc lk_bc_decode(const uint8_t *d, size_t n, uint8_t *vr)
{
    if (n == 1 && d[0] == 0x00)
        return LK_BC_UNLOCK;
    if (n == 3 && d[0] == 0x82 && d[1] == 0x00) {
        *vr = d[2];
        return LK_BC_SET_VR;
    }
    return LK_BC_INVALID;
}

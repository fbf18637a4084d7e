/* PUS-C report packets (see lk_pus.h). */
#include "link/lk_pus.h"

#include <string.h>

static const uint8_t kinds[LK_PUS_KINDS][2] = {
    {1, 1}, {1, 2},  {1, 3}, {1, 4}, {1, 5}, {1, 6}, {1, 7},
    {1, 8}, {3, 25}, {5, 1}, {5, 2}, {5, 3}, {9, 2}, {17, 2},
};

void lk_pus_init(struct lk_pus *p, uint16_t apid)
{
    memset(p, 0, sizeof(*p));
    p->apid = apid;
}

void lk_pus_kind(enum lk_pus_kind k, uint8_t *service, uint8_t *subtype)
{
    *service = kinds[k][0];
    *subtype = kinds[k][1];
}

size_t lk_pus_report(struct lk_pus *p, enum lk_pus_kind k, struct ccsds_cuc t, const uint8_t *data,
                     size_t n, uint8_t *out, size_t outlen)
{
    size_t total = LK_PUS_TM_HDR + n + 2;
    if (total > outlen)
        return 0;
    struct ccsds_hdr h = {0, 0, true, p->apid, 3, p->seq, (uint16_t)(total - 7)};
    p->seq = (uint16_t)((p->seq + 1) & CCSDS_SEQ_MASK);
    ccsds_hdr_put(&h, out);
    uint8_t *s = out + CCSDS_PRIMARY_LEN;
    s[0] = 0x20; /* PUS version 2, spacecraft time reference status 0 (not used) */
    s[1] = kinds[k][0];
    s[2] = kinds[k][1];
    ccsds_put16(s + 3, p->counter[k]++);
    ccsds_put16(s + 5, LK_PUS_DEST);
    ccsds_cuc_put(t, s + 7);
    if (n > 0) /* TM[17,2] has no data (and data may be NULL) */
        memcpy(out + LK_PUS_TM_HDR, data, n);
    ccsds_put16(out + total - 2, ccsds_crc16(out, total - 2, 0xFFFF));
    p->sent[k]++;
    return total;
}

size_t lk_pus_verification(uint8_t *out, const uint8_t req_id[LK_PUS_REQ_ID_LEN], bool failure,
                           uint16_t code, bool progress, uint8_t step)
{
    size_t n = LK_PUS_REQ_ID_LEN;
    memcpy(out, req_id, n);
    if (progress)
        out[n++] = step;
    if (failure) {
        ccsds_put16(out + n, code);
        n += 2;
    }
    return n;
}

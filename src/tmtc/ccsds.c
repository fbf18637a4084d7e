/* CCSDS packet primary header, CUC time code and the ECSS CRC-16 (see ccsds.h). */
#include "tmtc/ccsds.h"

#include <math.h>

uint16_t ccsds_crc16(const uint8_t *buf, size_t len, uint16_t crc)
{
    /* A byte at a time without a table: the eight shift-and-XOR steps of polynomial 0x1021
     * folded into three XORs (the polynomial's terms x^12 and x^5 are where the shifts come
     * from). TM frames of a kilobyte go through this for every frame. */
    for (size_t i = 0; i < len; i++) {
        unsigned c = ((unsigned)crc >> 8 | (unsigned)crc << 8) & 0xFFFFu;
        c ^= buf[i];
        c ^= (c & 0xFFu) >> 4;
        c ^= (c << 12) & 0xFFFFu;
        c ^= (c & 0xFFu) << 5;
        crc = (uint16_t)c;
    }
    return crc;
}

void ccsds_hdr_put(const struct ccsds_hdr *h, uint8_t out[CCSDS_PRIMARY_LEN])
{
    uint16_t w0 = (uint16_t)(((h->version & 7u) << 13) | ((h->type & 1u) << 12) |
                             ((h->sec_hdr ? 1u : 0u) << 11) | (h->apid & CCSDS_APID_MAX));
    uint16_t w1 = (uint16_t)(((h->seq_flags & 3u) << 14) | (h->seq_count & CCSDS_SEQ_MASK));
    ccsds_put16(out, w0);
    ccsds_put16(out + 2, w1);
    ccsds_put16(out + 4, h->data_len);
}

void ccsds_hdr_get(const uint8_t in[CCSDS_PRIMARY_LEN], struct ccsds_hdr *h)
{
    uint16_t w0 = ccsds_get16(in), w1 = ccsds_get16(in + 2);
    h->version = (uint8_t)(w0 >> 13);
    h->type = (uint8_t)((w0 >> 12) & 1u);
    h->sec_hdr = ((w0 >> 11) & 1u) != 0;
    h->apid = (uint16_t)(w0 & CCSDS_APID_MAX);
    h->seq_flags = (uint8_t)(w1 >> 14);
    h->seq_count = (uint16_t)(w1 & CCSDS_SEQ_MASK);
    h->data_len = ccsds_get16(in + 4);
}

/* Julian date of 1958-01-01T00:00:00 TAI, the CUC level-1 epoch. */
#define JD_1958 2436204.5

struct ccsds_cuc ccsds_cuc_from_tai(double tai1, double tai2)
{
    /* Subtract the whole days first so the seconds keep the precision of the two-part date. */
    double days = (tai1 - JD_1958) + tai2;
    double whole = floor(days);
    double sec_of_day = (days - whole) * 86400.0;
    double s = whole * 86400.0 + floor(sec_of_day);
    double frac = sec_of_day - floor(sec_of_day);
    struct ccsds_cuc c;
    c.coarse = s <= 0.0 ? 0u : (s >= 4294967295.0 ? 0xFFFFFFFFu : (uint32_t)s);
    double f = floor(frac * 65536.0);
    c.fine = (uint16_t)(f > 65535.0 ? 65535.0 : (f < 0.0 ? 0.0 : f));
    return c;
}

void ccsds_cuc_put(struct ccsds_cuc c, uint8_t out[CCSDS_CUC_LEN])
{
    ccsds_put32(out, c.coarse);
    ccsds_put16(out + 4, c.fine);
}

struct ccsds_cuc ccsds_cuc_get(const uint8_t in[CCSDS_CUC_LEN])
{
    struct ccsds_cuc c = {ccsds_get32(in), ccsds_get16(in + 4)};
    return c;
}

double ccsds_cuc_seconds(struct ccsds_cuc c)
{
    return (double)c.coarse + (double)c.fine / 65536.0;
}

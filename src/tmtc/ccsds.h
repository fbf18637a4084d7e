/* CCSDS Space Packet framing shared by telemetry and telecommand: the 6-byte primary header
 * (CCSDS 133.0-B), the CUC time code of the telemetry secondary header (CCSDS 301.0-B) and the
 * ECSS packet error control (CRC-16-CCITT, polynomial 0x1021, initial value 0xFFFF).
 * Pure functions on byte buffers: no state, no allocation. */
#ifndef ARTSS_CCSDS_H
#define ARTSS_CCSDS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define CCSDS_PRIMARY_LEN 6
#define CCSDS_CUC_LEN     6    /* 4 octets coarse seconds + 2 octets fine (1/65536 s) */
#define CCSDS_CUC_PFIELD  0x1E /* implicit: level 1 (TAI, 1958 epoch), 4 coarse, 2 fine octets */
#define CCSDS_APID_MAX    0x7FF
#define CCSDS_SEQ_MASK    0x3FFF

struct ccsds_hdr {
    uint8_t version; /* 3 bits, always 0 */
    uint8_t type;    /* 0 telemetry, 1 telecommand */
    bool sec_hdr;
    uint16_t apid;      /* 11 bits */
    uint8_t seq_flags;  /* 2 bits, 3 = unsegmented */
    uint16_t seq_count; /* 14 bits */
    uint16_t data_len;  /* the packet data field length minus 1, as in the header */
};

/* CRC-16-CCITT (ECSS-E-ST-70-41C packet error control) of len bytes, starting from crc (0xFFFF for
 * a fresh computation). */
uint16_t ccsds_crc16(const uint8_t *buf, size_t len, uint16_t crc);

/* Writes the 6 header bytes. Fields are masked to their widths. */
void ccsds_hdr_put(const struct ccsds_hdr *h, uint8_t out[CCSDS_PRIMARY_LEN]);
void ccsds_hdr_get(const uint8_t in[CCSDS_PRIMARY_LEN], struct ccsds_hdr *h);

/* Total packet length in bytes that a header announces (data_len + 7). */
static inline size_t ccsds_total_len(const struct ccsds_hdr *h)
{
    return (size_t)h->data_len + 7u;
}

/* CUC time: TAI seconds since 1958-01-01T00:00:00 TAI. */
struct ccsds_cuc {
    uint32_t coarse;
    uint16_t fine; /* units of 2^-16 s */
};

/* From a two-part TAI Julian date (as simtime_tai gives). Fine is rounded down, so the time code
 * never runs ahead of the sample. */
struct ccsds_cuc ccsds_cuc_from_tai(double tai1, double tai2);
void ccsds_cuc_put(struct ccsds_cuc c, uint8_t out[CCSDS_CUC_LEN]);
struct ccsds_cuc ccsds_cuc_get(const uint8_t in[CCSDS_CUC_LEN]);
double ccsds_cuc_seconds(struct ccsds_cuc c);

/* Big-endian helpers. */
static inline void ccsds_put16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
}
static inline uint16_t ccsds_get16(const uint8_t *p)
{
    return (uint16_t)((p[0] << 8) | p[1]);
}
static inline void ccsds_put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}
static inline uint32_t ccsds_get32(const uint8_t *p)
{
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
}

#endif

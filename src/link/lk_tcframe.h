/* TC transfer frames (CCSDS 232.0-B): the 5-octet primary header, the optional one-octet segment
 * header, the frame error control field, and the control commands of COP-1 carried in Type-BC
 * frames (Unlock, Set V(R)). Pure functions on byte buffers. */
#ifndef ARTSS_LK_TCFRAME_H
#define ARTSS_LK_TCFRAME_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "link/lk_profile.h"

#define LK_TCF_HDR 5

struct lk_tcf_hdr {
    uint8_t version; /* 2 bits, 00 */
    bool bypass;     /* 1: Type-B (BD or BC) */
    bool ctrl;       /* 1: control command (BC) */
    uint16_t scid;   /* 10 bits */
    uint8_t vcid;    /* 6 bits */
    uint16_t len;    /* whole frame in octets (the field holds len - 1) */
    uint8_t seq;     /* frame sequence number N(S) */
};

enum lk_tcf_err {
    LK_TCF_OK,
    LK_TCF_SHORT,   /* fewer octets than a header and what the profile adds */
    LK_TCF_LENGTH,  /* the length field runs past the octets received */
    LK_TCF_LONG,    /* longer than the profile's frame_max */
    LK_TCF_CRC,     /* frame error control field wrong */
    LK_TCF_VERSION, /* version not 00, or control command flag without bypass */
    LK_TCF_SCID,    /* another spacecraft's frame */
    LK_TCF_VCID,    /* a virtual channel this spacecraft does not serve */
    LK_TCF_SEGMENT, /* segment header not "unsegmented", or a MAP other than 0 */
    LK_TCF_ERR_N
};
const char *lk_tcf_err_name(enum lk_tcf_err e);

/* The frame at the start of buf (n octets available; more frames may follow): checks it against
 * the profile and sets the data field (after the segment header, before the FECF). h->len tells
 * the octets it took, even for most errors, so that a caller can look for the next frame. */
enum lk_tcf_err lk_tcf_parse(const struct lk_profile *p, const uint8_t *buf, size_t n,
                             struct lk_tcf_hdr *h, const uint8_t **data, size_t *datalen);

/* Builds a frame of h's type around data (segment header and FECF as the profile says). Returns
 * its length, or 0 when it does not fit outlen or the profile's frame_max. */
size_t lk_tcf_build(const struct lk_profile *p, const struct lk_tcf_hdr *h, const uint8_t *data,
                    size_t n, uint8_t *out, size_t outlen);

/* COP-1 control commands (232.0-B 4.1.3.3): Unlock is one octet 0x00; Set V(R) is 0x82 0x00 V. */
enum lk_bc { LK_BC_INVALID, LK_BC_UNLOCK, LK_BC_SET_VR };
enum lk_bc lk_bc_decode(const uint8_t *data, size_t n, uint8_t *vr);

#endif

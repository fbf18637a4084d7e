/* TM transfer frames (CCSDS 132.0-B): the 6-octet primary header, the operational control field
 * (here always a CLCW) and the frame error control field, and the on-board multiplexer that packs
 * space packets into the fixed-length frames of a virtual channel, packets spanning frames, with
 * the first header pointer telling the ground where the first packet starts. The multiplexer's
 * state is plain data; nothing allocates. */
#ifndef ARTSS_LK_TMFRAME_H
#define ARTSS_LK_TMFRAME_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "link/lk_profile.h"

#define LK_TMF_HDR      6
#define LK_FHP_NONE     0x7FF /* no packet starts in this frame (a continuation) */
#define LK_FHP_IDLE     0x7FE /* only idle data */
#define LK_IDLE_APID    0x7FF /* the idle packet's APID (133.0-B) */
#define LK_IDLE_PKT_MIN 7     /* primary header and one octet */

struct lk_tmf_hdr {
    uint16_t scid; /* 10 bits */
    uint8_t vcid;  /* 3 bits */
    bool ocf;
    uint8_t mc, vc; /* master and virtual channel frame counts */
    uint16_t fhp;   /* first header pointer, 11 bits (the data field status is otherwise
                       0 0 0 11: no secondary header, packets in forward order) */
};

void lk_tmf_hdr_put(const struct lk_tmf_hdr *h, uint8_t out[LK_TMF_HDR]);

enum lk_tmf_err { LK_TMF_OK, LK_TMF_LENGTH, LK_TMF_CRC, LK_TMF_VERSION, LK_TMF_SCID, LK_TMF_OCF };
const char *lk_tmf_err_name(enum lk_tmf_err e);

/* Checks one frame of exactly the profile's length: version 00, the spacecraft id, the OCF flag
 * the profile says, the FECF. Fills h, the data field and the CLCW (0 without an OCF). */
enum lk_tmf_err lk_tmf_parse(const struct lk_profile *p, const uint8_t *f, size_t n,
                             struct lk_tmf_hdr *h, const uint8_t **data, size_t *datalen,
                             uint32_t *clcw);

/* One virtual channel's frame under construction. */
struct lk_tmvc {
    uint8_t vcid;
    uint8_t count; /* VC frame count of the next frame */
    uint16_t fill; /* octets of the data field used */
    uint16_t fhp;  /* LK_FHP_NONE until a packet starts in the frame */
    uint8_t data[LK_TMF_MAX];
};

#define LK_VC_N 8 /* virtual channels of a TM master channel (3-bit VCID) */

struct lk_tm {
    uint8_t mc; /* master channel frame count of the next frame */
    uint64_t frames, idle_frames;
    struct lk_tmvc vc[LK_VC_N]; /* by VCID: logical channels that share one share its frames */
};

typedef void (*lk_frame_fn)(void *ctx, const uint8_t *frame, size_t n);

void lk_tm_init(struct lk_tm *t, const struct lk_profile *p);
/* Appends one packet to a virtual channel; every frame it fills is finished with the CLCW given
 * and handed to fn. */
void lk_tm_put(struct lk_tm *t, const struct lk_profile *p, unsigned vcid, const uint8_t *pkt,
               size_t n, uint32_t clcw, lk_frame_fn fn, void *ctx);
/* Completes a partly filled frame with an idle packet and sends it, so that no packet waits for
 * later traffic. Returns whether a frame went out. */
bool lk_tm_flush(struct lk_tm *t, const struct lk_profile *p, unsigned vcid, uint32_t clcw,
                 lk_frame_fn fn, void *ctx);
/* An idle frame on the idle virtual channel (first header pointer LK_FHP_IDLE): keeps the CLCW
 * flowing when there is nothing to send. */
void lk_tm_idle(struct lk_tm *t, const struct lk_profile *p, uint32_t clcw, lk_frame_fn fn,
                void *ctx);

#endif

/* TM transfer frame header, checks and the packet multiplexer (see lk_tmframe.h). */
#include "link/lk_tmframe.h"

#include <string.h>

#include "tmtc/ccsds.h"

void lk_tmf_hdr_put(const struct lk_tmf_hdr *h, uint8_t out[LK_TMF_HDR])
{
    /* version 00 | SCID 10 | VCID 3 | OCF flag 1 */
    ccsds_put16(out,
                (uint16_t)(((h->scid & 0x3FFu) << 4) | ((h->vcid & 7u) << 1) | (h->ocf ? 1u : 0u)));
    out[2] = h->mc;
    out[3] = h->vc;
    /* secondary header 0, sync flag 0, packet order 0, segment length id 11, FHP */
    ccsds_put16(out + 4, (uint16_t)((3u << 11) | (h->fhp & 0x7FFu)));
}

const char *lk_tmf_err_name(enum lk_tmf_err e)
{
    static const char *const names[] = {
        "ok",          "wrong length",        "bad FECF",
        "bad version", "wrong spacecraft id", "OCF flag not as configured"};
    return (unsigned)e <= LK_TMF_OCF ? names[e] : "?";
}

enum lk_tmf_err lk_tmf_parse(const struct lk_profile *p, const uint8_t *f, size_t n,
                             struct lk_tmf_hdr *h, const uint8_t **data, size_t *datalen,
                             uint32_t *clcw)
{
    if (n != p->tm_frame_len)
        return LK_TMF_LENGTH;
    if (p->tm_fecf && ccsds_crc16(f, n - 2, 0xFFFF) != ccsds_get16(f + n - 2))
        return LK_TMF_CRC;
    uint16_t w0 = ccsds_get16(f);
    if ((w0 >> 14) != 0)
        return LK_TMF_VERSION;
    h->scid = (uint16_t)((w0 >> 4) & 0x3FFu);
    h->vcid = (uint8_t)((w0 >> 1) & 7u);
    h->ocf = (w0 & 1u) != 0;
    h->mc = f[2];
    h->vc = f[3];
    h->fhp = (uint16_t)(ccsds_get16(f + 4) & 0x7FFu);
    if (h->scid != p->scid)
        return LK_TMF_SCID;
    if (h->ocf != p->tm_ocf)
        return LK_TMF_OCF;
    *data = f + LK_TMF_HDR;
    *datalen = lk_profile_tm_data_len(p);
    *clcw = p->tm_ocf ? ccsds_get32(f + LK_TMF_HDR + *datalen) : 0;
    return LK_TMF_OK;
}

void lk_tm_init(struct lk_tm *t, const struct lk_profile *p)
{
    (void)p;
    memset(t, 0, sizeof(*t));
    for (int i = 0; i < LK_VC_N; i++) {
        t->vc[i].vcid = (uint8_t)i;
        t->vc[i].fhp = LK_FHP_NONE;
    }
}

/* Header, data field, OCF and FECF of one frame, out to fn. */
static void send_frame(struct lk_tm *t, const struct lk_profile *p, uint8_t vcid, uint8_t *count,
                       uint16_t fhp, const uint8_t *data, uint32_t clcw, lk_frame_fn fn, void *ctx)
{
    uint8_t f[LK_TMF_MAX];
    size_t dl = lk_profile_tm_data_len(p);
    struct lk_tmf_hdr h = {p->scid, vcid, p->tm_ocf, t->mc, *count, fhp};
    lk_tmf_hdr_put(&h, f);
    memcpy(f + LK_TMF_HDR, data, dl);
    size_t n = LK_TMF_HDR + dl;
    if (p->tm_ocf) {
        ccsds_put32(f + n, clcw);
        n += 4;
    }
    if (p->tm_fecf) {
        ccsds_put16(f + n, ccsds_crc16(f, n, 0xFFFF));
        n += 2;
    }
    t->mc++;
    (*count)++;
    t->frames++;
    fn(ctx, f, n);
}

void lk_tm_put(struct lk_tm *t, const struct lk_profile *p, unsigned vcid, const uint8_t *pkt,
               size_t n, uint32_t clcw, lk_frame_fn fn, void *ctx)
{
    struct lk_tmvc *v = &t->vc[vcid % LK_VC_N];
    size_t dl = lk_profile_tm_data_len(p);
    if (v->fhp == LK_FHP_NONE)
        v->fhp = v->fill; /* this packet is the first to start in the frame */
    while (n > 0) {
        size_t k = dl - v->fill < n ? dl - v->fill : n;
        memcpy(v->data + v->fill, pkt, k);
        v->fill = (uint16_t)(v->fill + k);
        pkt += k;
        n -= k;
        if (v->fill == dl) {
            send_frame(t, p, v->vcid, &v->count, v->fhp, v->data, clcw, fn, ctx);
            v->fill = 0;
            v->fhp = LK_FHP_NONE; /* the rest of this packet continues the next frame */
        }
    }
}

/* An idle packet (133.0-B: APID all ones) of n >= 7 octets, data 0x55... */
static void idle_packet(uint8_t *out, size_t n)
{
    struct ccsds_hdr h = {0, 0, false, LK_IDLE_APID, 3, 0, (uint16_t)(n - CCSDS_PRIMARY_LEN - 1)};
    ccsds_hdr_put(&h, out);
    memset(out + CCSDS_PRIMARY_LEN, 0x55, n - CCSDS_PRIMARY_LEN);
}

bool lk_tm_flush(struct lk_tm *t, const struct lk_profile *p, unsigned vcid, uint32_t clcw,
                 lk_frame_fn fn, void *ctx)
{
    struct lk_tmvc *v = &t->vc[vcid % LK_VC_N];
    size_t dl = lk_profile_tm_data_len(p);
    bool sent = false;
    /* An idle packet needs 7 octets: with less room it spills into one more frame, which the
     * second pass fills (the data field is at least LK_TMF_MIN - 12 = 20 octets). */
    while (v->fill > 0) {
        uint8_t idle[LK_TMF_MAX];
        size_t room = dl - v->fill;
        size_t k = room < LK_IDLE_PKT_MIN ? LK_IDLE_PKT_MIN : room;
        idle_packet(idle, k);
        lk_tm_put(t, p, vcid, idle, k, clcw, fn, ctx);
        sent = true;
    }
    return sent;
}

void lk_tm_idle(struct lk_tm *t, const struct lk_profile *p, uint32_t clcw, lk_frame_fn fn,
                void *ctx)
{
    uint8_t data[LK_TMF_MAX];
    size_t dl = lk_profile_tm_data_len(p);
    idle_packet(data, dl);
    /* The idle channel's frame count lives with the master channel's: one per spacecraft. */
    uint8_t count = (uint8_t)t->idle_frames;
    send_frame(t, p, p->vc_idle, &count, LK_FHP_IDLE, data, clcw, fn, ctx);
    t->idle_frames++;
}

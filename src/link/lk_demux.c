/* Ground-side TM deframing and packet extraction (see lk_demux.h). */
#include "link/lk_demux.h"

#include <stdio.h>
#include <string.h>

#include "link/lk_code.h"
#include "tmtc/ccsds.h"

void lk_demux_init(struct lk_demux *d, const struct lk_profile *p, lk_packet_fn on_packet,
                   lk_problem_fn on_problem, void *ctx)
{
    memset(d, 0, sizeof(*d));
    d->p = *p;
    d->on_packet = on_packet;
    d->on_problem = on_problem;
    d->ctx = ctx;
}

static void problem(struct lk_demux *d, uint64_t off, const char *what)
{
    if (d->on_problem != NULL)
        d->on_problem(d->ctx, off, what);
}

/* Appends data to a virtual channel's packet, handing every completed packet on. */
static void vc_data(struct lk_demux *d, struct lk_demux_vc *v, unsigned vcid, const uint8_t *b,
                    size_t n)
{
    while (n > 0) {
        if (v->need == 0) { /* the header first, possibly split over two frames */
            size_t k = CCSDS_PRIMARY_LEN - v->len < n ? CCSDS_PRIMARY_LEN - v->len : n;
            memcpy(v->pkt + v->len, b, k);
            v->len += k;
            b += k;
            n -= k;
            if (v->len < CCSDS_PRIMARY_LEN)
                return;
            v->need = (size_t)ccsds_get16(v->pkt + 4) + 7u;
            if (v->need > LK_DEMUX_PKT_MAX) {
                d->dropped_packets++;
                v->synced = false; /* wait for the next first header pointer */
                v->len = v->need = 0;
                return;
            }
        }
        size_t k = v->need - v->len < n ? v->need - v->len : n;
        memcpy(v->pkt + v->len, b, k);
        v->len += k;
        b += k;
        n -= k;
        if (v->len == v->need) {
            bool idle = (ccsds_get16(v->pkt) & 0x7FFu) == LK_IDLE_APID;
            if (!idle && d->on_packet != NULL) {
                d->packets++;
                d->on_packet(d->ctx, vcid, v->pkt, v->len);
            }
            v->len = v->need = 0;
        }
    }
}

bool lk_demux_frame(struct lk_demux *d, const uint8_t *f, size_t n, uint64_t off)
{
    struct lk_tmf_hdr h;
    const uint8_t *data;
    size_t dl;
    char what[120];
    uint32_t clcw = d->last_clcw;
    enum lk_tmf_err e = lk_tmf_parse(&d->p, f, n, &h, &data, &dl, &clcw);
    if (e == LK_TMF_SCID && d->shared) { /* checked after the FECF: a good frame */
        d->other_frames++;
        return true;
    }
    d->last_clcw = clcw;
    if (e != LK_TMF_OK) {
        d->bad_frames++;
        snprintf(what, sizeof(what), "bad TM frame: %s", lk_tmf_err_name(e));
        problem(d, off, what);
        /* Whatever packet was being rebuilt on any channel may have lost a piece. */
        for (int i = 0; i < 8; i++)
            d->vc[i].synced = false;
        return false;
    }
    d->frames++;
    if (d->have_mc && h.mc != (uint8_t)(d->last_mc + 1)) {
        unsigned lost = (uint8_t)(h.mc - d->last_mc - 1);
        d->mc_missing += lost;
        snprintf(what, sizeof(what), "master channel gap: %u frames missing", lost);
        problem(d, off, what);
    }
    d->have_mc = true;
    d->last_mc = h.mc;
    if (h.fhp == LK_FHP_IDLE) {
        d->idle_frames++;
        return true;
    }
    struct lk_demux_vc *v = &d->vc[h.vcid];
    if (v->have_count && h.vc != (uint8_t)(v->last_count + 1)) {
        d->vc_missing += (uint8_t)(h.vc - v->last_count - 1);
        v->synced = false; /* the packet in progress lost its middle */
    }
    v->have_count = true;
    v->last_count = h.vc;
    if (!v->synced) {
        if (h.fhp == LK_FHP_NONE || h.fhp >= dl)
            return true;
        v->len = v->need = 0;
        v->synced = true;
        data += h.fhp;
        dl -= h.fhp;
    } else if (h.fhp != LK_FHP_NONE && h.fhp < dl) {
        /* Cross-check: the packet we were completing must end where the pointer says. */
        size_t rest = v->need > 0 ? v->need - v->len : 0;
        bool header_split = v->need == 0 && v->len > 0; /* its length is still unknown */
        if (!header_split && rest != h.fhp) {
            problem(d, off,
                    "first header pointer disagrees with the packet lengths: resynchronised");
            v->len = v->need = 0;
            data += h.fhp;
            dl -= h.fhp;
        }
    }
    vc_data(d, v, h.vcid, data, dl);
    return true;
}

void lk_demux_stream(struct lk_demux *d, const uint8_t *b, size_t n)
{
    size_t unit = lk_link_unit_len(&d->p), cb = unit - LK_ASM_LEN;
    while (n > 0) {
        size_t k = sizeof(d->buf) - d->len < n ? sizeof(d->buf) - d->len : n;
        memcpy(d->buf + d->len, b, k);
        d->len += k;
        b += k;
        n -= k;
        size_t off = 0;
        while (d->len - off >= unit) {
            if (ccsds_get32(d->buf + off) != LK_ASM) {
                off++; /* hunt for the marker, one octet at a time */
                d->skipped++;
                continue;
            }
            uint8_t f[LK_TMF_MAX + LK_RS_PARITY_MAX];
            memcpy(f, d->buf + off + LK_ASM_LEN, cb);
            if (d->p.tm_randomise)
                lk_tm_randomise(f, cb);
            if (d->p.tm_rs_depth != 0) {
                int fixed = lk_rs_decode(f, d->p.tm_rs_depth);
                if (fixed < 0) {
                    /* Beyond the code: the frame is taken as received, for its FECF to judge. */
                    d->rs_failed++;
                    problem(d, d->offset + off, "Reed-Solomon codeblock uncorrectable");
                } else {
                    d->rs_corrected += (uint64_t)fixed;
                }
            }
            /* A frame that fails its checks may have been a false marker: look again from the
             * next octet rather than lose a real one inside it. */
            if (lk_demux_frame(d, f, d->p.tm_frame_len, d->offset + off)) {
                off += unit;
            } else {
                off++;
                d->skipped++;
            }
        }
        memmove(d->buf, d->buf + off, d->len - off);
        d->len -= off;
        d->offset += off;
    }
}

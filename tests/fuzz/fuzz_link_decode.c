/* libFuzzer target: the space link's decoders on outside input. Byte 0 picks the profile options
 * (randomisers, segment header, FECF, frame length); the rest is fed as a TC byte stream to the
 * CLTU receiver, whose every CLTU goes through TC frame checks and FARM-1 as on board, and the
 * same bytes as a TM stream to the ground deframer (lk_demux) and to the TC packet
 * synchroniser. Nothing may crash, overrun or hang. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "link/lk_cltu.h"
#include "link/lk_demux.h"
#include "link/lk_farm.h"
#include "link/lk_pktsync.h"
#include "link/lk_tcframe.h"

static void on_packet(void *ctx, unsigned vcid, const uint8_t *p, size_t n)
{
    (void)vcid;
    size_t *total = ctx;
    *total += n + p[0] * 0u; /* touch the packet: ASan sees an out-of-bounds hand-over */
}

static void take_frames(const struct lk_profile *p, struct lk_farm *farm, const uint8_t *b,
                        size_t n)
{
    for (size_t off = 0; off < n;) {
        struct lk_tcf_hdr h;
        const uint8_t *d = NULL;
        size_t dl = 0;
        enum lk_tcf_err e = lk_tcf_parse(p, b + off, n - off, &h, &d, &dl);
        if (e == LK_TCF_SHORT || e == LK_TCF_LENGTH || h.len == 0)
            return;
        if (e == LK_TCF_OK) {
            if (dl > 0)
                (void)(d[0] + d[dl - 1]);
            lk_farm_frame(farm, &h, d, dl, (b[off] & 1u) != 0);
        }
        off += h.len;
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    struct lk_profile p;
    lk_profile_default(&p);
    p.kind = LK_PROFILE_CCSDS;
    p.tc_randomise = data[0] & 1u;
    p.tm_randomise = (data[0] >> 1) & 1u;
    p.tc_segment_header = (data[0] >> 2) & 1u;
    p.tc_fecf = (data[0] >> 3) & 1u;
    p.tm_frame_len = (uint16_t)(LK_TMF_MIN + (data[0] >> 4) * 16);
    data++;
    size--;
    static struct lk_cltu_rx rx;
    static struct lk_demux dm;
    struct lk_farm farm;
    lk_cltu_rx_init(&rx);
    lk_farm_init(&farm, 10);
    for (size_t off = 0; off < size;) {
        enum lk_cltu_ev ev;
        off += lk_cltu_rx_feed(&rx, &p, data + off, size - off, &ev);
        if (ev == LK_CLTU_DONE)
            take_frames(&p, &farm, rx.info, rx.ninfo);
    }
    size_t total = 0;
    lk_demux_init(&dm, &p, on_packet, NULL, &total);
    lk_demux_stream(&dm, data, size);
    if (size >= p.tm_frame_len)
        lk_demux_frame(&dm, data, p.tm_frame_len, 0);
    struct lk_pktsync ps;
    lk_pktsync_init(&ps, 16);
    size_t off = 0, len;
    enum lk_ps_ev ev;
    while (off < size && (ev = lk_pktsync_next(&ps, data + off, size - off, &len)) != LK_PS_NEED) {
        if (ev == LK_PS_PACKET && (data[off] & 1u))
            lk_pktsync_lost(&ps), len = 1;
        off += len;
    }
    return 0;
}

/* Space link layer costs (issue 13): TM frame generation (multiplexing minor frame packets into
 * 1115-octet frames with OCF and FECF, flushing with idle packets, then the sync marker and the
 * randomiser), the ground's deframing of the same stream, and the on-board TC side per frame
 * (CLTU reception with BCH decoding, frame checks, FARM-1). Prints microseconds per frame and
 * the ratio to the 2 s (or 0.25 s dwell) a frame has in real time.
 *     build/bench/bench_lk [ITERATIONS] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "link/lk_cltu.h"
#include "link/lk_demux.h"
#include "link/lk_farm.h"
#include "link/lk_link.h"
#include "tmtc/tc.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

struct out {
    uint8_t stream[1 << 16];
    size_t len;
    uint64_t frames;
    const struct lk_profile *p;
};

static void to_stream(void *ctx, const uint8_t *f, size_t n)
{
    struct out *o = ctx;
    if (o->len + n + LK_ASM_LEN > sizeof(o->stream))
        o->len = 0;
    o->len += lk_link_wrap(o->p, f, n, o->stream + o->len);
    o->frames++;
}

static void count_packet(void *ctx, unsigned vcid, const uint8_t *p, size_t n)
{
    (void)vcid, (void)p;
    *(size_t *)ctx += n;
}

int main(int argc, char **argv)
{
    long iters = argc > 1 ? atol(argv[1]) : 200000;
    struct lk_profile p;
    lk_profile_default(&p);
    p.kind = LK_PROFILE_CCSDS;
    p.tm_randomise = true;
    p.tc_randomise = true;
    static struct lk_link l;
    static struct out o;
    lk_link_init(&l, &p);
    o.p = &p;
    uint8_t pkt[270] = {0x08, 100, 0xC0, 0, 0x01, 0x07};
    for (int i = 6; i < 270; i++)
        pkt[i] = (uint8_t)(i * 13);
    /* TM: one minor frame packet and a flush, as every 2 s of simulation time. */
    double t0 = now_s();
    for (long i = 0; i < iters; i++) {
        lk_tm_put(&l.tm, &p, 0, pkt, sizeof(pkt), lk_link_clcw(&l), to_stream, &o);
        lk_tm_flush(&l.tm, &p, 0, lk_link_clcw(&l), to_stream, &o);
    }
    double t1 = now_s();
    double us_frame = (t1 - t0) / (double)o.frames * 1e6;
    /* Ground: deframe a stream of those frames. */
    static struct lk_demux d;
    size_t bytes = 0;
    lk_demux_init(&d, &p, count_packet, NULL, &bytes);
    o.len = 0;
    lk_tm_put(&l.tm, &p, 0, pkt, sizeof(pkt), 0, to_stream, &o);
    lk_tm_flush(&l.tm, &p, 0, 0, to_stream, &o);
    size_t unit = o.len;
    double t2 = now_s();
    for (long i = 0; i < iters; i++)
        lk_demux_stream(&d, o.stream, unit);
    double t3 = now_s();
    /* TC: a CLTU with one Type-AD frame holding a 19-octet telecommand, through BCH, frame
     * checks and FARM-1 (V(R) follows, so every frame is accepted). */
    uint8_t tcp[TC_PKT_LEN], frame[64], cltu[LK_CLTU_MAX];
    tc_encode(16, 1, true, 1, 0, tcp, sizeof(tcp));
    static struct lk_cltu_rx rx;
    struct lk_farm farm;
    lk_farm_init(&farm, 10);
    lk_cltu_rx_init(&rx);
    long accepted = 0;
    double tc_s = 0.0;
    for (long i = 0; i < iters; i++) {
        struct lk_tcf_hdr h = {.scid = p.scid, .seq = (uint8_t)i};
        size_t fl = lk_tcf_build(&p, &h, tcp, sizeof(tcp), frame, sizeof(frame));
        size_t cl = lk_cltu_encode(&p, frame, fl, cltu, sizeof(cltu));
        double a = now_s();
        enum lk_cltu_ev ev;
        lk_cltu_rx_feed(&rx, &p, cltu, cl, &ev);
        struct lk_tcf_hdr g;
        const uint8_t *data;
        size_t dl;
        if (ev == LK_CLTU_DONE &&
            lk_tcf_parse(&p, rx.info, rx.ninfo, &g, &data, &dl) == LK_TCF_OK &&
            lk_farm_frame(&farm, &g, data, dl, true) == LK_FARM_ACCEPT_AD)
            accepted++;
        tc_s += now_s() - a;
    }
    printf("link layer (%ld iterations, frames of %u octets, randomised):\n", iters,
           p.tm_frame_len);
    printf("  TM frame generation (mux, OCF, FECF, ASM, randomiser): %.2f us per frame "
           "(%.0f frames per CPU second)\n",
           us_frame, 1e6 / us_frame);
    printf("  ground deframing and packet extraction: %.2f us per frame\n",
           (t3 - t2) / (double)iters / (double)(unit / (LK_ASM_LEN + p.tm_frame_len)) * 1e6);
    printf("  TC: CLTU (%zu octets) BCH decode + frame checks + FARM-1: %.2f us per frame, %ld of "
           "%ld accepted\n",
           (size_t)(2 + 8 * ((LK_TCF_HDR + 1 + TC_PKT_LEN + 2 + 6) / 7) + 8),
           tc_s / (double)iters * 1e6, accepted, iters);
    printf("  share of real time at 1x (one frame per 2 s): %.5f %%\n", us_frame / 2e6 * 100.0);
    return accepted == iters ? 0 : 1;
}

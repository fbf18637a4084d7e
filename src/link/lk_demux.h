/* The ground's end of the TM link: finds the attached sync marker in a byte stream (or takes one
 * bare frame per datagram), derandomises, checks each frame, follows the master channel frame
 * count, and rebuilds the space packets of every virtual channel from the first header pointer
 * and the packet lengths, across frame boundaries. Used by artss-tmdump and fuzzed
 * (tests/fuzz/fuzz_link_decode.c). Plain data, no allocation. */
#ifndef ARTSS_LK_DEMUX_H
#define ARTSS_LK_DEMUX_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "link/lk_link.h"
#include "link/lk_profile.h"
#include "link/lk_tmframe.h"

#define LK_DEMUX_PKT_MAX 4096 /* longest packet rebuilt; longer ones are dropped and counted */

struct lk_demux_vc {
    bool synced, have_count;
    uint8_t last_count;
    uint8_t pkt[LK_DEMUX_PKT_MAX];
    size_t len, need; /* octets held; octets the packet has in all (0: header incomplete) */
};

typedef void (*lk_packet_fn)(void *ctx, unsigned vcid, const uint8_t *pkt, size_t n);
/* Something wrong, with the stream offset of the frame it concerns. */
typedef void (*lk_problem_fn)(void *ctx, uint64_t offset, const char *what);

struct lk_demux {
    struct lk_profile p;
    lk_packet_fn on_packet;
    lk_problem_fn on_problem;
    void *ctx;
    uint8_t buf[2 * LK_CADU_MAX];
    size_t len;
    uint64_t offset; /* of buf[0] in the stream */
    bool have_mc;
    uint8_t last_mc;
    uint32_t last_clcw;
    uint64_t frames, idle_frames, bad_frames, mc_missing, vc_missing, skipped, packets,
        dropped_packets;
    uint64_t rs_corrected, rs_failed; /* symbols corrected; codeblocks beyond the code */
    /* A shared port (several spacecraft on one stream): a good frame of another spacecraft id
     * is that spacecraft's master channel, skipped and counted, not a bad frame. */
    bool shared;
    uint64_t other_frames;
    struct lk_demux_vc vc[8];
};

void lk_demux_init(struct lk_demux *d, const struct lk_profile *p, lk_packet_fn on_packet,
                   lk_problem_fn on_problem, void *ctx);
/* A TCP stream: ASM, frame, ASM, frame ... with anything in between skipped (counted). */
void lk_demux_stream(struct lk_demux *d, const uint8_t *b, size_t n);
/* One frame as a datagram carries it (no ASM, not randomised). Returns false when it failed its
 * checks. */
bool lk_demux_frame(struct lk_demux *d, const uint8_t *f, size_t n, uint64_t offset);

#endif

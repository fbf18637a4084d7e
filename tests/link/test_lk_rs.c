/* The Reed-Solomon (255,223) option of the TM link (CCSDS 131.0-B section 4). The standard gives
 * no worked codeword, so the checks are the code's defining properties: it is linear (the check
 * symbols of a XOR b are those of a XOR those of b; of zeros, zeros), it corrects any 16 symbol
 * errors per codeword (E = 16) at every interleaving depth, and it refuses a codeword with 17
 * (beyond half the minimum distance 33) leaving the codeblock as it came. End to end, frames
 * wrapped with the code and the randomiser come out of the ground demultiplexer whole through
 * symbol errors and garbage between units. */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

#include "link/lk_demux.h"
#include "link/lk_link.h"
#include "link/lk_rs.h"
#include "tmtc/ccsds.h"

/* A deterministic pseudo-random octet stream (xorshift), so failures reproduce. */
static uint32_t rnd(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

static void fill(uint8_t *b, size_t n, uint32_t seed)
{
    for (size_t i = 0; i < n; i++)
        b[i] = (uint8_t)rnd(&seed);
}

static void test_code_is_linear(void **st)
{
    (void)st;
    static const unsigned depths[] = {1, 2, 3, 4, 5, 8};
    for (size_t d = 0; d < sizeof(depths) / sizeof(depths[0]); d++) {
        unsigned I = depths[d];
        size_t k = LK_RS_K * I, n = k + LK_RS_PARITY * I;
        uint8_t a[255 * 8], b[255 * 8], c[255 * 8];
        fill(a, k, 7u + I);
        fill(b, k, 1234u + I);
        for (size_t i = 0; i < k; i++)
            c[i] = a[i] ^ b[i];
        lk_rs_encode(a, I);
        lk_rs_encode(b, I);
        lk_rs_encode(c, I);
        for (size_t i = k; i < n; i++)
            assert_int_equal(c[i], a[i] ^ b[i]);
        memset(a, 0, n);
        lk_rs_encode(a, I);
        for (size_t i = k; i < n; i++)
            assert_int_equal(a[i], 0);
        assert_int_equal(lk_rs_decode(c, I), 0); /* a codeword as encoded needs no correction */
    }
}

/* Puts `errors` symbol errors at distinct positions of codeword j (of depth I) of cb. */
static void spoil(uint8_t *cb, unsigned I, unsigned j, int errors, uint32_t seed)
{
    bool hit[255] = {false};
    for (int e = 0; e < errors;) {
        unsigned pos = rnd(&seed) % 255u;
        if (hit[pos])
            continue;
        hit[pos] = true;
        cb[j + I * pos] ^= (uint8_t)(1u + rnd(&seed) % 255u); /* never 0: a real error */
        e++;
    }
}

static void test_sixteen_errors_per_codeword_are_corrected(void **st)
{
    (void)st;
    static const unsigned depths[] = {1, 5, 8};
    for (size_t d = 0; d < sizeof(depths) / sizeof(depths[0]); d++) {
        unsigned I = depths[d];
        size_t n = 255u * I;
        uint8_t good[255 * 8], cb[255 * 8];
        fill(good, LK_RS_K * I, 99u + I);
        lk_rs_encode(good, I);
        memcpy(cb, good, n);
        for (unsigned j = 0; j < I; j++)
            spoil(cb, I, j, 16, 500u + j);
        assert_int_equal(lk_rs_decode(cb, I), 16 * (int)I);
        assert_memory_equal(cb, good, n);
    }
}

static void test_seventeen_errors_are_refused_untouched(void **st)
{
    (void)st;
    unsigned I = 5;
    uint8_t cb[255 * 5], before[255 * 5];
    fill(cb, LK_RS_K * I, 42u);
    lk_rs_encode(cb, I);
    spoil(cb, I, 0, 3, 1u);
    spoil(cb, I, 3, 17, 2u);
    memcpy(before, cb, sizeof(cb));
    assert_int_equal(lk_rs_decode(cb, I), -1);
    assert_memory_equal(cb, before, sizeof(cb));
}

static void test_depths_and_frame_lengths(void **st)
{
    (void)st;
    for (unsigned I = 0; I <= 9; I++)
        assert_int_equal(lk_rs_depth_ok(I), (I >= 1 && I <= 5) || I == 8);
    struct lk_profile p;
    lk_profile_default(&p);
    p.kind = LK_PROFILE_CCSDS;
    p.tm_rs_depth = 5;
    assert_int_equal(lk_link_unit_len(&p), 4 + 1115 + 160);
}

struct got {
    int packets;
    size_t octets;
};

static void on_packet(void *ctx, unsigned vcid, const uint8_t *pkt, size_t n)
{
    (void)vcid;
    (void)pkt;
    struct got *g = ctx;
    g->packets++;
    g->octets += n;
}

static void on_problem(void *ctx, uint64_t offset, const char *what)
{
    (void)ctx;
    (void)offset;
    (void)what;
}

struct frames {
    uint8_t f[8][LK_TMF_MAX];
    int n;
};

static void to_frames(void *ctx, const uint8_t *f, size_t n)
{
    struct frames *s = ctx;
    assert_true(s->n < 8);
    assert_int_equal(n, 1115);
    memcpy(s->f[s->n++], f, n);
}

static void test_stream_through_errors_and_garbage(void **st)
{
    (void)st;
    struct lk_profile p;
    lk_profile_default(&p);
    p.kind = LK_PROFILE_CCSDS;
    p.scid = 0x2A;
    p.tm_rs_depth = 5;
    p.tm_randomise = true;
    static struct lk_tm tm;
    static struct frames fr;
    lk_tm_init(&tm, &p);
    uint8_t pk[500];
    for (int k = 0; k < 6; k++) { /* 3000 octets of packets: three frames' worth */
        struct ccsds_hdr h = {0, 0, true, 100, 3, (uint16_t)k, (uint16_t)(sizeof(pk) - 7)};
        ccsds_hdr_put(&h, pk);
        fill(pk + 6, sizeof(pk) - 6, 77u + (uint32_t)k);
        lk_tm_put(&tm, &p, 0, pk, sizeof(pk), 0x01000000u, to_frames, &fr);
    }
    assert_true(lk_tm_flush(&tm, &p, 0, 0x01000000u, to_frames, &fr));
    static uint8_t stream[8 * (LK_CADU_MAX + 16)];
    size_t len = 0, unit = lk_link_unit_len(&p);
    for (int i = 0; i < fr.n; i++) {
        memset(stream + len, 0x5A, 9); /* garbage between units */
        len += 9;
        assert_int_equal(lk_link_wrap(&p, fr.f[i], 1115, stream + len), unit);
        /* Errors on the channel, after coding: 10 symbols in each of the five codewords. */
        for (unsigned j = 0; j < 5; j++)
            spoil(stream + len + LK_ASM_LEN, 5, j, 10, 900u + (uint32_t)(i * 5) + j);
        len += unit;
    }
    static struct lk_demux dm;
    struct got g = {0, 0};
    lk_demux_init(&dm, &p, on_packet, on_problem, &g);
    lk_demux_stream(&dm, stream, len);
    assert_int_equal(dm.frames, (uint64_t)fr.n);
    assert_int_equal(dm.bad_frames, 0);
    assert_int_equal(dm.rs_failed, 0);
    assert_int_equal(dm.rs_corrected, (uint64_t)fr.n * 50u);
    assert_true(g.packets >= 6); /* the six, then the idle packet of the flush */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_code_is_linear),
        cmocka_unit_test(test_sixteen_errors_per_codeword_are_corrected),
        cmocka_unit_test(test_seventeen_errors_are_refused_untouched),
        cmocka_unit_test(test_depths_and_frame_lengths),
        cmocka_unit_test(test_stream_through_errors_and_garbage),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* Channel coding against CCSDS 131.0-B and 231.0-B: the pseudo-randomiser's published first 40
 * bits, its period and involution, BCH(63,56) parity, single-error correction at every position,
 * double-error detection (the code's minimum distance is 4), and CLTUs end to end through the
 * receiver with garbage around them. */
#include "testutil.h"

#include <string.h>

#include "link/lk_cltu.h"
#include "link/lk_code.h"
#include "tmtc/ccsds.h"

static void test_tm_randomiser_first_40_bits(void **st)
{
    (void)st;
    /* 131.0-B-4 section 10.4.1 gives the sequence's start: 1111 1111 0100 1000 0000 1110 1100
     * 0000 1001 1010 ... */
    uint8_t b[5] = {0};
    lk_tm_randomise(b, sizeof(b));
    const uint8_t want[5] = {0xFF, 0x48, 0x0E, 0xC0, 0x9A};
    assert_memory_equal(b, want, 5);
}

/* The shift register of the polynomial, run here, against the tables the link uses. */
static void lfsr(unsigned taps, uint8_t *out, size_t n)
{
    unsigned reg = 0xFF;
    for (size_t i = 0; i < n; i++) {
        unsigned byte = 0;
        for (int b = 0; b < 8; b++) {
            byte = (byte << 1) | (reg & 1u);
            unsigned fb = (unsigned)__builtin_parity(reg & taps);
            reg = (reg >> 1) | (fb << 7);
        }
        out[i] = (uint8_t)byte;
    }
}

static void test_tables_are_the_shift_registers(void **st)
{
    (void)st;
    uint8_t tm[255], tc[255];
    lfsr(0x01u | 0x08u | 0x20u | 0x80u, tm, 255);                 /* x^8 + x^7 + x^5 + x^3 + 1 */
    lfsr(0x01u | 0x02u | 0x04u | 0x08u | 0x10u | 0x40u, tc, 255); /* + x^6 + x^4 + ... + x + 1 */
    assert_memory_equal(tm, lk_tm_pn, 255);
    assert_memory_equal(tc, lk_tc_pn, 255);
}

static void test_crc_bytewise_equals_bitwise(void **st)
{
    (void)st;
    uint8_t b[300];
    for (int i = 0; i < 300; i++)
        b[i] = (uint8_t)(i * 97 + 5);
    unsigned crc = 0xFFFF;
    for (int i = 0; i < 300; i++) {
        crc ^= (unsigned)b[i] << 8;
        for (int k = 0; k < 8; k++)
            crc = (crc & 0x8000u) ? ((crc << 1) ^ 0x1021u) & 0xFFFFu : (crc << 1) & 0xFFFFu;
    }
    assert_int_equal(ccsds_crc16(b, 300, 0xFFFF), crc);
    assert_int_equal(ccsds_crc16((const uint8_t *)"123456789", 9, 0xFFFF), 0x29B1);
}

static void test_randomisers_period_and_involution(void **st)
{
    (void)st;
    uint8_t z[600] = {0}, tc[600] = {0}, d[600];
    lk_tm_randomise(z, sizeof(z));
    lk_tc_randomise(tc, sizeof(tc));
    /* 255 bits is the period, so the octets repeat after 255 and not before (no shorter cycle
     * in a maximal-length sequence). */
    assert_memory_equal(z, z + 255, 255);
    assert_memory_equal(tc, tc + 255, 255);
    for (int p = 1; p < 255; p++)
        assert_true(memcmp(z, z + p, 255) != 0);
    assert_true(memcmp(z, tc, 255) != 0); /* two different polynomials */
    /* 231.0-B-3 section 6 gives the TC sequence's first 40 bits: 1111 1111 0011 1001 1001 1110
     * 0101 1010 0110 1000 ... */
    const uint8_t tc40[5] = {0xFF, 0x39, 0x9E, 0x5A, 0x68};
    assert_memory_equal(tc, tc40, 5);
    for (size_t i = 0; i < sizeof(d); i++)
        d[i] = (uint8_t)(i * 37u);
    uint8_t e[600];
    memcpy(e, d, sizeof(d));
    lk_tm_randomise(e, sizeof(e));
    lk_tm_randomise(e, sizeof(e));
    assert_memory_equal(d, e, sizeof(d));
    /* 128 ones in 255 bits: a maximal-length sequence is balanced. */
    int ones = 0;
    for (int i = 0; i < 255; i++)
        ones += __builtin_popcount(z[i]);
    assert_int_equal(ones, 8 * 128);
}

static void test_bch_parity(void **st)
{
    (void)st;
    /* All-zero information: remainder 0, complemented to 1111111, filler 0. */
    uint8_t zero[7] = {0};
    assert_int_equal(lk_bch_parity(zero), 0xFE);
    /* Linearity: parity(a ^ b) ^ parity(a) ^ parity(b) is the complement term, parity(0). */
    uint8_t a[7] = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE}, b[7] = {0xF0, 1, 2, 3, 4, 5, 6},
            c[7];
    for (int i = 0; i < 7; i++)
        c[i] = a[i] ^ b[i];
    assert_int_equal(lk_bch_parity(c) ^ lk_bch_parity(a) ^ lk_bch_parity(b), 0xFE);
    /* x^7 * x^0 mod g: the information bit just before the parity (the last one) gives the
     * remainder x^6+x^2+1 of x^7, that is 1000101, complemented 0111010, shifted: 0x74. */
    uint8_t last[7] = {0, 0, 0, 0, 0, 0, 1};
    assert_int_equal(lk_bch_parity(last), 0x74);
}

static void test_bch_corrects_every_single_error_and_detects_doubles(void **st)
{
    (void)st;
    uint8_t info[7] = {0xC0, 0xFF, 0xEE, 0x00, 0x42, 0x17, 0x99};
    uint8_t good[8];
    memcpy(good, info, 7);
    good[7] = lk_bch_parity(info);
    uint8_t blk[8];
    memcpy(blk, good, 8);
    assert_int_equal(lk_bch_decode(blk), 0);
    for (int i = 0; i < 63; i++) { /* bit 63 is the filler, not part of the code */
        memcpy(blk, good, 8);
        blk[i / 8] ^= (uint8_t)(0x80u >> (i % 8));
        assert_int_equal(lk_bch_decode(blk), 1);
        assert_memory_equal(blk, good, 8);
    }
    int doubles = 0;
    for (int i = 0; i < 63; i++)
        for (int j = i + 1; j < 63; j++) {
            memcpy(blk, good, 8);
            blk[i / 8] ^= (uint8_t)(0x80u >> (i % 8));
            blk[j / 8] ^= (uint8_t)(0x80u >> (j % 8));
            assert_int_equal(lk_bch_decode(blk), -1);
            doubles++;
        }
    assert_int_equal(doubles, 63 * 62 / 2);
}

static void test_cltu_round_trip_with_garbage_and_errors(void **st)
{
    (void)st;
    struct lk_profile p;
    lk_profile_default(&p);
    for (int rnd = 0; rnd < 2; rnd++) {
        p.tc_randomise = rnd != 0;
        uint8_t data[40], cltu[LK_CLTU_MAX];
        for (int i = 0; i < 40; i++)
            data[i] = (uint8_t)(i * 7 + 1);
        size_t n = lk_cltu_encode(&p, data, sizeof(data), cltu, sizeof(cltu));
        /* 40 octets need 6 codeblocks (2 fill octets): start 2 + 48 + tail 8 */
        assert_int_equal(n, 58);
        assert_int_equal(cltu[0], 0xEB);
        assert_int_equal(cltu[1], 0x90);
        assert_int_equal(cltu[n - 1], 0x79);
        cltu[2 + 8 * 3 + 2] ^= 0x04; /* one error in the fourth codeblock: corrected */
        uint8_t stream[200];
        const uint8_t junk[] = {0x00, 0xEB, 0x12, 0x90, 0xEB}; /* a false start first */
        memcpy(stream, junk, sizeof(junk));
        memcpy(stream + sizeof(junk), cltu, n);
        struct lk_cltu_rx rx;
        lk_cltu_rx_init(&rx);
        enum lk_cltu_ev ev;
        size_t k = lk_cltu_rx_feed(&rx, &p, stream, sizeof(junk) + n, &ev);
        assert_int_equal(ev, LK_CLTU_DONE);
        assert_int_equal(k, sizeof(junk) + n);
        assert_int_equal(rx.ninfo, 42);
        assert_memory_equal(rx.info, data, 40);
        assert_int_equal(rx.info[40], LK_CLTU_FILL);
        assert_int_equal(rx.corrected, 1);
        assert_int_equal(rx.skipped, sizeof(junk));
    }
    /* A codeblock with two errors right after the start: nothing decodable, abandoned. */
    uint8_t data[7] = {1, 2, 3, 4, 5, 6, 7}, cltu[64];
    size_t n = lk_cltu_encode(&p, data, 7, cltu, sizeof(cltu));
    cltu[2] ^= 0x81;
    struct lk_cltu_rx rx;
    lk_cltu_rx_init(&rx);
    enum lk_cltu_ev ev;
    lk_cltu_rx_feed(&rx, &p, cltu, n, &ev);
    assert_int_equal(ev, LK_CLTU_BCH);
    /* Too small an output buffer is refused, not overrun. */
    assert_int_equal(lk_cltu_encode(&p, data, 7, cltu, 17), 0);
}

static void test_cltu_too_long_is_abandoned(void **st)
{
    (void)st;
    struct lk_profile p;
    lk_profile_default(&p);
    uint8_t blk[8] = {0};
    blk[7] = lk_bch_parity(blk);
    struct lk_cltu_rx rx;
    lk_cltu_rx_init(&rx);
    enum lk_cltu_ev ev;
    const uint8_t start[2] = {0xEB, 0x90};
    lk_cltu_rx_feed(&rx, &p, start, 2, &ev);
    int blocks = 0;
    do {
        lk_cltu_rx_feed(&rx, &p, blk, 8, &ev);
        blocks++;
    } while (ev == LK_CLTU_MORE && blocks < 1000);
    assert_int_equal(ev, LK_CLTU_TOO_LONG);
    assert_int_equal(blocks, LK_CLTU_INFO_MAX / LK_BCH_INFO + 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tm_randomiser_first_40_bits),
        cmocka_unit_test(test_tables_are_the_shift_registers),
        cmocka_unit_test(test_crc_bytewise_equals_bitwise),
        cmocka_unit_test(test_randomisers_period_and_involution),
        cmocka_unit_test(test_bch_parity),
        cmocka_unit_test(test_bch_corrects_every_single_error_and_detects_doubles),
        cmocka_unit_test(test_cltu_round_trip_with_garbage_and_errors),
        cmocka_unit_test(test_cltu_too_long_is_abandoned),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

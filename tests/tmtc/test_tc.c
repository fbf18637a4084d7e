/* Unit tests of the CCSDS framing and the telecommand decoder: CRC check value, header and CUC
 * round trips, TC packet round trips, and every reject reason with its counter. */
#include "testutil.h"

#include <string.h>

#include "tmtc/ccsds.h"
#include "tmtc/tc.h"
#include "tmtc/tm.h"

static struct tcdb *db;
static struct tmdb *tmdb;

static int setup(void **st)
{
    (void)st;
    db = calloc(1, sizeof(*db));
    tmdb = calloc(1, sizeof(*tmdb));
    char p[1024], err[512];
    const char *d = getenv("ARTSS_DATA_DIR");
    if (db == NULL || tmdb == NULL || d == NULL)
        return -1;
    snprintf(p, sizeof(p), "%s/spacecraft/artss-geo/tc.yaml", d);
    if (tcdb_load(p, db, err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    snprintf(p, sizeof(p), "%s/spacecraft/artss-geo/tm.yaml", d);
    if (tmdb_load(p, tmdb, err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    return 0;
}

static int teardown(void **st)
{
    (void)st;
    free(db);
    free(tmdb);
    return 0;
}

/* The CRC-16/CCITT-FALSE check value (poly 0x1021, init 0xFFFF, no reflection, no final XOR) of
 * "123456789" is 0x29B1 (the catalogue value the ECSS packet error control shares). */
static void test_crc(void **st)
{
    (void)st;
    const uint8_t s[] = "123456789";
    assert_int_equal(ccsds_crc16(s, 9, 0xFFFF), 0x29B1);
    /* Computing in two pieces gives the same result (the running value is the state). */
    assert_int_equal(ccsds_crc16(s + 4, 5, ccsds_crc16(s, 4, 0xFFFF)), 0x29B1);
    /* A packet with its CRC appended has a CRC of 0 over the whole: a property of CRCs
     * without final XOR. */
    uint8_t b[11];
    memcpy(b, s, 9);
    ccsds_put16(b + 9, 0x29B1);
    assert_int_equal(ccsds_crc16(b, 11, 0xFFFF), 0);
}

static void test_header_cuc(void **st)
{
    (void)st;
    struct ccsds_hdr h = {0, 1, true, 0x5A5, 3, 0x2ABC, 12}, g;
    uint8_t b[6];
    ccsds_hdr_put(&h, b);
    /* By hand: 000 1 1 10110100101 = 0x1DA5; 11 10101010111100 = 0xEABC; 0x000C. */
    assert_int_equal(b[0], 0x1D);
    assert_int_equal(b[1], 0xA5);
    assert_int_equal(b[2], 0xEA);
    assert_int_equal(b[3], 0xBC);
    assert_int_equal(b[5], 0x0C);
    ccsds_hdr_get(b, &g);
    assert_int_equal(g.apid, 0x5A5);
    assert_int_equal(g.seq_count, 0x2ABC);
    assert_int_equal(g.type, 1);
    assert_true(g.sec_hdr);
    /* 2000-01-01T12:00:00 TAI is JD 2451545.0: 15340.5 days after 1958-01-01, i.e.
     * 1325419200 s; plus 0.25 s of fine time = 16384/65536. */
    struct ccsds_cuc c = ccsds_cuc_from_tai(2451545.0, 0.25 / 86400.0);
    assert_int_equal(c.coarse, 1325419200u);
    assert_int_equal(c.fine, 16384);
    uint8_t t[6];
    ccsds_cuc_put(c, t);
    struct ccsds_cuc d = ccsds_cuc_get(t);
    assert_int_equal(d.coarse, c.coarse);
    assert_int_equal(d.fine, c.fine);
}

static const struct tc_env running = {.t_ns = 1000000000LL, .running = true};

static enum tc_reject send(struct tc_state *st, const uint8_t *b, size_t n, const struct tc_env *e,
                           struct tc_cmd *out)
{
    return tc_process(st, db, b, n, e, out);
}

static size_t build(const char *mn, const char *val, uint8_t *b)
{
    char err[256] = "";
    size_t n = tc_build_packet(db, mn, val, 7, b, 64, err, sizeof(err));
    if (n == 0)
        fail_msg("%s", err);
    return n;
}

static void test_round_trip(void **st)
{
    (void)st;
    struct tc_state s;
    tc_state_init(&s);
    uint8_t b[64];
    struct tc_cmd c;
    size_t n = build("TM_DWELL_ON", "9", b);
    assert_int_equal(n, TC_PKT_LEN);
    assert_int_equal(send(&s, b, n, &running, &c), TC_ACCEPTED);
    assert_string_equal(c.mnemonic, "TM_DWELL_ON");
    assert_string_equal(c.target, "tmtc");
    assert_string_equal(c.handler, "dwell_on");
    assert_int_equal(c.raw, 9);
    assert_near(c.value, 9.0, 0.0);
    assert_int_equal(c.seq, 7);
    assert_int_equal(s.accepted, 1);
    assert_int_equal(s.last_opcode, 16);
    assert_int_equal(s.last_data, 9);
    /* An enumerated data word by name. */
    n = build("TM_MODE", "DWELL", b);
    assert_int_equal(send(&s, b, n, &running, &c), TC_ACCEPTED);
    assert_int_equal(c.raw, 1);
    /* Without the PUS secondary header the packet is 14 bytes and still accepted. */
    n = tc_encode(db->apid, 1, false, 1, 0, b, sizeof(b));
    assert_int_equal(n, TC_PKT_LEN_NOSEC);
    assert_int_equal(send(&s, b, n, &running, &c), TC_ACCEPTED);
    assert_string_equal(c.mnemonic, "TC_NOOP");
    assert_int_equal(s.accepted, 3);
    assert_int_equal(s.rejected, 0);
    /* The builder refuses what the decoder would reject. */
    char err[256];
    assert_int_equal(tc_build_packet(db, "TM_DWELL_ON", "512", 0, b, 64, err, sizeof(err)), 0);
    assert_non_null(strstr(err, "outside"));
    assert_int_equal(tc_build_packet(db, "TM_MODE", "FAST", 0, b, 64, err, sizeof(err)), 0);
    assert_non_null(strstr(err, "NORMAL DWELL"));
    assert_int_equal(tc_build_packet(db, "NOPE", NULL, 0, b, 64, err, sizeof(err)), 0);
}

static void expect_reject(struct tc_state *s, const uint8_t *b, size_t n, const struct tc_env *e,
                          enum tc_reject want)
{
    struct tc_cmd c;
    uint32_t before = s->by_reason[want], rej = s->rejected, acc = s->accepted;
    enum tc_reject r = tc_process(s, db, b, n, e, &c);
    if (r != want)
        fail_msg("rejected as %s, expected %s", tc_reject_name(r), tc_reject_name(want));
    assert_int_equal(s->by_reason[want], before + 1);
    assert_int_equal(s->rejected, rej + 1);
    assert_int_equal(s->accepted, acc);
    assert_int_equal(s->last_reject, want);
}

static void recrc(uint8_t *b, size_t n)
{
    ccsds_put16(b + n - 2, ccsds_crc16(b, n - 2, 0xFFFF));
}

static void test_rejects(void **st)
{
    (void)st;
    struct tc_state s;
    tc_state_init(&s);
    uint8_t b[64], g[64];
    size_t n = build("TC_NOOP", NULL, g);

    memcpy(b, g, n);
    b[10] ^= 0x01; /* a flipped bit in the PUS header */
    expect_reject(&s, b, n, &running, TC_REJ_CRC);
    expect_reject(&s, g, 10, &running, TC_REJ_SHORT); /* truncated */
    memcpy(b, g, n);
    b[n] = 0;
    expect_reject(&s, b, n + 1, &running, TC_REJ_LONG);
    memcpy(b, g, n);
    ccsds_put16(b + 4, 11); /* length field says 18 bytes */
    recrc(b, n);
    expect_reject(&s, b, n, &running, TC_REJ_LENGTH);
    /* 17 bytes that say 17: a consistent length, but no packet of ours is 17 bytes. */
    memcpy(b, g, n);
    ccsds_put16(b + 4, 10);
    recrc(b, 17);
    expect_reject(&s, b, 17, &running, TC_REJ_LENGTH);
    memcpy(b, g, n);
    b[0] &= (uint8_t)~0x10; /* type 0: telemetry */
    recrc(b, n);
    expect_reject(&s, b, n, &running, TC_REJ_VERSION);
    memcpy(b, g, n);
    b[0] |= 0x20; /* version 1 */
    recrc(b, n);
    expect_reject(&s, b, n, &running, TC_REJ_VERSION);
    n = tc_encode((uint16_t)(db->apid + 1), 0, true, 1, 0, b, sizeof(b));
    expect_reject(&s, b, n, &running, TC_REJ_APID);
    memcpy(b, g, n);
    b[7] = 17; /* service 17 */
    recrc(b, n);
    expect_reject(&s, b, n, &running, TC_REJ_SECHDR);
    n = tc_encode(db->apid, 0, true, 0x7777, 0, b, sizeof(b));
    expect_reject(&s, b, n, &running, TC_REJ_OPCODE);
    assert_int_equal(s.last_opcode, 0x7777); /* intact packets show what they asked for */
    n = tc_encode(db->apid, 0, true, 16, 512, b, sizeof(b)); /* TM_DWELL_ON 512: range 0-511 */
    expect_reject(&s, b, n, &running, TC_REJ_DATA);
    assert_int_equal(s.last_data, 512);
    n = tc_encode(db->apid, 0, true, 18, 2, b, sizeof(b)); /* TM_MODE 2: not a state */
    expect_reject(&s, b, n, &running, TC_REJ_DATA);
    n = tc_encode(db->apid, 0, true, 1, 5, b, sizeof(b)); /* TC_NOOP takes no data word */
    expect_reject(&s, b, n, &running, TC_REJ_DATA);
    n = tc_encode(db->apid, 0, true, 2, 16, b, sizeof(b)); /* ARM of a non-critical opcode */
    expect_reject(&s, b, n, &running, TC_REJ_DATA);
    struct tc_env stopped = running;
    stopped.running = false;
    expect_reject(&s, g, TC_PKT_LEN, &stopped, TC_REJ_SIM_STATE);
    assert_int_equal(s.accepted, 0);
    assert_int_equal(s.rejected, 15);
}

/* Random bytes: each must be rejected (a 19-byte random packet with a matching length field and
 * CRC is 1 in 2^32 per try) and counted; the decoder never reads outside the buffer (ASan). */
static void test_random(void **st)
{
    (void)st;
    struct tc_state s;
    tc_state_init(&s);
    uint64_t x = 0x9E3779B97F4A7C15ull;
    uint8_t b[40];
    struct tc_cmd c;
    for (int i = 0; i < 20000; i++) {
        size_t n = (size_t)(i % 40);
        for (size_t k = 0; k < n; k++) {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            b[k] = (uint8_t)x;
        }
        enum tc_reject r = tc_process(&s, db, b, n, &running, &c);
        assert_int_not_equal(r, TC_ACCEPTED);
    }
    assert_int_equal(s.rejected, 20000);
    uint32_t sum = 0;
    for (int r = 0; r < TC_REJ_COUNT; r++)
        sum += s.by_reason[r];
    assert_int_equal(sum, 20000);
}

static void test_arming(void **st)
{
    (void)st;
    struct tc_state s;
    tc_state_init(&s);
    uint8_t arm[64], crit[64];
    struct tc_cmd c;
    size_t na = build("TC_ARM", "TC_CNT_RESET", arm);
    size_t nc = build("TC_CNT_RESET", NULL, crit);
    struct tc_env e = running;
    /* Critical without an arm. */
    expect_reject(&s, crit, nc, &e, TC_REJ_NOT_ARMED);
    /* Armed for another critical command does not count. */
    size_t no = build("TC_ARM", "TM_FRAME_RESET", arm);
    assert_int_equal(tc_process(&s, db, arm, no, &e, &c), TC_ACCEPTED);
    assert_int_equal(s.armed, 33);
    expect_reject(&s, crit, nc, &e, TC_REJ_NOT_ARMED);
    /* Arm, then the command 29.9 s later (window 30 s): accepted, and the arm is used up. */
    na = build("TC_ARM", "TC_CNT_RESET", arm);
    assert_int_equal(tc_process(&s, db, arm, na, &e, &c), TC_ACCEPTED);
    assert_int_equal(s.armed, 32);
    e.t_ns += 29900000000LL;
    assert_int_equal(tc_process(&s, db, crit, nc, &e, &c), TC_ACCEPTED);
    assert_true(c.critical);
    assert_int_equal(s.armed, 0);
    expect_reject(&s, crit, nc, &e, TC_REJ_NOT_ARMED);
    /* Arm, then 30.1 s later: expired. */
    assert_int_equal(tc_process(&s, db, arm, na, &e, &c), TC_ACCEPTED);
    e.t_ns += 30100000000LL;
    expect_reject(&s, crit, nc, &e, TC_REJ_ARM_EXPIRED);
    assert_int_equal(s.armed, 0);
}

/* The commands of target "tmtc", executed, and their verification points in the pool. */
static void test_local_exec(void **st)
{
    (void)st;
    struct tc_state s;
    struct tm_state *tm = calloc(1, sizeof(*tm));
    struct pool *pool = calloc(1, sizeof(*pool));
    assert_non_null(tm);
    assert_non_null(pool);
    tc_state_init(&s);
    tm_state_init(tm);
    struct tc_pool_ids tcids;
    struct tm_pool_ids tmids;
    char err[256];
    assert_int_equal(tc_pool_define(pool, &tcids, err, sizeof(err)), 0);
    assert_int_equal(tm_pool_define(pool, &tmids, err, sizeof(err)), 0);
    uint8_t b[64];
    struct tc_cmd c;
    size_t n = build("TM_DWELL_ON", "8", b);
    assert_int_equal(tc_process(&s, db, b, n, &running, &c), TC_ACCEPTED);
    assert_int_equal(tc_execute_local(&s, tm, tmdb, &c, err, sizeof(err)), 0);
    assert_int_equal(tm->mode, TM_MODE_DWELL);
    assert_int_equal(tm->ndwell, 1);
    assert_int_equal(tm->dwell[0], 8);
    tm_publish(tm, pool, &tmids, 5);
    assert_near(pool_get(pool, tmids.mode), 1.0, 0.0);
    assert_near(pool_get(pool, tmids.dwell_param), 8.0, 0.0);
    /* A parameter number the database does not have fails at execution, with a reason. */
    n = build("TM_DWELL_ON", "500", b);
    assert_int_equal(tc_process(&s, db, b, n, &running, &c), TC_ACCEPTED);
    assert_int_equal(tc_execute_local(&s, tm, tmdb, &c, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "does not exist"));
    n = build("TM_DWELL_OFF", NULL, b);
    assert_int_equal(tc_process(&s, db, b, n, &running, &c), TC_ACCEPTED);
    assert_int_equal(tc_execute_local(&s, tm, tmdb, &c, err, sizeof(err)), 0);
    assert_int_equal(tm->mode, TM_MODE_NORMAL);
    assert_int_equal(tm->ndwell, 0);
    /* One rejection, then the counters in the pool, then a reset. */
    expect_reject(&s, b, 3, &running, TC_REJ_SHORT);
    tc_publish(&s, pool, &tcids, 6);
    assert_near(pool_get(pool, tcids.acc), 3.0, 0.0);
    assert_near(pool_get(pool, tcids.rej), 1.0, 0.0);
    assert_near(pool_get(pool, tcids.last_reject), TC_REJ_SHORT, 0.0);
    assert_near(pool_get(pool, tcids.last_opcode), 17.0, 0.0);
    n = build("TC_ARM", "TC_CNT_RESET", b);
    assert_int_equal(tc_process(&s, db, b, n, &running, &c), TC_ACCEPTED);
    n = build("TC_CNT_RESET", NULL, b);
    assert_int_equal(tc_process(&s, db, b, n, &running, &c), TC_ACCEPTED);
    assert_int_equal(tc_execute_local(&s, tm, tmdb, &c, err, sizeof(err)), 0);
    assert_int_equal(s.accepted, 0);
    assert_int_equal(s.rejected, 0);
    free(tm);
    free(pool);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_crc),        cmocka_unit_test(test_header_cuc),
        cmocka_unit_test(test_round_trip), cmocka_unit_test(test_rejects),
        cmocka_unit_test(test_random),     cmocka_unit_test(test_arming),
        cmocka_unit_test(test_local_exec),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}

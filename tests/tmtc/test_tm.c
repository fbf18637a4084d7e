/* Unit tests of the telemetry side: calibrations forward and inverse, subcommutation over a
 * major frame, frame and dwell packets, invalid entries, telemetry modification, limit
 * transitions and the plain-data state. */
#include "testutil.h"

#include <string.h>

#include "tmtc/tm.h"
#include "tmtc/tm_calib.h"

static struct tmdb *db;
static struct pool *pool;
static struct tm_fmt *fmt;
static struct tm_state *st;

static int setup(void **s)
{
    (void)s;
    db = calloc(1, sizeof(*db));
    pool = calloc(1, sizeof(*pool));
    fmt = calloc(1, sizeof(*fmt));
    st = calloc(1, sizeof(*st));
    return db && pool && fmt && st ? 0 : -1;
}

static int teardown(void **s)
{
    (void)s;
    free(db);
    free(pool);
    free(fmt);
    free(st);
    return 0;
}

static void load_shipped(void)
{
    char p[1024], err[512];
    snprintf(p, sizeof(p), "%s/spacecraft/artss-geo/tm.yaml", getenv("ARTSS_DATA_DIR"));
    if (tmdb_load(p, db, err, sizeof(err)) != 0)
        fail_msg("%s", err);
    pool_clear(pool);
    for (int i = 0; i < db->nparams; i++)
        assert_true(pool_define(pool, db->p[i].source, "", "test", err, sizeof(err)) >= 0);
    assert_int_equal(tm_fmt_init(fmt, db, pool, err, sizeof(err)), 0);
    tm_state_init(st);
}

static void test_calib(void **s)
{
    (void)s;
    const char *text = "spacecraft: t\nparameters:\n"
                       "  - {name: ANG, source: X.ANG, word: 6, bits: 16, type: signed,\n"
                       "     calibration: {poly: [0, 0.0054931640625]}}\n"
                       "  - {name: QUAD, source: X.QUAD, word: 8, bits: 8, type: unsigned,\n"
                       "     calibration: {poly: [10, 0.5, 0.001]}}\n"
                       "  - {name: THERM, source: X.THERM, word: 9, bits: 8, type: unsigned,\n"
                       "     calibration: {table: [{raw: 0, eng: 100}, {raw: 100, eng: 50},\n"
                       "                           {raw: 200, eng: 20}, {raw: 255, eng: -10}]}}\n"
                       "  - {name: SW, source: X.SW, word: 10, bit: 5, bits: 2, type: unsigned,\n"
                       "     calibration: {states: [{raw: 0, state: OFF}, {raw: 1, state: ON},\n"
                       "                            {raw: 2, state: TRIPPED}]}}\n"
                       "  - {name: FL, source: X.FL, word: 12, bits: 32, type: float32,\n"
                       "     calibration: {poly: [0, 1]}}\n";
    FILE *f = fopen("test_tm_calib.yaml", "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    char err[512];
    if (tmdb_load("test_tm_calib.yaml", db, err, sizeof(err)) != 0)
        fail_msg("%s", err);
    const struct tm_param *ang = &db->p[0], *quad = &db->p[1], *th = &db->p[2], *sw = &db->p[3],
                          *fl = &db->p[4];
    /* Linear, signed: 1 deg / 0.0054931640625 = 182.04 counts -> 182 -> 0.99975586 deg. The
     * round trip is exact to half a count (0.0027 deg). */
    assert_int_equal(tm_param_raw(ang, 1.0), 182);
    assert_near(tm_param_eng(ang, 182), 0.999755859375, 1e-12);
    assert_int_equal(tm_param_raw(ang, -1.0), 0xFFFF - 182 + 1); /* two's complement of -182 */
    assert_near(tm_param_eng(ang, tm_param_raw(ang, -1.0)), -0.999755859375, 1e-12);
    assert_int_equal(tm_param_raw(ang, 500.0), 0x7FFF); /* clamped to the raw range */
    assert_int_equal(tm_param_raw(ang, -500.0), 0x8000);
    assert_int_equal(tm_param_raw(ang, NAN), 0);
    /* Second degree: f(100) = 10 + 50 + 10 = 70, f(101) = 70.701; 70.3 is nearer to f(100). */
    assert_near(tm_param_eng(quad, 100), 70.0, 1e-12);
    assert_int_equal(tm_param_raw(quad, 70.0), 100);
    assert_int_equal(tm_param_raw(quad, 70.3), 100);
    assert_int_equal(tm_param_raw(quad, 70.4), 101);
    assert_int_equal(tm_param_raw(quad, -5.0), 0);
    assert_int_equal(tm_param_raw(quad, 1e6), 255);
    /* Table, decreasing: raw 50 is halfway between 100 and 50 -> 75; 35 is halfway between 50
     * and 20 -> raw 150; outside the table the end points hold. */
    assert_near(tm_param_eng(th, 50), 75.0, 1e-12);
    assert_near(tm_param_eng(th, 228), 20.0 - 30.0 * 28.0 / 55.0, 1e-12);
    assert_int_equal(tm_param_raw(th, 35.0), 150);
    assert_int_equal(tm_param_raw(th, 200.0), 0);
    assert_int_equal(tm_param_raw(th, -50.0), 255);
    /* States. */
    assert_int_equal(tm_param_raw(sw, 2.0), 2);
    assert_string_equal(tm_calib_state(&sw->cal, 2), "TRIPPED");
    assert_null(tm_calib_state(&sw->cal, 3));
    /* float32: the value goes through IEEE single precision, relative error <= 2^-24. */
    uint32_t bits = tm_param_raw(fl, 42164.137);
    assert_near(tm_param_eng(fl, bits), 42164.137, 42164.137 * 6e-8);
    /* A 2-bit field at bit 5 of word 10 lands exactly there and nowhere else. */
    uint8_t frame[TM_FRAME_WORDS];
    memset(frame, 0, sizeof(frame));
    tm_frame_put(frame, sw->word, sw->bit, sw->bits, 2);
    assert_int_equal(frame[10], 0x04); /* bits 5-6 (MSB = 0) hold 10b: 0000 0100 */
    assert_int_equal(tm_frame_get(frame, 10, 5, 2), 2);
    tm_frame_put(frame, 12, 0, 32, 0xDEADBEEF);
    assert_int_equal(frame[12], 0xDE);
    assert_int_equal(frame[15], 0xEF);
}

/* Each parameter gets a value of its own; over one major frame a parameter decodes to that value
 * exactly in the minor frames its commutation names. */
static void test_subcommutation(void **s)
{
    (void)s;
    load_shipped();
    double want[TMDB_MAX_PARAMS];
    for (int i = 0; i < db->nparams; i++) {
        const struct tm_param *p = &db->p[i];
        /* Non-zero raw values that fit the field (positive also for signed fields). */
        uint32_t span = p->bits >= 31 ? 0x7FFFFFFFu : (1u << (p->bits - 1)) - 1u;
        uint32_t raw = p->bits == 1 ? 1u : 1u + (uint32_t)(3 + 7 * i) % (span > 1 ? span : 1u);
        want[i] = p->type == TM_RAW_FLOAT32 ? 1000.5 + i : tm_calib_eng(&p->cal, raw);
        pool_put(pool, fmt->src[i], want[i], 0);
    }
    uint8_t frames[TM_MINOR_FRAMES][TM_FRAME_WORDS];
    for (int k = 0; k < TM_MINOR_FRAMES; k++) {
        assert_int_equal(tm_build_minor(fmt, st, pool, frames[k]), k);
        assert_int_equal(frames[k][0], 0xFA);
        assert_int_equal(frames[k][1], 0xF3);
        assert_int_equal(frames[k][2], 0x20);
        assert_int_equal(frames[k][3], k);
        assert_int_equal(ccsds_get16(frames[k] + 4), k);
    }
    for (int i = 0; i < db->nparams; i++) {
        const struct tm_param *p = &db->p[i];
        uint32_t seen = 0;
        for (int k = 0; k < TM_MINOR_FRAMES; k++)
            if (tm_param_eng(p, tm_frame_get(frames[k], p->word, p->bit, p->bits)) == want[i])
                seen |= 1u << k;
        if (seen != p->frames)
            fail_msg("%s found in frames 0x%07X, expected 0x%07X", p->name, seen, p->frames);
    }
    /* The 26th frame starts the next major frame. */
    uint8_t f[TM_FRAME_WORDS];
    assert_int_equal(tm_build_minor(fmt, st, pool, f), 0);
    assert_int_equal(ccsds_get16(f + 4), 25);
}

static void test_packets(void **s)
{
    (void)s;
    load_shipped();
    pool_id roll = pool_find(pool, "FDM.ROLL");
    pool_put(pool, roll, 0.05, 0);
    uint8_t pkt[TM_PKT_FRAME_LEN];
    struct ccsds_cuc t = {2000000000u, 32768};
    size_t n = tm_build_frame_packet(fmt, st, pool, t, pkt);
    assert_int_equal(n, TM_PKT_FRAME_LEN);
    struct tm_packet pk;
    assert_int_equal(tm_packet_parse(pkt, n, &pk), TM_PKT_OK);
    assert_int_equal(pk.h.apid, TM_APID_FRAME);
    assert_int_equal(pk.h.seq_count, 0);
    assert_int_equal(pk.t.coarse, 2000000000u);
    assert_int_equal(pk.t.fine, 32768);
    assert_int_equal(pk.data_len, TM_FRAME_WORDS);
    int k = tmdb_find(db, "FDM_ROLL");
    const struct tm_param *p = &db->p[k];
    /* Half a count: 0.0054931640625 / 2. */
    assert_near(tm_param_eng(p, tm_frame_get(pk.data, p->word, p->bit, p->bits)), 0.05, 0.00275);
    /* Telemetry modification shows in the frame, the model's value is untouched. */
    pool_force(pool, roll, -0.3);
    n = tm_build_frame_packet(fmt, st, pool, t, pkt);
    assert_int_equal(tm_packet_parse(pkt, n, &pk), TM_PKT_OK);
    assert_int_equal(pk.h.seq_count, 1);
    assert_near(tm_param_eng(p, tm_frame_get(pk.data, p->word, p->bit, p->bits)), -0.3, 0.00275);
    assert_near(pool_get(pool, roll), 0.05, 0.0);
    pool_release(pool, roll);
    /* An invalid entry is sent as zero bits. */
    pool_put(pool, roll, 0.2, 0);
    pool_invalidate(pool, roll, 0);
    n = tm_build_frame_packet(fmt, st, pool, t, pkt);
    assert_int_equal(tm_packet_parse(pkt, n, &pk), TM_PKT_OK);
    assert_int_equal(tm_frame_get(pk.data, p->word, p->bit, p->bits), 0);
    /* One flipped bit anywhere is caught by the CRC. */
    pkt[100] ^= 0x10;
    assert_int_equal(tm_packet_parse(pkt, n, &pk), TM_PKT_CRC);
    assert_int_equal(tm_packet_parse(pkt, n - 1, &pk), TM_PKT_LENGTH);
    assert_int_equal(tm_packet_parse(pkt, 5, &pk), TM_PKT_SHORT);
}

static void test_dwell(void **s)
{
    (void)s;
    load_shipped();
    char why[128];
    uint8_t pkt[TM_PKT_DWELL_MAX];
    struct ccsds_cuc t = {1, 0};
    int roll = tmdb_find(db, "FDM_ROLL"), sma = tmdb_find(db, "FDM_SMA");
    pool_put(pool, fmt->src[roll], 0.25, 0);
    pool_put(pool, fmt->src[sma], 42164.2, 0);
    /* Nothing in normal mode or with an empty selection. */
    assert_int_equal(tm_build_dwell(fmt, st, pool, t, pkt), 0);
    st->mode = TM_MODE_DWELL;
    assert_int_equal(tm_build_dwell(fmt, st, pool, t, pkt), 0);
    assert_int_equal(tm_dwell_add(st, db, roll, why, sizeof(why)), 0);
    assert_int_equal(tm_dwell_add(st, db, sma, why, sizeof(why)), 0);
    assert_int_equal(tm_dwell_add(st, db, sma, why, sizeof(why)), 0); /* already in: no change */
    assert_int_equal(st->ndwell, 2);
    assert_int_equal(tm_dwell_add(st, db, db->nparams, why, sizeof(why)), -1);
    for (int j = 0; j < 3; j++) {
        size_t n = tm_build_dwell(fmt, st, pool, t, pkt);
        assert_int_equal(n, TM_PKT_HDR_LEN + 2 + 2 * TM_DWELL_ENTRY + 2);
        struct tm_packet pk;
        assert_int_equal(tm_packet_parse(pkt, n, &pk), TM_PKT_OK);
        assert_int_equal(pk.h.apid, TM_APID_DWELL);
        assert_int_equal(pk.h.seq_count, j);
        assert_int_equal(pk.data[0], 2);
        assert_int_equal(ccsds_get16(pk.data + 2), roll);
        assert_int_equal(ccsds_get16(pk.data + 8), sma);
        assert_near(tm_param_eng(&db->p[roll], ccsds_get32(pk.data + 4)), 0.25, 0.00275);
        /* float32 at 42164 km: one unit in the last place is 2^-8 km. */
        assert_near(tm_param_eng(&db->p[sma], ccsds_get32(pk.data + 10)), 42164.2, 0.004);
    }
    /* Filling the selection. */
    assert_int_equal(tm_dwell_add(st, db, 0, why, sizeof(why)), 0);
    assert_int_equal(tm_dwell_add(st, db, 1, why, sizeof(why)), 0);
    assert_int_equal(tm_dwell_add(st, db, 2, why, sizeof(why)), -1);
    assert_non_null(strstr(why, "full"));
    assert_int_equal(tm_build_dwell(fmt, st, pool, t, pkt), TM_PKT_DWELL_MAX);
    /* A frame packet does not disturb the dwell sequence count and vice versa. */
    assert_int_equal(st->seq[1], 4);
    assert_int_equal(st->seq[0], 0);
}

static void test_limits(void **s)
{
    (void)s;
    load_shipped();
    int roll = tmdb_find(db, "FDM_ROLL");
    /* FDM_ROLL: soft [-0.1, 0.1], hard [-0.5, 0.5] deg. */
    const struct {
        double v;
        int n;
        enum tm_level from, to;
    } seq[] = {
        {0.0, 0, TM_LIM_NOMINAL, TM_LIM_NOMINAL},     {0.2, 1, TM_LIM_NOMINAL, TM_LIM_SOFT_HIGH},
        {0.6, 1, TM_LIM_SOFT_HIGH, TM_LIM_HARD_HIGH}, {0.7, 0, TM_LIM_HARD_HIGH, TM_LIM_HARD_HIGH},
        {-0.2, 1, TM_LIM_HARD_HIGH, TM_LIM_SOFT_LOW}, {-0.6, 1, TM_LIM_SOFT_LOW, TM_LIM_HARD_LOW},
        {0.0, 1, TM_LIM_HARD_LOW, TM_LIM_NOMINAL},
    };
    /* Everything else nominal: set every other source to 0 except the ones whose soft range
     * excludes 0 (FDM_SMA), which go to their centre; on station (mass set -1), ACE normal
     * mode, ACE on: the attitude limits' context holds. */
    for (int i = 0; i < db->nparams; i++) {
        const struct tm_limits *l = &db->p[i].lim;
        pool_put(pool, fmt->src[i], l->has_soft ? 0.5 * (l->soft_lo + l->soft_hi) : 0.0, 0);
    }
    int mass_set = tmdb_find(db, "FDM_MASS_SET"), ace_mode = tmdb_find(db, "ACE_MODE");
    pool_put(pool, fmt->src[mass_set], -1.0, 0);
    pool_put(pool, fmt->src[tmdb_find(db, "ACE_POWER")], 40.0, 0);
    uint8_t f[TM_FRAME_WORDS];
    struct tm_limit_event ev[8];
    /* A major frame, so that the subcommutated ACE_POWER has been sampled once. */
    for (int k = 0; k < TM_MINOR_FRAMES; k++) {
        tm_build_minor(fmt, st, pool, f);
        assert_int_equal(tm_limits_check(db, st, ev, 8), 0);
    }
    for (size_t j = 0; j < sizeof(seq) / sizeof(seq[0]); j++) {
        pool_put(pool, fmt->src[roll], seq[j].v, 0);
        tm_build_minor(fmt, st, pool, f);
        int n = tm_limits_check(db, st, ev, 8);
        if (n != seq[j].n)
            fail_msg("step %zu (%g deg): %d transitions, expected %d", j, seq[j].v, n, seq[j].n);
        if (n == 1) {
            assert_int_equal(ev[0].param, roll);
            assert_int_equal(ev[0].from, seq[j].from);
            assert_int_equal(ev[0].to, seq[j].to);
            assert_near(ev[0].eng, seq[j].v, 0.00275);
        }
        /* Checked samples are not checked again. */
        assert_int_equal(tm_limits_check(db, st, ev, 8), 0);
    }
    /* An invalid entry is not limit checked, whatever its zero bits decode to. */
    pool_put(pool, fmt->src[roll], 0.3, 0);
    pool_invalidate(pool, fmt->src[roll], 0);
    tm_build_minor(fmt, st, pool, f);
    assert_int_equal(tm_limits_check(db, st, ev, 8), 0);

    /* The context (tm.yaml: mass set not 0 or 1, ACE mode <= 2, ACE on): in Earth acquisition a
     * roll of 0.6 deg is not checked; leaving the context clears a violation, marked as such; back
     * in normal mode it is checked again; an invalid context entry is out of context. */
    const struct {
        double roll, mode;
        bool valid_mass;
        int n;
        enum tm_level to;
        bool unchecked;
    } ctx[] = {
        {0.6, 0, true, 1, TM_LIM_HARD_HIGH, false}, {0.6, 3, true, 1, TM_LIM_NOMINAL, true},
        {0.7, 4, true, 0, TM_LIM_NOMINAL, false},   {0.7, 2, true, 1, TM_LIM_HARD_HIGH, false},
        {0.7, 2, false, 1, TM_LIM_NOMINAL, true},   {0.0, 0, true, 0, TM_LIM_NOMINAL, false},
    };
    for (size_t j = 0; j < sizeof(ctx) / sizeof(ctx[0]); j++) {
        pool_put(pool, fmt->src[roll], ctx[j].roll, 0);
        pool_put(pool, fmt->src[ace_mode], ctx[j].mode, 0);
        pool_put(pool, fmt->src[mass_set], -1.0, 0);
        if (!ctx[j].valid_mass)
            pool_invalidate(pool, fmt->src[mass_set], 0);
        tm_build_minor(fmt, st, pool, f);
        int n = tm_limits_check(db, st, ev, 8);
        if (n != ctx[j].n)
            fail_msg("context step %zu: %d transitions, expected %d", j, n, ctx[j].n);
        if (n == 1) {
            assert_int_equal(ev[0].param, roll);
            assert_int_equal(ev[0].to, ctx[j].to);
            assert_int_equal(ev[0].unchecked, ctx[j].unchecked);
        }
    }
    /* The same in transfer orbit (mass set 0) with ACE in normal mode: not checked. */
    pool_put(pool, fmt->src[roll], 0.6, 0);
    pool_put(pool, fmt->src[mass_set], 0.0, 0);
    tm_build_minor(fmt, st, pool, f);
    assert_int_equal(tm_limits_check(db, st, ev, 8), 0);
}

/* The state is plain data: a byte copy continues exactly like the original. */
static void test_state_bytes(void **s)
{
    (void)s;
    load_shipped();
    for (int i = 0; i < db->nparams; i++)
        pool_put(pool, fmt->src[i], 0.01 * i, 0);
    uint8_t a[TM_FRAME_WORDS], b[TM_FRAME_WORDS];
    for (int k = 0; k < 7; k++)
        tm_build_minor(fmt, st, pool, a);
    struct tm_state *copy = malloc(sizeof(*copy));
    assert_non_null(copy);
    memcpy(copy, st, sizeof(*st));
    for (int k = 0; k < 30; k++) {
        tm_build_minor(fmt, st, pool, a);
        tm_build_minor(fmt, copy, pool, b);
        assert_memory_equal(a, b, TM_FRAME_WORDS);
    }
    assert_memory_equal(st, copy, sizeof(*st));
    free(copy);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_calib),   cmocka_unit_test(test_subcommutation),
        cmocka_unit_test(test_packets), cmocka_unit_test(test_dwell),
        cmocka_unit_test(test_limits),  cmocka_unit_test(test_state_bytes),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}

/* TM and TC transfer frames (CCSDS 132.0-B, 232.0-B): header bits laid out as the standards draw
 * them, the multiplexer's packets spanning frames with the first header pointer, idle frames,
 * every TC frame check, the TC packet stream synchroniser (a TC without its CRC must not take the
 * following packets with it) and the CUC time code in integer arithmetic. */
#include "testutil.h"

#include <string.h>

#include "link/lk_link.h"
#include "link/lk_pktsync.h"
#include "tmtc/ccsds.h"
#include "tmtc/tc.h"
#include "tmtc/tms.h"

static struct lk_profile prof(uint16_t frame_len)
{
    struct lk_profile p;
    lk_profile_default(&p);
    p.kind = LK_PROFILE_CCSDS;
    p.scid = 0x2A5;
    p.tm_frame_len = frame_len;
    return p;
}

static void test_tm_header_bits(void **st)
{
    (void)st;
    struct lk_tmf_hdr h = {
        .scid = 0x2A5, .vcid = 5, .ocf = true, .mc = 0x12, .vc = 0x34, .fhp = 0x123};
    uint8_t b[6];
    lk_tmf_hdr_put(&h, b);
    /* 00 | 1010100101 | 101 | 1 -> 0010 1010 0101 1011; then MC, VC; then 0 0 0 11 + FHP */
    const uint8_t want[6] = {0x2A, 0x5B, 0x12, 0x34, 0x19, 0x23};
    assert_memory_equal(b, want, 6);
}

struct sink {
    uint8_t f[64][LK_TMF_MAX];
    size_t n[64];
    int count;
};

static void to_sink(void *ctx, const uint8_t *f, size_t n)
{
    struct sink *s = ctx;
    assert_true(s->count < 64);
    memcpy(s->f[s->count], f, n);
    s->n[s->count++] = n;
}

/* Ground-side demultiplexing, written from 132.0-B's rules: follow the FHP at the start of a
 * channel, then packet lengths across frames. Returns the packets' total octets found. */
static size_t demux(const struct lk_profile *p, struct sink *s, uint8_t *out, int *npk)
{
    size_t got = 0, need = 0;
    bool synced = false;
    *npk = 0;
    for (int i = 0; i < s->count; i++) {
        struct lk_tmf_hdr h;
        const uint8_t *d;
        size_t dl;
        uint32_t clcw;
        assert_int_equal(lk_tmf_parse(p, s->f[i], s->n[i], &h, &d, &dl, &clcw), LK_TMF_OK);
        assert_int_equal(h.mc, (uint8_t)i);
        assert_int_equal(h.vc, (uint8_t)i);
        assert_int_equal(clcw, 0x01000000u | 7u);
        size_t off = 0;
        if (!synced) {
            if (h.fhp == LK_FHP_NONE)
                continue;
            off = h.fhp;
            synced = true;
        }
        while (off < dl) {
            if (need == 0) { /* a packet header starts here (it may itself span frames) */
                uint8_t hdr[6];
                size_t k = 0;
                for (; k < 6 && off + k < dl; k++)
                    hdr[k] = d[off + k];
                if (k < 6) { /* header split: finish it from the next frame */
                    assert_true(i + 1 < s->count);
                    const uint8_t *d2 = s->f[i + 1] + LK_TMF_HDR;
                    for (size_t j = 0; k < 6; k++, j++)
                        hdr[k] = d2[j];
                }
                need = (size_t)ccsds_get16(hdr + 4) + 7u;
                (*npk)++;
            }
            size_t k = dl - off < need ? dl - off : need;
            memcpy(out + got, d + off, k);
            got += k;
            off += k;
            need -= k;
        }
    }
    return got;
}

static void test_packets_span_frames(void **st)
{
    (void)st;
    struct lk_profile p = prof(64); /* 52 octets of data per frame: packets of 270 span 6 */
    static struct lk_tm tm;
    static struct sink s;
    memset(&s, 0, sizeof(s));
    lk_tm_init(&tm, &p);
    uint8_t pk[3][270], all[3 * 270];
    for (int k = 0; k < 3; k++) {
        struct ccsds_hdr h = {0, 0, true, 100, 3, (uint16_t)k, 270 - 7};
        ccsds_hdr_put(&h, pk[k]);
        for (int i = 6; i < 270; i++)
            pk[k][i] = (uint8_t)(k * 31 + i);
        memcpy(all + 270 * k, pk[k], 270);
        lk_tm_put(&tm, &p, 0, pk[k], 270, 0x01000007u, to_sink, &s);
    }
    assert_true(lk_tm_flush(&tm, &p, 0, 0x01000007u, to_sink, &s));
    assert_false(lk_tm_flush(&tm, &p, 0, 0x01000007u, to_sink, &s));
    /* 810 octets + idle fill = 16 frames of 52 (832 octets, an idle packet of 22) */
    assert_int_equal(s.count, 16);
    uint8_t out[2000];
    int npk;
    size_t got = demux(&p, &s, out, &npk);
    assert_int_equal(npk, 4); /* three packets and the idle one */
    assert_true(got >= 810);
    assert_memory_equal(out, all, 810);
    /* The FHP of frame 5 points after the end of the first packet: 270 - 5 * 52 = 10. */
    struct lk_tmf_hdr h;
    const uint8_t *d;
    size_t dl;
    uint32_t clcw;
    lk_tmf_parse(&p, s.f[5], s.n[5], &h, &d, &dl, &clcw);
    assert_int_equal(h.fhp, 10);
    lk_tmf_parse(&p, s.f[1], s.n[1], &h, &d, &dl, &clcw);
    assert_int_equal(h.fhp, LK_FHP_NONE);
    /* A damaged frame fails its FECF; another spacecraft's id is refused. */
    s.f[2][20] ^= 1;
    assert_int_equal(lk_tmf_parse(&p, s.f[2], s.n[2], &h, &d, &dl, &clcw), LK_TMF_CRC);
    struct lk_profile other = p;
    other.scid = 1;
    assert_int_equal(lk_tmf_parse(&other, s.f[3], s.n[3], &h, &d, &dl, &clcw), LK_TMF_SCID);
    assert_int_equal(lk_tmf_parse(&p, s.f[3], s.n[3] - 1, &h, &d, &dl, &clcw), LK_TMF_LENGTH);
}

static void test_flush_with_too_little_room_for_an_idle_packet(void **st)
{
    (void)st;
    struct lk_profile p = prof(64);
    static struct lk_tm tm;
    static struct sink s;
    memset(&s, 0, sizeof(s));
    lk_tm_init(&tm, &p);
    uint8_t pk[49] = {0x08, 100, 0xC0, 0, 0, 49 - 7}; /* leaves 3 octets: less than 7 */
    lk_tm_put(&tm, &p, 0, pk, sizeof(pk), 0, to_sink, &s);
    lk_tm_flush(&tm, &p, 0, 0, to_sink, &s);
    assert_int_equal(s.count, 2);
    struct lk_tmf_hdr h;
    const uint8_t *d;
    size_t dl;
    uint32_t clcw;
    lk_tmf_parse(&p, s.f[1], s.n[1], &h, &d, &dl, &clcw);
    assert_int_equal(h.fhp, 4); /* the idle packet's last 4 octets, then a second idle packet */
    assert_int_equal(ccsds_get16(d + 4) & 0x7FF, LK_IDLE_APID);
}

static void test_idle_frame(void **st)
{
    (void)st;
    struct lk_profile p = prof(128);
    static struct lk_tm tm;
    static struct sink s;
    memset(&s, 0, sizeof(s));
    lk_tm_init(&tm, &p);
    lk_tm_idle(&tm, &p, 0x01000003u, to_sink, &s);
    struct lk_tmf_hdr h;
    const uint8_t *d;
    size_t dl;
    uint32_t clcw;
    assert_int_equal(lk_tmf_parse(&p, s.f[0], s.n[0], &h, &d, &dl, &clcw), LK_TMF_OK);
    assert_int_equal(h.vcid, 7);
    assert_int_equal(h.fhp, LK_FHP_IDLE);
    assert_int_equal(clcw, 0x01000003u);
    assert_int_equal(s.n[0], 128);
}

static void test_tc_frame_checks(void **st)
{
    (void)st;
    struct lk_profile p = prof(1115);
    uint8_t data[19], f[64];
    tc_encode(16, 5, true, 1, 0, data, sizeof(data));
    struct lk_tcf_hdr h = {.scid = 0x2A5, .vcid = 0, .seq = 9};
    size_t n = lk_tcf_build(&p, &h, data, sizeof(data), f, sizeof(f));
    assert_int_equal(n, 5 + 1 + 19 + 2);
    /* 00 0 0 00 1010100101 | 000000 0000011010 | 9 */
    const uint8_t hdr[6] = {0x02, 0xA5, 0x00, 0x1A, 0x09, 0xC0};
    assert_memory_equal(f, hdr, 6);
    struct lk_tcf_hdr g;
    const uint8_t *d;
    size_t dl;
    assert_int_equal(lk_tcf_parse(&p, f, n, &g, &d, &dl), LK_TCF_OK);
    assert_int_equal(dl, 19);
    assert_memory_equal(d, data, 19);
    assert_int_equal(g.seq, 9);
    assert_int_equal(g.len, n);
    uint8_t b[64];
    memcpy(b, f, n);
    b[10] ^= 1;
    assert_int_equal(lk_tcf_parse(&p, b, n, &g, &d, &dl), LK_TCF_CRC);
    assert_int_equal(lk_tcf_parse(&p, f, n - 1, &g, &d, &dl), LK_TCF_LENGTH);
    assert_int_equal(lk_tcf_parse(&p, f, 4, &g, &d, &dl), LK_TCF_SHORT);
    struct lk_profile q = p;
    q.scid = 7;
    assert_int_equal(lk_tcf_parse(&q, f, n, &g, &d, &dl), LK_TCF_SCID);
    q = p;
    q.tc_vc = 3;
    assert_int_equal(lk_tcf_parse(&q, f, n, &g, &d, &dl), LK_TCF_VCID);
    q = p;
    q.tc_frame_max = 20;
    assert_int_equal(lk_tcf_parse(&q, f, n, &g, &d, &dl), LK_TCF_LONG);
    /* A control command flag without the bypass flag is no frame type */
    struct lk_tcf_hdr bad = h;
    bad.ctrl = true;
    n = lk_tcf_build(&p, &bad, data, 3, b, sizeof(b));
    assert_int_equal(lk_tcf_parse(&p, b, n, &g, &d, &dl), LK_TCF_VERSION);
    /* Unlock: BC frame without segment header, one octet 0x00 */
    struct lk_tcf_hdr bc = {.bypass = true, .ctrl = true, .scid = 0x2A5};
    const uint8_t unlock = 0;
    n = lk_tcf_build(&p, &bc, &unlock, 1, b, sizeof(b));
    assert_int_equal(n, 8);
    assert_int_equal(lk_tcf_parse(&p, b, n, &g, &d, &dl), LK_TCF_OK);
    uint8_t vr;
    assert_int_equal(lk_bc_decode(d, dl, &vr), LK_BC_UNLOCK);
    const uint8_t setvr[3] = {0x82, 0x00, 200};
    assert_int_equal(lk_bc_decode(setvr, 3, &vr), LK_BC_SET_VR);
    assert_int_equal(vr, 200);
    assert_int_equal(lk_bc_decode(setvr, 2, &vr), LK_BC_INVALID);
}

/* Defect 11 of issue 18: a TC packet without its CRC (header announcing 19 octets, 17 sent) used
 * to put the stream out of step for good. */
static void test_stream_resynchronises_after_a_packet_without_crc(void **st)
{
    (void)st;
    uint8_t s[200];
    size_t n = 0;
    tc_encode(16, 1, true, 1, 0, s, sizeof(s));
    n = 17; /* CRC left out */
    for (int k = 0; k < 5; k++)
        n += tc_encode(16, (uint16_t)(2 + k), true, 1, 0, s + n, sizeof(s) - n);
    struct lk_pktsync ps;
    lk_pktsync_init(&ps, 16);
    struct tc_state tcs;
    tc_state_init(&tcs);
    struct tcdb *db = calloc(1, sizeof(*db));
    char path[700], err[300];
    snprintf(path, sizeof(path), "%s/spacecraft/artss-geo/tc.yaml", getenv("ARTSS_DATA_DIR"));
    assert_int_equal(tcdb_load(path, db, err, sizeof(err)), 0);
    struct tc_env env = {.t_ns = 0, .running = true};
    size_t off = 0, len;
    int accepted = 0, rejected = 0;
    enum lk_ps_ev ev;
    while ((ev = lk_pktsync_next(&ps, s + off, n - off, &len)) != LK_PS_NEED) {
        if (ev == LK_PS_SKIP) {
            off += len;
            continue;
        }
        struct tc_cmd cmd;
        enum tc_reject r = tc_process(&tcs, db, s + off, len, &env, &cmd);
        if (r == TC_ACCEPTED) {
            accepted++;
            off += len;
        } else {
            rejected++;
            assert_int_equal(r, TC_REJ_CRC);
            lk_pktsync_lost(&ps);
            off += 1;
        }
    }
    assert_int_equal(rejected, 1);
    assert_int_equal(accepted, 5);
    assert_int_equal(off, n);
    assert_int_equal(ps.skipped, 16); /* octets 1..16 of the broken packet */
    free(db);
}

static void test_cuc_integer_time(void **st)
{
    (void)st;
    /* 30 minor frames at 2 s from an epoch on a whole second: every time code must have fine 0
     * (the floating-point conversion put 14 of 30 at fine 65535 of the second before). */
    struct tms *t = calloc(1, sizeof(*t));
    t->tai_1958_ns = 2180000037LL * 1000000000LL;
    for (int k = 0; k < 30; k++) {
        struct ccsds_cuc c = tms_cuc(t, (int64_t)k * 2000000000LL);
        assert_int_equal(c.coarse, 2180000037u + 2u * (unsigned)k);
        assert_int_equal(c.fine, 0);
    }
    struct ccsds_cuc c = tms_cuc(t, 250000000LL); /* a quarter second is exactly 16384/65536 */
    assert_int_equal(c.fine, 16384);
    c = tms_cuc(t, 15259LL); /* 15.259 us is one fine count (15.2588 us) */
    assert_int_equal(c.fine, 1);
    c = tms_cuc(t, 15258LL);
    assert_int_equal(c.fine, 0);
    free(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tm_header_bits),
        cmocka_unit_test(test_packets_span_frames),
        cmocka_unit_test(test_flush_with_too_little_room_for_an_idle_packet),
        cmocka_unit_test(test_idle_frame),
        cmocka_unit_test(test_tc_frame_checks),
        cmocka_unit_test(test_stream_resynchronises_after_a_packet_without_crc),
        cmocka_unit_test(test_cuc_integer_time),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

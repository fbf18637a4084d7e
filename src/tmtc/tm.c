/* The telemetry formatter: minor frames, dwell packets, TM packet framing and limit checking
 * (see tm.h and docs/tmtc.md). */
#include "tmtc/tm.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tmtc/tm_calib.h"
#include "config/yamlload.h"

int tm_fmt_init(struct tm_fmt *f, const struct tmdb *db, const struct pool *pool, char *err,
                size_t errlen)
{
    f->db = db;
    f->apid_frame = TM_APID_FRAME;
    f->apid_dwell = TM_APID_DWELL;
    for (int i = 0; i < db->nparams; i++) {
        f->src[i] = pool_find(pool, db->p[i].source);
        if (f->src[i] < 0) {
            char kp[64];
            snprintf(kp, sizeof(kp), "parameters[%d].source", i);
            return yl_fail(err, errlen, db->path, kp,
                           "'%s' (for %s) is not an entry of the data pool", db->p[i].source,
                           db->p[i].name);
        }
    }
    return 0;
}

void tm_state_init(struct tm_state *st)
{
    memset(st, 0, sizeof(*st));
    st->mode = TM_MODE_NORMAL;
}

uint32_t tm_frame_get(const uint8_t *frame, int word, int bit, int bits)
{
    int first = word * 8 + bit;
    uint32_t v = 0;
    for (int b = first; b < first + bits; b++)
        v = (v << 1) | ((frame[b / 8] >> (7 - b % 8)) & 1u);
    return v;
}

void tm_frame_put(uint8_t *frame, int word, int bit, int bits, uint32_t v)
{
    int first = word * 8 + bit;
    for (int i = 0; i < bits; i++) {
        int b = first + i;
        uint8_t m = (uint8_t)(1u << (7 - b % 8));
        if ((v >> (bits - 1 - i)) & 1u)
            frame[b / 8] = (uint8_t)(frame[b / 8] | m);
        else
            frame[b / 8] = (uint8_t)(frame[b / 8] & ~m);
    }
}

/* One parameter sampled from the pool. */
static uint32_t sample(const struct tm_fmt *f, struct tm_state *st, const struct pool *pool, int i)
{
    const struct tm_param *p = &f->db->p[i];
    const struct pool_entry *e = &pool->e[f->src[i]];
    struct tm_sample *s = &st->s[i];
    s->valid = e->valid;
    s->bits = e->valid ? tm_param_raw(p, pool_reported(pool, f->src[i])) : 0u;
    s->fresh = true;
    return s->bits;
}

int tm_build_minor(const struct tm_fmt *f, struct tm_state *st, const struct pool *pool,
                   uint8_t frame[TM_FRAME_WORDS])
{
    int k = st->minor_id % TM_MINOR_FRAMES;
    memset(frame, 0, TM_FRAME_WORDS);
    frame[0] = TM_SYNC0;
    frame[1] = TM_SYNC1;
    frame[2] = TM_SYNC2;
    frame[3] = (uint8_t)k;
    ccsds_put16(frame + 4, st->frame_count);
    for (int i = 0; i < f->db->nparams; i++) {
        const struct tm_param *p = &f->db->p[i];
        if (tm_param_in_frame(p, k))
            tm_frame_put(frame, p->word, p->bit, p->bits, sample(f, st, pool, i));
    }
    st->minor_id = (uint8_t)((k + 1) % TM_MINOR_FRAMES);
    st->frame_count++;
    st->frames_sent++;
    return k;
}

/* Header, CUC time and CRC around a data field already written at out + TM_PKT_HDR_LEN. */
static size_t finish_packet(uint16_t apid, uint16_t *seq, struct ccsds_cuc t, size_t data_len,
                            uint8_t *out)
{
    size_t total = TM_PKT_HDR_LEN + data_len + 2;
    struct ccsds_hdr h = {
        .version = 0,
        .type = 0,
        .sec_hdr = true,
        .apid = apid,
        .seq_flags = 3,
        .seq_count = *seq,
        .data_len = (uint16_t)(total - CCSDS_PRIMARY_LEN - 1),
    };
    *seq = (uint16_t)((*seq + 1) & CCSDS_SEQ_MASK);
    ccsds_hdr_put(&h, out);
    ccsds_cuc_put(t, out + CCSDS_PRIMARY_LEN);
    ccsds_put16(out + total - 2, ccsds_crc16(out, total - 2, 0xFFFF));
    return total;
}

size_t tm_build_frame_packet(const struct tm_fmt *f, struct tm_state *st, const struct pool *pool,
                             struct ccsds_cuc t, uint8_t *out)
{
    tm_build_minor(f, st, pool, out + TM_PKT_HDR_LEN);
    return finish_packet(f->apid_frame, &st->seq[0], t, TM_FRAME_WORDS, out);
}

size_t tm_build_dwell(const struct tm_fmt *f, struct tm_state *st, const struct pool *pool,
                      struct ccsds_cuc t, uint8_t *out)
{
    if (st->mode != TM_MODE_DWELL || st->ndwell == 0)
        return 0;
    uint8_t *d = out + TM_PKT_HDR_LEN;
    d[0] = st->ndwell;
    d[1] = 0; /* spare */
    for (int j = 0; j < st->ndwell; j++) {
        int i = st->dwell[j];
        ccsds_put16(d + 2 + j * TM_DWELL_ENTRY, (uint16_t)i);
        ccsds_put32(d + 4 + j * TM_DWELL_ENTRY, sample(f, st, pool, i));
    }
    st->dwell_sent++;
    return finish_packet(f->apid_dwell, &st->seq[1], t, 2u + (size_t)st->ndwell * TM_DWELL_ENTRY,
                         out);
}

enum tm_level tm_limit_level(const struct tm_limits *l, double eng)
{
    if (l->has_hard && eng < l->hard_lo)
        return TM_LIM_HARD_LOW;
    if (l->has_hard && eng > l->hard_hi)
        return TM_LIM_HARD_HIGH;
    if (l->has_soft && eng < l->soft_lo)
        return TM_LIM_SOFT_LOW;
    if (l->has_soft && eng > l->soft_hi)
        return TM_LIM_SOFT_HIGH;
    return TM_LIM_NOMINAL;
}

bool tm_cmp_holds(enum tm_cmp op, double a, double b)
{
    if (isnan(a) || isnan(b))
        return false;
    switch (op) {
    case TM_CMP_EQ:
        return a == b;
    case TM_CMP_NE:
        return a != b;
    case TM_CMP_LT:
        return a < b;
    case TM_CMP_LE:
        return a <= b;
    case TM_CMP_GT:
        return a > b;
    case TM_CMP_GE:
        return a >= b;
    }
    return false;
}

bool tm_limits_apply(const struct tmdb *db, const struct tm_limits *l, const struct tm_state *st)
{
    for (int k = 0; k < l->nwhen; k++) {
        const struct tm_lim_when *w = &l->when[k];
        const struct tm_sample *s = &st->s[w->param];
        double v = s->valid ? tm_param_eng(&db->p[w->param], s->bits) : NAN;
        if (!tm_cmp_holds(w->op, v, w->value))
            return false;
    }
    return true;
}

const char *tm_level_name(enum tm_level l)
{
    static const char *const names[] = {"nominal", "soft low", "soft high", "hard low",
                                        "hard high"};
    return (unsigned)l < 5 ? names[l] : "?";
}

int tm_limits_check(const struct tmdb *db, struct tm_state *st, struct tm_limit_event *ev, int max)
{
    int n = 0;
    for (int i = 0; i < db->nparams; i++) {
        const struct tm_param *p = &db->p[i];
        struct tm_sample *s = &st->s[i];
        if (!s->fresh)
            continue;
        s->fresh = false;
        if (!s->valid || (!p->lim.has_soft && !p->lim.has_hard))
            continue;
        /* The check works on what the ground decodes, quantisation included. */
        double eng = tm_param_eng(p, s->bits);
        if (isnan(eng))
            continue;
        bool apply = tm_limits_apply(db, &p->lim, st);
        enum tm_level lv = apply ? tm_limit_level(&p->lim, eng) : TM_LIM_NOMINAL;
        if ((uint8_t)lv == st->level[i])
            continue;
        if (n < max)
            ev[n] = (struct tm_limit_event){i, (enum tm_level)st->level[i], lv, eng, !apply};
        n++;
        st->level[i] = (uint8_t)lv;
    }
    return n;
}

int tm_dwell_add(struct tm_state *st, const struct tmdb *db, int param, char *why, size_t len)
{
    if (param < 0 || param >= db->nparams) {
        snprintf(why, len, "parameter number %d does not exist (0 to %d)", param, db->nparams - 1);
        return -1;
    }
    for (int j = 0; j < st->ndwell; j++)
        if (st->dwell[j] == param)
            return 0;
    if (st->ndwell >= TM_DWELL_MAX) {
        snprintf(why, len, "the dwell selection is full (%d parameters)", TM_DWELL_MAX);
        return -1;
    }
    st->dwell[st->ndwell++] = (uint16_t)param;
    return 0;
}

void tm_dwell_clear(struct tm_state *st)
{
    st->ndwell = 0;
    memset(st->dwell, 0, sizeof(st->dwell));
}

enum tm_pkt_error tm_packet_parse(const uint8_t *buf, size_t len, struct tm_packet *out)
{
    if (len < TM_PKT_HDR_LEN + 2)
        return TM_PKT_SHORT;
    ccsds_hdr_get(buf, &out->h);
    if (ccsds_total_len(&out->h) != len)
        return TM_PKT_LENGTH;
    if (out->h.version != 0 || out->h.type != 0 || !out->h.sec_hdr)
        return TM_PKT_HEADER;
    if (ccsds_crc16(buf, len - 2, 0xFFFF) != ccsds_get16(buf + len - 2))
        return TM_PKT_CRC;
    out->t = ccsds_cuc_get(buf + CCSDS_PRIMARY_LEN);
    out->data = buf + TM_PKT_HDR_LEN;
    out->data_len = len - TM_PKT_HDR_LEN - 2;
    return TM_PKT_OK;
}

const char *tm_pkt_error_name(enum tm_pkt_error e)
{
    static const char *const names[] = {"ok", "too short", "length field mismatch",
                                        "bad header (version/type/secondary header)", "bad CRC"};
    return (unsigned)e < 5 ? names[e] : "?";
}

int tm_pool_define(struct pool *pool, struct tm_pool_ids *ids, char *err, size_t errlen)
{
    if ((ids->mode = pool_define(pool, "TM.MODE", "", "tmtc", err, errlen)) < 0 ||
        (ids->dwell_param = pool_define(pool, "TM.DWELL_PARAM", "", "tmtc", err, errlen)) < 0 ||
        (ids->frame_count = pool_define(pool, "TM.FRAME_COUNT", "", "tmtc", err, errlen)) < 0)
        return -1;
    return 0;
}

void tm_publish(const struct tm_state *st, struct pool *pool, const struct tm_pool_ids *ids,
                int64_t t_ns)
{
    pool_put(pool, ids->mode, st->mode, t_ns);
    /* 65535 says "no dwell parameter selected". */
    pool_put(pool, ids->dwell_param, st->ndwell > 0 ? st->dwell[0] : 65535.0, t_ns);
    pool_put(pool, ids->frame_count, st->frame_count, t_ns);
}

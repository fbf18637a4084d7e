/* Telecommand decoding, validation, arming and packet building (see tc.h). */
#include "tmtc/tc.h"

#include <stdio.h>
#include <string.h>

#include "tmtc/ccsds.h"

const char *tc_reject_name(enum tc_reject r)
{
    static const char *const names[] = {
        "accepted",
        "packet too short",
        "length mismatch",
        "packet too long",
        "bad CRC",
        "bad version/type/sequence flags",
        "unknown APID",
        "bad PUS secondary header",
        "unknown opcode",
        "data word out of range",
        "critical: not armed",
        "critical: arm expired",
        "simulator not running",
        "command queue full",
    };
    return (unsigned)r < TC_REJ_COUNT ? names[r] : "?";
}

void tc_state_init(struct tc_state *st)
{
    memset(st, 0, sizeof(*st));
}

static enum tc_reject reject(struct tc_state *st, enum tc_reject r)
{
    st->rejected++;
    st->by_reason[r]++;
    st->last_reject = (uint8_t)r;
    return r;
}

static bool is_arm(const struct tc_def *c)
{
    return strcmp(c->target, TC_TARGET_LOCAL) == 0 && strcmp(c->handler, "arm") == 0;
}

/* The checks that need only the bytes. */
static enum tc_reject check_frame(const struct tcdb *db, const uint8_t *buf, size_t len,
                                  struct ccsds_hdr *h)
{
    if (len < TC_PKT_LEN_NOSEC)
        return TC_REJ_SHORT;
    if (len > TC_PKT_LEN)
        return TC_REJ_LONG;
    ccsds_hdr_get(buf, h);
    if (ccsds_total_len(h) != len || len != (h->sec_hdr ? TC_PKT_LEN : TC_PKT_LEN_NOSEC))
        return TC_REJ_LENGTH;
    if (ccsds_crc16(buf, len - 2, 0xFFFF) != ccsds_get16(buf + len - 2))
        return TC_REJ_CRC;
    if (h->version != 0 || h->type != 1 || h->seq_flags != 3)
        return TC_REJ_VERSION;
    if (h->apid != db->apid)
        return TC_REJ_APID;
    if (h->sec_hdr) {
        const uint8_t *s = buf + CCSDS_PRIMARY_LEN;
        if ((s[0] >> 4) != TC_PUS_VERSION || s[1] != TC_PUS_SERVICE || s[2] != TC_PUS_SUBTYPE)
            return TC_REJ_SECHDR;
    }
    return TC_ACCEPTED;
}

/* TC[17,1] (PUS services only): a whole, intact packet of our APID with nothing but the PUS
 * header. */
static bool are_you_alive(const struct tcdb *db, const uint8_t *buf, size_t len)
{
    struct ccsds_hdr h;
    if (len != 13)
        return false;
    ccsds_hdr_get(buf, &h);
    return ccsds_total_len(&h) == len && h.sec_hdr && h.type == 1 && h.version == 0 &&
           h.seq_flags == 3 && h.apid == db->apid &&
           ccsds_crc16(buf, len - 2, 0xFFFF) == ccsds_get16(buf + len - 2) &&
           (buf[6] >> 4) == TC_PUS_VERSION && buf[7] == 17 && buf[8] == 1;
}

enum tc_reject tc_process(struct tc_state *st, const struct tcdb *db, const uint8_t *buf,
                          size_t len, const struct tc_env *env, struct tc_cmd *out)
{
    struct ccsds_hdr h;
    memset(out, 0, sizeof(*out));
    if (len >= 4)
        memcpy(out->req_id, buf, 4);
    if (len > CCSDS_PRIMARY_LEN && (buf[0] & 0x08u))
        out->ack = buf[CCSDS_PRIMARY_LEN] & 0x0Fu;
    if (env->pus && are_you_alive(db, buf, len)) {
        if (!env->running)
            return reject(st, TC_REJ_SIM_STATE);
        if (env->queue_full)
            return reject(st, TC_REJ_QUEUE_FULL);
        st->accepted++;
        out->def = -1;
        snprintf(out->mnemonic, sizeof(out->mnemonic), "%s", TC_MNEMONIC_17_1);
        snprintf(out->target, sizeof(out->target), "%s", TC_TARGET_LOCAL);
        snprintf(out->handler, sizeof(out->handler), "are_you_alive");
        out->seq = (uint16_t)(ccsds_get16(buf + 2) & CCSDS_SEQ_MASK);
        return TC_ACCEPTED;
    }
    enum tc_reject r = check_frame(db, buf, len, &h);
    if (r != TC_ACCEPTED)
        return reject(st, r);
    const uint8_t *app = buf + CCSDS_PRIMARY_LEN + (h.sec_hdr ? 5 : 0);
    uint16_t opcode = ccsds_get16(app);
    uint32_t data = ccsds_get32(app + 2);
    /* From here the packet is intact, so what it asked for is worth showing in telemetry. */
    st->last_opcode = opcode;
    st->last_data = data;
    int k = tcdb_find_opcode(db, opcode);
    if (k < 0)
        return reject(st, TC_REJ_OPCODE);
    const struct tc_def *c = &db->c[k];
    double value = 0.0;
    if (tcdb_decode_value(c, data, &value) != 0)
        return reject(st, TC_REJ_DATA);
    if (is_arm(c)) {
        int t = data <= 0xFFFFu ? tcdb_find_opcode(db, (uint16_t)data) : -1;
        if (t < 0 || !db->c[t].critical)
            return reject(st, TC_REJ_DATA);
    }
    if (!env->running)
        return reject(st, TC_REJ_SIM_STATE);
    /* Before the ARM is looked at: a command that cannot be queued must not use one up. */
    if (env->queue_full)
        return reject(st, TC_REJ_QUEUE_FULL);
    if (c->critical) {
        if (st->armed != opcode)
            return reject(st, TC_REJ_NOT_ARMED);
        int64_t window_ns = (int64_t)(c->arm_window_s * 1e9);
        if (env->t_ns - st->arm_t_ns > window_ns) {
            st->armed = 0;
            return reject(st, TC_REJ_ARM_EXPIRED);
        }
        st->armed = 0; /* an ARM is good for one execution */
    }
    if (is_arm(c)) {
        st->armed = (uint16_t)data;
        st->arm_t_ns = env->t_ns;
    }
    st->accepted++;
    out->def = k;
    snprintf(out->mnemonic, sizeof(out->mnemonic), "%s", c->mnemonic);
    snprintf(out->target, sizeof(out->target), "%s", c->target);
    snprintf(out->handler, sizeof(out->handler), "%s", c->handler);
    out->opcode = opcode;
    out->seq = h.seq_count;
    out->raw = data;
    out->value = value;
    out->critical = c->critical;
    return TC_ACCEPTED;
}

size_t tc_encode(uint16_t apid, uint16_t seq, bool pus, uint16_t opcode, uint32_t data,
                 uint8_t *out, size_t outlen)
{
    size_t total = pus ? TC_PKT_LEN : TC_PKT_LEN_NOSEC;
    if (outlen < total)
        return 0;
    struct ccsds_hdr h = {
        .version = 0,
        .type = 1,
        .sec_hdr = pus,
        .apid = apid,
        .seq_flags = 3,
        .seq_count = seq,
        .data_len = (uint16_t)(total - CCSDS_PRIMARY_LEN - 1),
    };
    ccsds_hdr_put(&h, out);
    uint8_t *p = out + CCSDS_PRIMARY_LEN;
    if (pus) {
        p[0] = (uint8_t)(TC_PUS_VERSION << 4); /* acknowledgement flags: none requested */
        p[1] = TC_PUS_SERVICE;
        p[2] = TC_PUS_SUBTYPE;
        ccsds_put16(p + 3, TC_SOURCE_GROUND);
        p += 5;
    }
    ccsds_put16(p, opcode);
    ccsds_put32(p + 2, data);
    ccsds_put16(out + total - 2, ccsds_crc16(out, total - 2, 0xFFFF));
    return total;
}

size_t tc_build_packet(const struct tcdb *db, const char *mnemonic, const char *value, uint16_t seq,
                       uint8_t *out, size_t outlen, char *err, size_t errlen)
{
    int k = tcdb_find(db, mnemonic);
    if (k < 0) {
        snprintf(err, errlen, "%s: no such telecommand in %s", mnemonic, db->path);
        return 0;
    }
    const struct tc_def *c = &db->c[k];
    uint32_t raw = 0;
    if (is_arm(c) && value != NULL && tcdb_find(db, value) >= 0) {
        /* ARM names the command it arms, which reads better than its opcode. */
        raw = db->c[tcdb_find(db, value)].opcode;
    } else if (tcdb_encode_value(c, value, &raw, err, errlen) != 0) {
        return 0;
    }
    size_t n = tc_encode(db->apid, seq, true, c->opcode, raw, out, outlen);
    if (n == 0)
        snprintf(err, errlen, "output buffer of %zu bytes is smaller than %d", outlen, TC_PKT_LEN);
    return n;
}

int tc_pool_define(struct pool *pool, struct tc_pool_ids *ids, char *err, size_t errlen)
{
    if ((ids->acc = pool_define(pool, "TC.ACC_COUNT", "", "tmtc", err, errlen)) < 0 ||
        (ids->rej = pool_define(pool, "TC.REJ_COUNT", "", "tmtc", err, errlen)) < 0 ||
        (ids->last_opcode = pool_define(pool, "TC.LAST_OPCODE", "", "tmtc", err, errlen)) < 0 ||
        (ids->last_data = pool_define(pool, "TC.LAST_DATA", "", "tmtc", err, errlen)) < 0 ||
        (ids->last_reject = pool_define(pool, "TC.LAST_REJECT", "", "tmtc", err, errlen)) < 0 ||
        (ids->armed = pool_define(pool, "TC.ARMED", "", "tmtc", err, errlen)) < 0)
        return -1;
    return 0;
}

void tc_publish(const struct tc_state *st, struct pool *pool, const struct tc_pool_ids *ids,
                int64_t t_ns)
{
    pool_put(pool, ids->acc, st->accepted, t_ns);
    pool_put(pool, ids->rej, st->rejected, t_ns);
    pool_put(pool, ids->last_opcode, st->last_opcode, t_ns);
    pool_put(pool, ids->last_data, st->last_data, t_ns);
    pool_put(pool, ids->last_reject, st->last_reject, t_ns);
    pool_put(pool, ids->armed, st->armed, t_ns);
}

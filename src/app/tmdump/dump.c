/* artss-tmdump's stream decoder (see dump.h). */
#include "dump.h"

#include "link/lk_pus.h"

#include <ctype.h>
#include <erfa.h>
#include <string.h>

#include "tmtc/ccsds.h"
#include "tmtc/tm_calib.h"

#define JD_1958 2436204.5

void dump_init(struct dump *d, const struct tmdb *db, FILE *out)
{
    memset(d, 0, sizeof(*d));
    d->db = db;
    d->out = out;
    d->next_major_id = -1;
    d->pus_apid = -1;
    d->apid_frame = TM_APID_FRAME;
    d->apid_dwell = TM_APID_DWELL;
}

/* Could a packet start here? The checks are those a corrupted header is unlikely to pass. */
static bool plausible(const struct dump *d, const uint8_t *b, size_t *total)
{
    struct ccsds_hdr h;
    ccsds_hdr_get(b, &h);
    *total = ccsds_total_len(&h);
    return h.version == 0 && h.type == 0 && h.sec_hdr && h.seq_flags == 3 &&
           (h.apid == d->apid_frame || h.apid == d->apid_dwell || h.apid == d->pus_apid) &&
           *total >= TM_PKT_HDR_LEN + 2 && *total <= DUMP_BUF;
}

#define OTHER_MORE ((size_t)-1)

/* On a shared port: a whole packet of another APID (telemetry, a correct CRC) is another
 * spacecraft's. Returns its length; OTHER_MORE when its header says so but the rest has not come
 * yet; 0 when it is not one. */
static size_t other_packet(const struct dump *d, const uint8_t *b, size_t n)
{
    struct ccsds_hdr h;
    ccsds_hdr_get(b, &h);
    size_t total = ccsds_total_len(&h);
    if (!d->shared || h.version != 0 || h.type != 0 || h.seq_flags != 3 || total < 9 ||
        total > DUMP_BUF)
        return 0;
    if (total > n)
        return OTHER_MORE;
    return ccsds_crc16(b, total - 2, 0xFFFF) == ccsds_get16(b + total - 2) ? total : 0;
}

static void tai_text(struct ccsds_cuc t, char *buf, size_t n)
{
    int y, m, dd, hmsf[4];
    double days = ccsds_cuc_seconds(t) / 86400.0;
    if (eraD2dtf("TAI", 3, JD_1958, days, &y, &m, &dd, hmsf) != 0) {
        snprintf(buf, n, "%.3f s", ccsds_cuc_seconds(t));
        return;
    }
    snprintf(buf, n, "%04d-%02d-%02dT%02d:%02d:%02d.%03d TAI", y, m, dd, hmsf[0], hmsf[1], hmsf[2],
             hmsf[3]);
}

static void print_value(struct dump *d, const struct tm_param *p, uint32_t bits)
{
    double eng = tm_param_eng(p, bits);
    fprintf(d->out, "  %-16s ", p->name);
    if (p->cal.kind == TM_CAL_STATES) {
        int64_t raw = p->type == TM_RAW_SIGNED ? (int64_t)eng : (int64_t)bits;
        const char *s = tm_calib_state(&p->cal, raw);
        if (s != NULL)
            fprintf(d->out, "%s", s);
        else
            fprintf(d->out, "undefined state %lld", (long long)raw);
    } else {
        fprintf(d->out, "%.9g%s%s", eng, p->unit[0] ? " " : "", p->unit);
    }
    if (d->raw)
        fprintf(d->out, "  (raw 0x%0*X)", (p->bits + 3) / 4, bits);
    enum tm_level lv = tm_limit_level(&p->lim, eng);
    if (lv != TM_LIM_NOMINAL)
        fprintf(d->out, "  [%s]", tm_level_name(lv));
    fputc('\n', d->out);
}

static void print_frame(struct dump *d, const uint8_t *f, uint16_t counter, int id,
                        struct ccsds_cuc t)
{
    char ts[48];
    tai_text(t, ts, sizeof(ts));
    fprintf(d->out, "minor frame %d counter %u at %s\n", id, counter, ts);
    for (int i = 0; i < d->db->nparams; i++) {
        const struct tm_param *p = &d->db->p[i];
        if (tm_param_in_frame(p, id))
            print_value(d, p, tm_frame_get(f, p->word, p->bit, p->bits));
    }
}

/* A whole major frame: prime parameters from minor frame 24, subcommutated ones from every
 * minor frame that carries them. */
static void print_major(struct dump *d)
{
    char ts[48];
    struct ccsds_cuc t = {(uint32_t)d->major_t, 0};
    tai_text(t, ts, sizeof(ts));
    fprintf(d->out, "major frame %llu starting at %s\n", (unsigned long long)d->majors, ts);
    for (int i = 0; i < d->db->nparams; i++) {
        const struct tm_param *p = &d->db->p[i];
        for (int k = 0; k < TM_MINOR_FRAMES; k++) {
            if (!tm_param_in_frame(p, k) || (p->prime && k != TM_MINOR_FRAMES - 1))
                continue;
            if (!p->prime)
                fprintf(d->out, "  [%02d]", k);
            print_value(d, p, tm_frame_get(d->frames[k], p->word, p->bit, p->bits));
        }
    }
}

static void problem(struct dump *d, const char *fmt, const char *what, uint64_t off)
{
    fprintf(d->out, "%s at byte %llu: %s\n", fmt, (unsigned long long)off, what);
}

static void check_seq(struct dump *d, int k, uint16_t seq, uint64_t off)
{
    if (d->have_seq[k]) {
        uint16_t want = (uint16_t)((d->last_seq[k] + 1) & CCSDS_SEQ_MASK);
        if (seq != want) {
            char m[128];
            snprintf(m, sizeof(m), "APID %d sequence count %u, expected %u (%u packets missing)",
                     k ? d->apid_dwell : d->apid_frame, seq, want,
                     (unsigned)((seq - want) & CCSDS_SEQ_MASK));
            problem(d, "GAP", m, off);
            d->gaps++;
        }
    }
    d->have_seq[k] = true;
    d->last_seq[k] = seq;
}

static void frame_packet(struct dump *d, const struct tm_packet *pk, uint64_t off)
{
    const uint8_t *f = pk->data;
    char m[160];
    if (pk->data_len != TM_FRAME_WORDS) {
        snprintf(m, sizeof(m), "frame packet with %zu data bytes, expected %d", pk->data_len,
                 TM_FRAME_WORDS);
        problem(d, "BAD", m, off);
        d->bad++;
        return;
    }
    if (f[0] != TM_SYNC0 || f[1] != TM_SYNC1 || f[2] != TM_SYNC2 || f[3] >= TM_MINOR_FRAMES) {
        snprintf(m, sizeof(m), "sync %02X %02X %02X or minor frame ID %u wrong", f[0], f[1], f[2],
                 f[3]);
        problem(d, "BAD", m, off);
        d->bad++;
        return;
    }
    int id = f[3];
    uint16_t counter = ccsds_get16(f + 4);
    if (d->have_frame) {
        uint16_t want = (uint16_t)(d->last_counter + 1);
        int want_id = (d->last_id + 1) % TM_MINOR_FRAMES;
        if (counter != want) {
            uint16_t lost = (uint16_t)(counter - want);
            snprintf(m, sizeof(m), "frame counter %u, expected %u (%u minor frames missing)",
                     counter, want, lost);
            problem(d, "GAP", m, off);
            d->gaps++;
            d->missing += lost;
        } else if (id != want_id) {
            snprintf(m, sizeof(m), "minor frame ID %d follows %d", id, d->last_id);
            problem(d, "BAD", m, off);
            d->bad++;
        }
        if (counter != want || id != want_id)
            d->next_major_id = -1;
    }
    d->have_frame = true;
    d->last_counter = counter;
    d->last_id = (uint8_t)id;
    d->frame_pkts++;
    if (!d->major && !d->quiet)
        print_frame(d, f, counter, id, pk->t);
    /* Major frame assembly restarts at every ID 0 and after any discontinuity. */
    if (id == 0) {
        d->next_major_id = 0;
        d->major_t = ccsds_cuc_seconds(pk->t);
    }
    if (d->next_major_id == id) {
        memcpy(d->frames[id], f, TM_FRAME_WORDS);
        d->next_major_id = id + 1;
        if (id == TM_MINOR_FRAMES - 1) {
            d->majors++;
            if (d->major && !d->quiet)
                print_major(d);
            d->next_major_id = -1;
        }
    }
}

static void dwell_packet(struct dump *d, const struct tm_packet *pk, uint64_t off)
{
    const uint8_t *p = pk->data;
    int n = pk->data_len >= 2 ? p[0] : -1;
    if (n < 1 || n > TM_DWELL_MAX || pk->data_len != 2u + (size_t)n * TM_DWELL_ENTRY) {
        problem(d, "BAD", "dwell packet with a wrong sample count or length", off);
        d->bad++;
        return;
    }
    d->dwell_pkts++;
    if (d->quiet || d->major)
        return;
    char ts[48];
    tai_text(pk->t, ts, sizeof(ts));
    fprintf(d->out, "dwell at %s\n", ts);
    for (int j = 0; j < n; j++) {
        int param = ccsds_get16(p + 2 + j * TM_DWELL_ENTRY);
        uint32_t bits = ccsds_get32(p + 4 + j * TM_DWELL_ENTRY);
        if (param >= d->db->nparams) {
            fprintf(d->out, "  parameter %d is not in %s\n", param, d->db->path);
            continue;
        }
        print_value(d, &d->db->p[param], bits);
    }
}

/* A PUS report (docs/link.md section 5): one line naming it, with the request it verifies. */
static void pus_packet(struct dump *d, const uint8_t *b, size_t n, uint64_t off)
{
    if (n < LK_PUS_TM_HDR + 2 || ccsds_crc16(b, n - 2, 0xFFFF) != ccsds_get16(b + n - 2)) {
        problem(d, "BAD", "PUS report too short or with a bad CRC", off);
        d->bad++;
        return;
    }
    d->pus_pkts++;
    if (d->quiet || d->major)
        return;
    const uint8_t *s = b + CCSDS_PRIMARY_LEN, *data = b + LK_PUS_TM_HDR;
    fprintf(d->out, "PUS TM[%u,%u] #%u", s[1], s[2], ccsds_get16(s + 3));
    if (s[1] == 1 && n >= LK_PUS_TM_HDR + 6)
        fprintf(d->out, " request APID %u seq %u", ccsds_get16(data) & 0x7FFu,
                ccsds_get16(data + 2) & CCSDS_SEQ_MASK);
    if (s[1] == 1 && s[2] % 2 == 0 && n >= LK_PUS_TM_HDR + 8)
        fprintf(d->out, " failed: code %u", ccsds_get16(data + 4));
    if (s[1] == 5 && n >= LK_PUS_TM_HDR + 4 && ccsds_get16(data) < d->db->nparams)
        fprintf(d->out, " event %s: %s -> %s", d->db->p[ccsds_get16(data)].name,
                tm_level_name((enum tm_level)(data[2] % 5)),
                tm_level_name((enum tm_level)(data[3] % 5)));
    /* One of the spacecraft's own events: its text, printable characters only. */
    if (s[1] == 5 && n >= LK_PUS_TM_HDR + 5 && ccsds_get16(data) >= LK_PUS_EVENT_MODEL &&
        (size_t)data[2] + 5 <= n - LK_PUS_TM_HDR) {
        fprintf(d->out, " event of model %u: ", ccsds_get16(data) - LK_PUS_EVENT_MODEL);
        for (unsigned i = 0; i < data[2]; i++)
            fputc(isprint(data[3 + i]) ? data[3 + i] : '?', d->out);
    }
    fprintf(d->out, "\n");
}

void dump_feed(struct dump *d, const uint8_t *data, size_t n)
{
    while (n > 0) {
        size_t room = DUMP_BUF - d->len, take = n < room ? n : room;
        memcpy(d->buf + d->len, data, take);
        d->len += take;
        data += take;
        n -= take;
        size_t pos = 0;
        bool resync = false;
        while (d->len - pos >= CCSDS_PRIMARY_LEN) {
            size_t total = 0;
            if (!plausible(d, d->buf + pos, &total)) {
                size_t other = other_packet(d, d->buf + pos, d->len - pos);
                if (other == OTHER_MORE)
                    break; /* perhaps another spacecraft's packet, not complete yet */
                if (other > 0) {
                    d->other_pkts++;
                    pos += other;
                    continue;
                }
                if (!resync)
                    problem(d, "BAD", "no packet header here, resynchronising", d->offset + pos);
                resync = true;
                pos++;
                d->skipped_bytes++;
                continue;
            }
            if (d->len - pos < total)
                break;
            if ((ccsds_get16(d->buf + pos) & 0x7FFu) == (unsigned)d->pus_apid) {
                d->packets++;
                pus_packet(d, d->buf + pos, total, d->offset + pos);
                pos += total;
                continue;
            }
            struct tm_packet pk;
            enum tm_pkt_error e = tm_packet_parse(d->buf + pos, total, &pk);
            if (e != TM_PKT_OK) {
                problem(d, "BAD", tm_pkt_error_name(e), d->offset + pos);
                d->bad++;
                /* Trust the length only when it is one the formatter makes; otherwise the
                 * header itself may be what is damaged. */
                bool known = total == TM_PKT_FRAME_LEN ||
                             (total > TM_PKT_HDR_LEN + 4 && total <= TM_PKT_DWELL_MAX &&
                              (total - TM_PKT_HDR_LEN - 4) % TM_DWELL_ENTRY == 0);
                size_t skip = known ? total : 1;
                pos += skip;
                d->skipped_bytes += skip;
                resync = !known;
                continue;
            }
            resync = false;
            d->packets++;
            int k = pk.h.apid == d->apid_dwell;
            check_seq(d, k, pk.h.seq_count, d->offset + pos);
            if (k)
                dwell_packet(d, &pk, d->offset + pos);
            else
                frame_packet(d, &pk, d->offset + pos);
            pos += total;
        }
        memmove(d->buf, d->buf + pos, d->len - pos);
        d->len -= pos;
        d->offset += pos;
    }
}

void dump_finish(struct dump *d)
{
    if (d->len > 0) {
        problem(d, "BAD", "stream ends inside a packet", d->offset);
        d->bad++;
    }
}

void dump_summary(const struct dump *d)
{
    fprintf(d->out,
            "summary: %llu packets (%llu frames, %llu dwell), %llu complete major frames, "
            "%llu bad, %llu gaps (%llu minor frames missing), %llu bytes skipped\n",
            (unsigned long long)d->packets, (unsigned long long)d->frame_pkts,
            (unsigned long long)d->dwell_pkts, (unsigned long long)d->majors,
            (unsigned long long)d->bad, (unsigned long long)d->gaps, (unsigned long long)d->missing,
            (unsigned long long)d->skipped_bytes);
    if (d->shared)
        fprintf(d->out, "other spacecraft on the port: %llu packets skipped\n",
                (unsigned long long)d->other_pkts);
    if (d->pus_apid >= 0)
        fprintf(d->out, "PUS reports: %llu (APID %d; counted among the packets)\n",
                (unsigned long long)d->pus_pkts, d->pus_apid);
}

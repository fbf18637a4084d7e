/* Exports of a recording: CSV of pool entries, the TM stream as raw packets or pcapng. */
#include <fcntl.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "kernel/simtime.h"
#include "link/lk_demux.h"
#include "link/lk_rs.h"
#include "ops/rec_export.h"
#include "ops/rec_store.h"

#define MAX_COLS 256

sqlite3 *rec_open_read(const char *path, char *err, size_t errlen)
{
    sqlite3 *db = NULL;
    sqlite3_stmt *q = NULL;
    char ring[1100];
    snprintf(ring, sizeof(ring), "%s.ring", path);
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "cannot open the recording %s", path);
        return NULL;
    }
    close(fd);
    bool ok = sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL) == SQLITE_OK &&
              sqlite3_prepare_v2(db, "SELECT value FROM meta WHERE key = 'format'", -1, &q, NULL) ==
                  SQLITE_OK &&
              sqlite3_step(q) == SQLITE_ROW &&
              strcmp((const char *)sqlite3_column_text(q, 0), REC_FORMAT) == 0;
    if (!ok)
        snprintf(err, errlen, "%s: not an ARTSS recording of format '%s' (%s)", path, REC_FORMAT,
                 db != NULL ? sqlite3_errmsg(db) : "cannot open");
    sqlite3_finalize(q);
    if (!ok) {
        sqlite3_close(db);
        return NULL;
    }
    if (access(ring, F_OK) == 0)
        fprintf(stderr,
                "note: %s exists: the recording is still running, or artss was killed while "
                "recording (then 'artss recover %s' adds what it holds)\n",
                ring, path);
    return db;
}

char *rec_meta(sqlite3 *db, const char *key, char *buf, size_t len)
{
    sqlite3_stmt *q;
    buf[0] = '\0';
    if (sqlite3_prepare_v2(db, "SELECT value FROM meta WHERE key = ?", -1, &q, NULL) == SQLITE_OK) {
        sqlite3_bind_text(q, 1, key, -1, SQLITE_STATIC);
        if (sqlite3_step(q) == SQLITE_ROW && sqlite3_column_text(q, 0) != NULL)
            snprintf(buf, len, "%s", (const char *)sqlite3_column_text(q, 0));
        sqlite3_finalize(q);
    }
    return buf;
}

/* ---- CSV ---- */

struct col {
    char name[64];
    sqlite3_stmt *q; /* this entry's samples in time order */
    bool more;       /* q has a row not yet taken */
    int64_t next_t;
    bool have, valid; /* the value held for the current row */
    double v;
};

static void col_step(struct col *c)
{
    c->more = sqlite3_step(c->q) == SQLITE_ROW;
    if (c->more)
        c->next_t = sqlite3_column_int64(c->q, 0);
}

/* Takes every sample of C at or before T into the held value. */
static void col_take(struct col *c, int64_t t)
{
    while (c->more && c->next_t <= t) {
        c->have = true;
        c->valid = sqlite3_column_type(c->q, 1) != SQLITE_NULL;
        c->v = sqlite3_column_double(c->q, 1);
        col_step(c);
    }
}

static void emit(FILE *out, const struct simtime_epoch *ep, int64_t t, const struct col *c, int n)
{
    char utc[40] = "";
    if (ep != NULL)
        simtime_format_utc(ep, t, utc, sizeof(utc));
    fprintf(out, "%.3f,%s", (double)t * 1e-9, utc);
    for (int i = 0; i < n; i++) {
        if (c[i].have && c[i].valid)
            fprintf(out, ",%.17g", c[i].v);
        else
            fputc(',', out);
    }
    fputc('\n', out);
}

static int split_params(const char *list, struct col *cols, int *n, char *err, size_t errlen)
{
    *n = 0;
    const char *p = list;
    while (*p != '\0') {
        size_t len = strcspn(p, ",");
        if (len == 0 || len >= sizeof(cols[0].name) || *n >= MAX_COLS) {
            snprintf(err, errlen,
                     "--params: expected NAME,NAME,... (at most %d names of up to 63 "
                     "characters), got '%s'",
                     MAX_COLS, list);
            return -1;
        }
        memcpy(cols[*n].name, p, len);
        cols[*n].name[len] = '\0';
        for (int i = 0; i < *n; i++)
            if (strcmp(cols[i].name, cols[*n].name) == 0) {
                snprintf(err, errlen, "--params: %s is named twice", cols[i].name);
                return -1;
            }
        (*n)++;
        p += len;
        if (*p == ',')
            p++;
    }
    if (*n == 0) {
        snprintf(err, errlen, "--params: no names given");
        return -1;
    }
    return 0;
}

/* A header cell as RFC 4180 wants it: quoted when it holds a comma, quote or line break. */
static void header_cell(FILE *out, const char *s)
{
    if (strpbrk(s, ",\"\r\n") == NULL) {
        fputs(s, out);
        return;
    }
    fputc('"', out);
    for (; *s != '\0'; s++) {
        if (*s == '"')
            fputc('"', out);
        fputc(*s, out);
    }
    fputc('"', out);
}

static int64_t next_time(const struct col *c, int n)
{
    int64_t t = INT64_MAX;
    for (int i = 0; i < n; i++)
        if (c[i].more && c[i].next_t < t)
            t = c[i].next_t;
    return t;
}

static int64_t ceil_multiple(int64_t t, int64_t step)
{
    int64_t q = t / step;
    if (q * step < t)
        q++;
    return q * step;
}

int rec_export_csv(const struct rec_csv_opts *o, FILE *out, char *err, size_t errlen)
{
    struct col *cols = calloc(MAX_COLS, sizeof(*cols));
    int n = 0, rc = -1;
    sqlite3 *db = NULL;
    if (cols == NULL || split_params(o->params, cols, &n, err, errlen) != 0 ||
        (db = rec_open_read(o->db, err, errlen)) == NULL)
        goto out;
    for (int i = 0; i < n; i++) {
        if (sqlite3_prepare_v2(db,
                               "SELECT t_ns, eng FROM sample WHERE name = ?1 AND block_t1 >= ?2 "
                               "AND block_t0 <= ?3 ORDER BY t_ns",
                               -1, &cols[i].q, NULL) != SQLITE_OK) {
            snprintf(err, errlen, "%s: %s", o->db, sqlite3_errmsg(db));
            goto out;
        }
        sqlite3_bind_text(cols[i].q, 1, cols[i].name, -1, SQLITE_STATIC);
        /* Samples from before FROM count: a cell holds the latest value at or before its row. */
        sqlite3_bind_int64(cols[i].q, 2, INT64_MIN);
        sqlite3_bind_int64(cols[i].q, 3, o->to_ns);
        sqlite3_stmt *known;
        sqlite3_prepare_v2(db, "SELECT 1 FROM param WHERE name = ?", -1, &known, NULL);
        sqlite3_bind_text(known, 1, cols[i].name, -1, SQLITE_STATIC);
        bool is = sqlite3_step(known) == SQLITE_ROW;
        sqlite3_finalize(known);
        if (!is) {
            snprintf(err, errlen, "--params: %s is not in recording %s", cols[i].name, o->db);
            goto out;
        }
        col_step(&cols[i]);
    }
    char ebuf[64];
    struct simtime_epoch ep, *epp = NULL;
    char why[100];
    if (simtime_parse_utc(rec_meta(db, "epoch_utc", ebuf, sizeof(ebuf)), 0.0, &ep, why,
                          sizeof(why)) == 0)
        epp = &ep;
    fprintf(out, "t_s,utc");
    for (int i = 0; i < n; i++) {
        fputc(',', out);
        header_cell(out, cols[i].name);
    }
    fputc('\n', out);
    int64_t first = next_time(cols, n);
    if (first == INT64_MAX) {
        rc = 0; /* no samples: the header only */
        goto out;
    }
    if (o->every_ns > 0) {
        /* Rows on whole multiples of the step, from the first at or after the start. */
        int64_t start = o->from_ns != INT64_MIN ? o->from_ns : first;
        int64_t end = o->to_ns;
        if (end == INT64_MAX) {
            end = first;
            for (int i = 0; i < n; i++) {
                sqlite3_stmt *q;
                sqlite3_prepare_v2(db, "SELECT max(block_t1) FROM sample WHERE name = ?", -1, &q,
                                   NULL);
                sqlite3_bind_text(q, 1, cols[i].name, -1, SQLITE_STATIC);
                if (sqlite3_step(q) == SQLITE_ROW && sqlite3_column_int64(q, 0) > end)
                    end = sqlite3_column_int64(q, 0);
                sqlite3_finalize(q);
            }
        }
        for (int64_t g = ceil_multiple(start, o->every_ns); g <= end; g += o->every_ns) {
            for (int i = 0; i < n; i++)
                col_take(&cols[i], g);
            emit(out, epp, g, cols, n);
        }
    } else {
        for (int64_t t = first; t != INT64_MAX && t <= o->to_ns; t = next_time(cols, n)) {
            for (int i = 0; i < n; i++)
                col_take(&cols[i], t);
            if (t >= o->from_ns)
                emit(out, epp, t, cols, n);
        }
    }
    rc = 0;
out:
    for (int i = 0; cols != NULL && i < n; i++)
        sqlite3_finalize(cols[i].q);
    sqlite3_close(db);
    free(cols);
    return rc;
}

/* ---- TM ---- */

static void put32(FILE *f, uint32_t v)
{
    fwrite(&v, 4, 1, f); /* pcapng is written in the machine's order, told by the magic */
}

static void pad4(FILE *f, size_t n)
{
    static const uint8_t zero[4] = {0};
    fwrite(zero, 1, (4 - n % 4) % 4, f);
}

/* Section header and one interface: link type 252 (Wireshark upper PDU), times in ns. */
static void pcapng_head(FILE *f)
{
    put32(f, 0x0A0D0D0A);
    put32(f, 28);
    put32(f, 0x1A2B3C4D);
    uint16_t ver[2] = {1, 0};
    fwrite(ver, 2, 2, f);
    int64_t section = -1;
    fwrite(&section, 8, 1, f);
    put32(f, 28);
    put32(f, 1);
    put32(f, 32);
    uint16_t lt[2] = {252, 0};
    fwrite(lt, 2, 2, f);
    put32(f, 0);                  /* no snap length */
    uint16_t tsresol[2] = {9, 1}; /* if_tsresol: 10^-9 s */
    fwrite(tsresol, 2, 2, f);
    uint8_t v[4] = {9, 0, 0, 0};
    fwrite(v, 1, 4, f);
    put32(f, 0); /* opt_endofopt */
    put32(f, 32);
}

/* The upper-PDU header: the dissector's name ("ccsds", NUL padded to 8), end of options. */
static const uint8_t pdu_tags[] = {0, 12, 0, 8, 'c', 'c', 's', 'd', 's', 0, 0, 0, 0, 0, 0, 0};

static void pcapng_packet(FILE *f, int64_t unix_ns, const void *data, size_t len)
{
    size_t cap = sizeof(pdu_tags) + len;
    uint32_t total = (uint32_t)(28 + cap + (4 - cap % 4) % 4 + 4);
    put32(f, 6);
    put32(f, total);
    put32(f, 0);
    put32(f, (uint32_t)((uint64_t)unix_ns >> 32));
    put32(f, (uint32_t)((uint64_t)unix_ns & 0xffffffffu));
    put32(f, (uint32_t)cap);
    put32(f, (uint32_t)cap);
    fwrite(pdu_tags, 1, sizeof(pdu_tags), f);
    fwrite(data, 1, len, f);
    pad4(f, cap);
    put32(f, total);
}

/* Rebuilding the space packets of a frame recording for pcapng. */
struct pcap_demux {
    struct lk_profile prof;
    struct lk_demux dm;
    FILE *out;
    int64_t base, t_ns;
    long *count;
};

static void demux_packet(void *ctx, unsigned vcid, const uint8_t *pkt, size_t n)
{
    (void)vcid;
    struct pcap_demux *pd = ctx;
    pcapng_packet(pd->out, pd->base + pd->t_ns, pkt, n);
    (*pd->count)++;
}

static bool flag(const char *w, bool *v)
{
    *v = strcmp(w, "true") == 0;
    return *v || strcmp(w, "false") == 0;
}

/* The TM frame settings the recorder wrote into meta 'link' (rec.c). */
static int link_profile(const char *text, struct lk_profile *p)
{
    unsigned scid, len, rs;
    char ocf[8], fecf[8], rnd[8];
    lk_profile_default(p);
    p->kind = LK_PROFILE_CCSDS;
    if (sscanf(text, "ccsds scid %u frame_length %u ocf %7s fecf %7s randomise %7s reed_solomon %u",
               &scid, &len, ocf, fecf, rnd, &rs) != 6 ||
        scid > 1023 || len < LK_TMF_MIN || len > LK_TMF_MAX || !flag(ocf, &p->tm_ocf) ||
        !flag(fecf, &p->tm_fecf) || !flag(rnd, &p->tm_randomise) ||
        (rs != 0 && (!lk_rs_depth_ok(rs) || len != LK_RS_K * rs)))
        return -1;
    p->scid = (uint16_t)scid;
    p->tm_frame_len = (uint16_t)len;
    p->tm_rs_depth = (uint16_t)rs;
    return 0;
}

/* The epoch ("2027-03-15T00:00:00.000Z") in ns of Unix time (UTC, leap seconds not counted). */
static int64_t epoch_unix_ns(const char *iso)
{
    struct tm tm = {0};
    int ms = 0;
    if (sscanf(iso, "%d-%d-%dT%d:%d:%d.%dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
               &tm.tm_min, &tm.tm_sec, &ms) < 6)
        return 0;
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    return (int64_t)timegm(&tm) * 1000000000LL + (int64_t)ms * 1000000LL;
}

int rec_export_tm(const char *path, enum rec_tm_format fmt, int64_t from_ns, int64_t to_ns,
                  FILE *out, long *count, char *err, size_t errlen)
{
    *count = 0;
    sqlite3 *db = rec_open_read(path, err, errlen);
    if (db == NULL)
        return -1;
    char ebuf[64], ubuf[64];
    int64_t base = epoch_unix_ns(rec_meta(db, "epoch_utc", ebuf, sizeof(ebuf)));
    /* pcapng names Wireshark's CCSDS dissector, which reads space packets: from a recording of
     * TM frames (ccsds link profile) the packets are rebuilt as the ground rebuilds them. */
    const char *unit = rec_meta(db, "tm_unit", ubuf, sizeof(ubuf));
    struct pcap_demux *pd = NULL;
    if (fmt == REC_TM_PCAPNG && strcmp(unit, "ccsds-tm-frame-asm") == 0) {
        char lbuf[1400];
        pd = calloc(1, sizeof(*pd));
        if (pd == NULL || link_profile(rec_meta(db, "link", lbuf, sizeof(lbuf)), &pd->prof) != 0) {
            snprintf(err, errlen, "%s: %s", path,
                     pd == NULL ? "out of memory"
                                : "meta 'link' does not describe the TM frames (expected "
                                  "'ccsds scid N frame_length N ocf B fecf B randomise B "
                                  "reed_solomon I ...')");
            free(pd);
            sqlite3_close(db);
            return -1;
        }
        pd->out = out;
        pd->base = base;
        pd->count = count;
        lk_demux_init(&pd->dm, &pd->prof, demux_packet, NULL, pd);
    } else if (unit[0] != '\0' && strcmp(unit, "ccsds-space-packet") != 0 &&
               strcmp(unit, "ccsds-tm-frame-asm") != 0) {
        snprintf(err, errlen, "%s: TM unit '%s' is not one this version knows", path, unit);
        sqlite3_close(db);
        return -1;
    }
    sqlite3_stmt *q;
    if (sqlite3_prepare_v2(db,
                           "SELECT t_ns, data FROM tm WHERE t_ns >= ? AND t_ns <= ? ORDER BY seq",
                           -1, &q, NULL) != SQLITE_OK) {
        snprintf(err, errlen, "%s: %s", path, sqlite3_errmsg(db));
        sqlite3_close(db);
        return -1;
    }
    sqlite3_bind_int64(q, 1, from_ns);
    sqlite3_bind_int64(q, 2, to_ns);
    if (fmt == REC_TM_PCAPNG)
        pcapng_head(out);
    int step;
    while ((step = sqlite3_step(q)) == SQLITE_ROW) {
        const void *d = sqlite3_column_blob(q, 1);
        size_t len = (size_t)sqlite3_column_bytes(q, 1);
        if (pd != NULL) { /* the packets this frame completes, at the frame's time */
            pd->t_ns = sqlite3_column_int64(q, 0);
            lk_demux_stream(&pd->dm, d, len);
            continue;
        }
        if (fmt == REC_TM_PCAPNG)
            pcapng_packet(out, base + sqlite3_column_int64(q, 0), d, len);
        else
            fwrite(d, 1, len, out);
        (*count)++;
    }
    free(pd);
    int rc = step == SQLITE_DONE && !ferror(out) ? 0 : -1;
    if (rc != 0)
        snprintf(err, errlen, "%s: %s", path,
                 step != SQLITE_DONE ? sqlite3_errmsg(db) : "write error");
    sqlite3_finalize(q);
    sqlite3_close(db);
    return rc;
}

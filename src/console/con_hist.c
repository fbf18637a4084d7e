/* Recent history for the console's plots: a bounded ring of pool snapshots that the console
 * thread fills every CON_HIST_US from the shared snapshot (never the simulation thread, never
 * more memory than CON_HIST_SAMPLES rows, and only when the lock is free: a busy simulation
 * thread is never asked to hand it over for history), and answers to "hist" requests from it.
 * Intervals that reach before the ring are read from SQLite recordings: the one being written, or a
 * recording file of the file directory (artss --files) named by the client. Recordings are read
 * only through their documented schema (docs/operations.md): samples through the one-row-per-sample
 * view (rec_sql below), the listing from the block bounds. In a fleet each of the first
 * CON_SNAP_ALWAYS spacecraft has its own ring (about 7 MB each for the default spacecraft). */
#include <dirent.h>
#include <math.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "console/con_internal.h"
#include "ops/ops.h"
#include "ops/rec.h"
#include "util/fconf.h"

struct con_ring {
    int width;    /* pool entries per row; 0 = empty ring */
    uint64_t gen; /* the core the rows belong to */
    int head, n;  /* oldest row, rows held */
    double *t_ms; /* UTC of each row, ms since 1970 */
    int64_t *sim_ns;
    float *v; /* CON_HIST_SAMPLES x width engineering values, NaN = invalid */
    double last_sim_s;
};

struct con_hist {
    struct con_ring ring[CON_SNAP_ALWAYS]; /* one per spacecraft of the fleet's first ones */
    lws_sorted_usec_list_t sul;
    struct con_server *srv;
};

/* The recording's one-row-per-sample view (docs/operations.md); the block bounds let SQLite use
 * its (param, t1) index instead of expanding every block of the entry. */
static const char rec_sql[] = "SELECT t_ns, eng, valid FROM sample WHERE name = ?1 AND "
                              "block_t1 >= ?2 AND block_t0 <= ?3 AND t_ns >= ?2 AND "
                              "t_ns <= ?3 ORDER BY t_ns";

static void hist_reset(struct con_ring *h, int width, uint64_t gen)
{
    free(h->v);
    h->v = width > 0 ? malloc((size_t)CON_HIST_SAMPLES * (size_t)width * sizeof(float)) : NULL;
    if (width > 0 && h->t_ms == NULL)
        h->t_ms = malloc(CON_HIST_SAMPLES * sizeof(*h->t_ms));
    if (width > 0 && h->sim_ns == NULL)
        h->sim_ns = malloc(CON_HIST_SAMPLES * sizeof(*h->sim_ns));
    h->width = h->v != NULL && h->t_ms != NULL && h->sim_ns != NULL ? width : 0;
    h->gen = gen;
    h->head = h->n = 0;
    h->last_sim_s = -1;
}

/* One row of spacecraft K from the shared snapshot when simulation time moved since the last. */
static void ring_sample(struct con_ring *h, const struct con_snap *sn, int k)
{
    const struct con_snap_sc *sc = k < sn->nsc ? &sn->sc[k] : NULL;
    int count = sc != NULL ? sc->count : 0;
    /* A new core (init) or time going back (restore): the rows no longer describe this
     * run, and the ring must stay in time order for the look-ups below. */
    if (sn->gen != h->gen || count != h->width || sn->sim_s < h->last_sim_s)
        hist_reset(h, count, sn->gen);
    if (h->width > 0 && sn->sim_s != h->last_sim_s) {
        int row = (h->head + h->n) % CON_HIST_SAMPLES;
        if (h->n == CON_HIST_SAMPLES)
            h->head = (h->head + 1) % CON_HIST_SAMPLES;
        else
            h->n++;
        h->t_ms[row] = sn->utc_ms;
        h->sim_ns[row] = (int64_t)llround(sn->sim_s * 1e9);
        float *v = h->v + (size_t)row * (size_t)h->width;
        for (int i = 0; i < h->width; i++)
            v[i] = sc->e[i].valid ? (float)sc->e[i].eng : NAN;
        h->last_sim_s = sn->sim_s;
    }
}

static void hist_sample(lws_sorted_usec_list_t *sul)
{
    struct con_hist *h = lws_container_of(sul, struct con_hist, sul);
    struct con_server *srv = h->srv;
    con_snap_refresh(srv, false);
    const struct con_snap *sn = srv->snap;
    if (sn->taken_ns != 0)
        for (int k = 0; k < CON_SNAP_ALWAYS; k++)
            ring_sample(&h->ring[k], sn, k);
    lws_sul_schedule(srv->ctx, 0, &h->sul, hist_sample, CON_HIST_US);
}

struct con_hist *con_hist_start(struct con_server *srv)
{
    struct con_hist *h = calloc(1, sizeof(*h));
    if (h == NULL)
        return NULL;
    h->srv = srv;
    for (int k = 0; k < CON_SNAP_ALWAYS; k++)
        h->ring[k].last_sim_s = -1;
    lws_sul_schedule(srv->ctx, 0, &h->sul, hist_sample, CON_HIST_US);
    return h;
}

void con_hist_free(struct con_hist *h)
{
    if (h == NULL)
        return;
    for (int k = 0; k < CON_SNAP_ALWAYS; k++)
        free(h->ring[k].t_ms), free(h->ring[k].sim_ns), free(h->ring[k].v);
    free(h);
}

double con_utc_ms(const struct simtime_epoch *ep, int64_t t_ns)
{
    double d1, d2;
    simtime_utc(ep, t_ns, &d1, &d2);
    return ((d1 - 2440587.5) + d2) * 86400000.0;
}

/* Appends [t_ms, value] points, thinning to at most max by keeping every k-th. */
struct pts {
    struct strbuf *b;
    int n;
};
static void pt_add(struct pts *p, double t_ms, double v)
{
    if (p->n++ > 0)
        sb_add(p->b, ",", 1);
    sb_add(p->b, "[", 1);
    con_json_num(p->b, t_ms);
    sb_add(p->b, ",", 1);
    con_json_num(p->b, v);
    sb_add(p->b, "]", 1);
}

/* Recording FILE's samples of NAME between two simulation times; t_ms from its epoch. */
static int rec_read(const char *file, const char *name, int64_t lo_ns, int64_t hi_ns,
                    double epoch_ms, int max, struct pts *out, char *err, size_t errlen)
{
    sqlite3 *db = NULL;
    sqlite3_stmt *st = NULL;
    if (sqlite3_open_v2(file, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(db, rec_sql, -1, &st, NULL) != SQLITE_OK) {
        snprintf(err, errlen, "recording %s: %s", file, db != NULL ? sqlite3_errmsg(db) : "?");
        sqlite3_close(db);
        return -1;
    }
    sqlite3_bind_text(st, 1, name, -1, SQLITE_STATIC);
    sqlite3_bind_int64(st, 2, lo_ns);
    sqlite3_bind_int64(st, 3, hi_ns);
    /* First count, to thin evenly; the file is not changed by us between the two passes. */
    int total = 0;
    while (sqlite3_step(st) == SQLITE_ROW)
        total++;
    sqlite3_reset(st);
    int k = total > max ? (total + max - 1) / max : 1;
    for (int i = 0; sqlite3_step(st) == SQLITE_ROW; i++)
        if ((max == 1 ? i == total - 1 : i % k == 0) && sqlite3_column_int(st, 2) != 0)
            pt_add(out, epoch_ms + (double)sqlite3_column_int64(st, 0) * 1e-6,
                   sqlite3_column_double(st, 1));
    sqlite3_finalize(st);
    sqlite3_close(db);
    return 0;
}

/* The recording's epoch (meta epoch_utc) as UTC ms since 1970. */
static int rec_epoch_ms(const char *file, double *ms, char *err, size_t errlen)
{
    sqlite3 *db = NULL;
    sqlite3_stmt *st = NULL;
    int rc = -1;
    if (sqlite3_open_v2(file, &db, SQLITE_OPEN_READONLY, NULL) == SQLITE_OK &&
        sqlite3_prepare_v2(db, "SELECT value FROM meta WHERE key = 'epoch_utc'", -1, &st, NULL) ==
            SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW) {
        struct simtime_epoch ep;
        const char *iso = (const char *)sqlite3_column_text(st, 0);
        if (iso != NULL && simtime_parse_utc(iso, 0, &ep, err, errlen) == 0) {
            *ms = con_utc_ms(&ep, 0);
            rc = 0;
        }
    } else
        snprintf(err, errlen, "recording %s: not an ARTSS recording (%s)", file,
                 db != NULL ? sqlite3_errmsg(db) : "cannot open");
    sqlite3_finalize(st);
    sqlite3_close(db);
    return rc;
}

/* "hist ID NAME START_MS END_MS MAX [FILE]": the points of pool entry NAME in [START, END]
 * (UTC ms), from the ring and the running recording, or from recording FILE alone; at most MAX,
 * thinned evenly, and for MAX 1 the newest one. */
void con_hist_request(struct con_ws *w, long id, const char *args)
{
    char name[CON_SUB_NAME_MAX], file[256] = "";
    double t0, t1;
    int max = 0;
    if (sscanf(args, "%79s %lf %lf %d %255s", name, &t0, &t1, &max, file) < 4 || max < 1 ||
        max > 20000 || !(t1 >= t0)) {
        con_ws_error(w, "hist", id, "hist: expected ID NAME START_MS END_MS MAX(1..20000) [FILE]");
        return;
    }
    if (file[0] != '\0' && (!con_static_path_ok(file) || strchr(file, '/') != NULL)) {
        con_ws_error(w, "hist", id, "hist: a recording is named by its file name alone");
        return;
    }
    struct con_server *srv = w->srv;
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"hist\",\"id\":%ld,\"ok\":true,\"name\":", id);
    con_json_str(&b, name);
    sb_add(&b, ",\"pts\":[", 8);
    struct pts out = {&b, 0};
    char err[400] = "", recfile[CON_PATH_MAX] = "";
    struct sim *s = srv->sim;
    sim_lock(s);
    const char *entry;
    int sck = con_sc_name(s, name, &entry); /* ENTRY or SC:ENTRY */
    pool_id pid = sck >= 0 ? pool_find(&sim_sc(s, sck)->pool, entry) : -1;
    struct simtime_epoch ep = s->core->epoch;
    /* The running recording holds the spacecraft it was started for (ops.rec_sc) only. */
    if (file[0] == '\0' && s->ops != NULL && s->ops->rec != NULL && s->ops->rec_sc == sck)
        snprintf(recfile, sizeof(recfile), "%s", rec_path(s->ops->rec));
    sim_unlock(s);
    if (sck < 0)
        snprintf(err, sizeof(err), "hist: no spacecraft named in '%s'", name);
    const struct con_ring *h = sck >= 0 && sck < CON_SNAP_ALWAYS ? &srv->hist->ring[sck] : NULL;
    double epoch_ms = con_utc_ms(&ep, 0);
    char path[FCONF_PATH_MAX];
    if (file[0] != '\0') {
        /* Only regular files of the file directory, like every file a client names. */
        if (fconf_path(s->files_dir, file, false, path, sizeof(path), err, sizeof(err)) == 0 &&
            rec_epoch_ms(path, &epoch_ms, err, sizeof(err)) == 0)
            rec_read(path, entry, (int64_t)((t0 - epoch_ms) * 1e6),
                     (int64_t)((t1 - epoch_ms) * 1e6), epoch_ms, max, &out, err, sizeof(err));
    } else {
        /* The part before the ring's oldest row comes from the running recording. */
        double ring_t0 = h != NULL && h->n > 0 ? h->t_ms[h->head] : INFINITY;
        if (t0 < ring_t0 && recfile[0] != '\0')
            rec_read(recfile, entry, (int64_t)((t0 - epoch_ms) * 1e6),
                     (int64_t)((fmin(t1, ring_t0 - 1) - epoch_ms) * 1e6), epoch_ms, max / 2 + 1,
                     &out, err, sizeof(err));
        int first = -1, cnt = 0;
        for (int i = 0; h != NULL && pid >= 0 && pid < h->width && i < h->n; i++) {
            double t = h->t_ms[(h->head + i) % CON_HIST_SAMPLES];
            if (t >= t0 && t <= t1) {
                if (first < 0)
                    first = i;
                cnt++;
            }
        }
        int k = cnt > max ? (cnt + max - 1) / max : 1;
        if (max == 1 && cnt > 0) { /* a table's latest value: the newest row of the interval */
            first += cnt - 1;
            cnt = 1;
        }
        for (int i = 0; first >= 0 && i < cnt; i += k) {
            int row = (h->head + first + i) % CON_HIST_SAMPLES;
            float v = h->v[(size_t)row * (size_t)h->width + (size_t)pid];
            if (!isnan(v))
                pt_add(&out, h->t_ms[row], (double)v);
        }
    }
    sb_add(&b, "]", 1);
    if (err[0] != '\0') {
        sb_add(&b, ",\"warning\":", 11);
        con_json_str(&b, err);
    }
    sb_add(&b, "}", 1);
    con_ws_push(w, &b, false);
}

/* "recs ID": the recordings in the file directory with their epochs and parameters. */
void con_hist_recordings(struct con_ws *w, long id)
{
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"recs\",\"id\":%ld,\"ok\":true,\"recs\":[", id);
    const char *root = w->srv->sim->files_dir;
    DIR *d = opendir(root);
    int n = 0;
    for (struct dirent *e; d != NULL && (e = readdir(d)) != NULL && n < 200;) {
        size_t len = strlen(e->d_name);
        if (len < 4 || strcmp(e->d_name + len - 3, ".db") != 0 || !con_static_path_ok(e->d_name))
            continue;
        double epoch_ms;
        char err[300];
        sqlite3 *db = NULL;
        sqlite3_stmt *st = NULL;
        char path[FCONF_PATH_MAX];
        if (fconf_path(root, e->d_name, false, path, sizeof(path), err, sizeof(err)) != 0 ||
            rec_epoch_ms(path, &epoch_ms, err, sizeof(err)) != 0 ||
            sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK ||
            sqlite3_prepare_v2(db,
                               "SELECT p.name, p.unit, MIN(b.t0), MAX(b.t1) FROM param p "
                               "JOIN block b ON b.param = p.id GROUP BY p.id ORDER BY p.name",
                               -1, &st, NULL) != SQLITE_OK) {
            sqlite3_close(db);
            continue;
        }
        if (n++ > 0)
            sb_add(&b, ",", 1);
        sb_add(&b, "{\"file\":", 8);
        con_json_str(&b, e->d_name);
        sb_add(&b, ",\"epoch_ms\":", 12);
        con_json_num(&b, epoch_ms);
        sb_add(&b, ",\"params\":[", 11);
        for (int k = 0; sqlite3_step(st) == SQLITE_ROW; k++) {
            sb_add(&b, k ? ",[" : "[", k ? 2 : 1);
            con_json_str(&b, (const char *)sqlite3_column_text(st, 0));
            sb_add(&b, ",", 1);
            const unsigned char *unit = sqlite3_column_text(st, 1);
            con_json_str(&b, unit != NULL ? (const char *)unit : "");
            sb_printf(&b, ",%lld,%lld]", (long long)sqlite3_column_int64(st, 2),
                      (long long)sqlite3_column_int64(st, 3));
        }
        sb_add(&b, "]}", 2);
        sqlite3_finalize(st);
        sqlite3_close(db);
    }
    if (d != NULL)
        closedir(d);
    sb_add(&b, "]}", 2);
    con_ws_push(w, &b, false);
}

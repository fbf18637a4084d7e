/* The recorder: lock-free single-producer/single-consumer rings filled on the simulation thread
 * and a writer thread that owns the SQLite connection. */
#include <pthread.h>
#include <sqlite3.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "kernel/sim.h"
#include "ops/rec.h"
#include "tmtc/tms.h"

#define REC_SAMPLES   (1u << 18) /* 6 MB: 2.6 s of a 1000-entry pool at 100 Hz */
#define REC_PACKETS   1024u
#define REC_EVENTS    256
#define REC_COMMIT_NS 100000000LL /* a transaction per 100 ms of wall time at most */

struct rec_sample {
    int64_t t_ns;
    int32_t id;
    int32_t valid;
    double eng;
};

struct rec_packet {
    int64_t t_ns;
    uint64_t seq;
    uint16_t len;
    uint8_t data[TMS_PKT_MAX];
};

struct rec {
    struct sim *sim;
    char path[1024];
    bool lossless;
    int32_t nids;
    pool_id *ids;
    char (*names)[POOL_NAME_MAX];
    char (*units)[POOL_UNIT_MAX];
    char meta[4][200]; /* spacecraft, scenario, epoch, format */

    struct rec_sample *samples;
    struct rec_packet *packets;
    /* What the simulation thread writes, what the writer writes, and the flags, each on its own
     * cache line: sharing one would bounce it between the cores on every tick. */
    struct {
        _Alignas(64) _Atomic uint64_t s_head, p_head;
        _Atomic uint64_t dropped;         /* ticks whose samples were dropped */
        _Atomic uint64_t dropped_packets; /* TM packets dropped */
        uint64_t tm_after;                /* last TM packet seq copied */
        uint64_t tm_count;                /* packets recorded: their seq in the file */
        bool first;                       /* the first tick samples every entry */
    } prod;
    struct {
        _Alignas(64) _Atomic uint64_t s_tail, p_tail;
        _Atomic uint64_t written_samples, written_packets, written_events;
    } cons;
    _Alignas(64) atomic_bool stop;
    atomic_bool failed;
    pthread_t th;
};

static int64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static void wait_space(struct rec *r, _Atomic uint64_t *head, _Atomic uint64_t *tail, uint64_t cap)
{
    while (atomic_load_explicit(head, memory_order_relaxed) -
               atomic_load_explicit(tail, memory_order_acquire) >=
           cap) {
        if (atomic_load(&r->failed) || atomic_load(&r->stop))
            return;
        struct timespec ts = {0, 200000};
        nanosleep(&ts, NULL);
    }
}

static void push_packet(void *ctx, const uint8_t *p, size_t n)
{
    struct rec *r = ctx;
    uint64_t h = atomic_load_explicit(&r->prod.p_head, memory_order_relaxed);
    if (r->lossless)
        wait_space(r, &r->prod.p_head, &r->cons.p_tail, REC_PACKETS);
    if (h - atomic_load_explicit(&r->cons.p_tail, memory_order_acquire) >= REC_PACKETS) {
        atomic_fetch_add(&r->prod.dropped_packets, 1);
        return;
    }
    struct rec_packet *slot = &r->packets[h % REC_PACKETS];
    slot->t_ns = r->sim->core->t_ns;
    slot->seq = ++r->prod.tm_count;
    slot->len = (uint16_t)(n < TMS_PKT_MAX ? n : TMS_PKT_MAX);
    memcpy(slot->data, p, slot->len);
    atomic_store_explicit(&r->prod.p_head, h + 1, memory_order_release);
}

void rec_tick(struct rec *r, const struct sim_core *c)
{
    if (atomic_load_explicit(&r->failed, memory_order_relaxed))
        return;
    uint64_t h = atomic_load_explicit(&r->prod.s_head, memory_order_relaxed);
    uint64_t room = REC_SAMPLES - (h - atomic_load_explicit(&r->cons.s_tail, memory_order_acquire));
    if (room < (uint64_t)r->nids) {
        if (!r->lossless) {
            /* The writer is behind: this tick's samples are dropped, counted as one dropped
             * tick, so that a full ring costs the tick almost nothing. */
            atomic_store_explicit(&r->prod.dropped,
                                  atomic_load_explicit(&r->prod.dropped, memory_order_relaxed) + 1,
                                  memory_order_relaxed);
            goto packets;
        }
        wait_space(r, &r->prod.s_head, &r->cons.s_tail, REC_SAMPLES - (uint64_t)r->nids + 1);
    }
    const struct pool_entry *pe = c->pool.e;
    for (int32_t i = 0; i < r->nids; i++) {
        const struct pool_entry *e = &pe[r->ids[i]];
        if (e->t_ns != c->t_ns && !r->prod.first)
            continue;
        struct rec_sample *sl = &r->samples[h % REC_SAMPLES];
        sl->t_ns = c->t_ns;
        sl->id = i;
        sl->valid = e->valid;
        sl->eng = e->eng;
        h++;
    }
    r->prod.first = false;
    atomic_store_explicit(&r->prod.s_head, h, memory_order_release);
packets:
    if (c->tms != NULL && c->tms->next_seq != r->prod.tm_after) {
        uint64_t lost = 0;
        r->prod.tm_after = tms_read(c->tms, r->prod.tm_after, &lost, push_packet, r);
    }
}

/* ---- the writer thread ---- */

struct writer {
    sqlite3 *db;
    sqlite3_stmt *ins_sample, *ins_tm, *ins_event;
    uint64_t ev_after;
};

static int exec(sqlite3 *db, const char *sql)
{
    return sqlite3_exec(db, sql, NULL, NULL, NULL) == SQLITE_OK ? 0 : -1;
}

static const char schema[] =
    "PRAGMA journal_mode=WAL;"
    "PRAGMA synchronous=NORMAL;"
    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
    "CREATE TABLE param(id INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, unit TEXT);"
    "CREATE TABLE sample(t_ns INTEGER NOT NULL, param INTEGER NOT NULL, eng REAL,"
    " valid INTEGER NOT NULL);"
    "CREATE TABLE tm(seq INTEGER NOT NULL, t_ns INTEGER NOT NULL, data BLOB NOT NULL);"
    "CREATE TABLE event(seq INTEGER NOT NULL, sim_ns INTEGER NOT NULL, wall_ns INTEGER NOT NULL,"
    " severity TEXT, source TEXT, user TEXT, text TEXT);";

static int w_open(struct rec *r, struct writer *w)
{
    static const char *const keys[4] = {"spacecraft", "scenario", "epoch_utc", "format"};
    if (sqlite3_open_v2(r->path, &w->db,
                        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                        NULL) != SQLITE_OK ||
        exec(w->db, schema) != 0 || exec(w->db, "BEGIN") != 0)
        return -1;
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(w->db, "INSERT INTO meta VALUES(?,?)", -1, &st, NULL) != SQLITE_OK)
        return -1;
    for (int i = 0; i < 4; i++) {
        sqlite3_bind_text(st, 1, keys[i], -1, SQLITE_STATIC);
        sqlite3_bind_text(st, 2, r->meta[i], -1, SQLITE_STATIC);
        sqlite3_step(st);
        sqlite3_reset(st);
    }
    sqlite3_finalize(st);
    if (sqlite3_prepare_v2(w->db, "INSERT INTO param VALUES(?,?,?)", -1, &st, NULL) != SQLITE_OK)
        return -1;
    for (int32_t i = 0; i < r->nids; i++) {
        sqlite3_bind_int(st, 1, i);
        sqlite3_bind_text(st, 2, r->names[i], -1, SQLITE_STATIC);
        sqlite3_bind_text(st, 3, r->units[i], -1, SQLITE_STATIC);
        sqlite3_step(st);
        sqlite3_reset(st);
    }
    sqlite3_finalize(st);
    if (exec(w->db, "COMMIT") != 0 ||
        sqlite3_prepare_v2(w->db, "INSERT INTO sample VALUES(?,?,?,?)", -1, &w->ins_sample, NULL) !=
            SQLITE_OK ||
        sqlite3_prepare_v2(w->db, "INSERT INTO tm VALUES(?,?,?)", -1, &w->ins_tm, NULL) !=
            SQLITE_OK ||
        sqlite3_prepare_v2(w->db, "INSERT INTO event VALUES(?,?,?,?,?,?,?)", -1, &w->ins_event,
                           NULL) != SQLITE_OK)
        return -1;
    return 0;
}

static bool step_ok(sqlite3_stmt *st)
{
    int rc = sqlite3_step(st);
    sqlite3_reset(st);
    return rc == SQLITE_DONE;
}

/* One transaction: whatever is in the rings now (up to REC_COMMIT_NS of work) and new events. */
static int w_pass(struct rec *r, struct writer *w)
{
    int64_t t0 = mono_ns();
    bool ok = exec(w->db, "BEGIN") == 0;
    uint64_t tail = atomic_load_explicit(&r->cons.s_tail, memory_order_relaxed);
    uint64_t head = atomic_load_explicit(&r->prod.s_head, memory_order_acquire);
    uint64_t n = 0;
    while (ok && tail != head) {
        const struct rec_sample *sl = &r->samples[tail % REC_SAMPLES];
        sqlite3_bind_int64(w->ins_sample, 1, sl->t_ns);
        sqlite3_bind_int(w->ins_sample, 2, sl->id);
        sqlite3_bind_double(w->ins_sample, 3, sl->eng);
        sqlite3_bind_int(w->ins_sample, 4, sl->valid);
        ok = step_ok(w->ins_sample);
        tail++;
        if (++n % 4096 == 0) {
            atomic_store_explicit(&r->cons.s_tail, tail, memory_order_release);
            if (mono_ns() - t0 > REC_COMMIT_NS)
                break;
            head = atomic_load_explicit(&r->prod.s_head, memory_order_acquire);
        }
    }
    atomic_store_explicit(&r->cons.s_tail, tail, memory_order_release);
    atomic_fetch_add(&r->cons.written_samples, n);
    uint64_t pt = atomic_load_explicit(&r->cons.p_tail, memory_order_relaxed);
    uint64_t ph = atomic_load_explicit(&r->prod.p_head, memory_order_acquire);
    for (; ok && pt != ph; pt++) {
        const struct rec_packet *p = &r->packets[pt % REC_PACKETS];
        sqlite3_bind_int64(w->ins_tm, 1, (sqlite3_int64)p->seq);
        sqlite3_bind_int64(w->ins_tm, 2, p->t_ns);
        sqlite3_bind_blob(w->ins_tm, 3, p->data, p->len, SQLITE_STATIC);
        ok = step_ok(w->ins_tm);
        atomic_fetch_add(&r->cons.written_packets, 1);
    }
    atomic_store_explicit(&r->cons.p_tail, pt, memory_order_release);
    struct ev_entry ev[REC_EVENTS];
    int ne;
    while (ok && (ne = evlog_since(&r->sim->log, w->ev_after, ev, REC_EVENTS)) > 0) {
        for (int i = 0; ok && i < ne; i++) {
            sqlite3_stmt *st = w->ins_event;
            sqlite3_bind_int64(st, 1, (sqlite3_int64)ev[i].seq);
            sqlite3_bind_int64(st, 2, ev[i].sim_ns);
            sqlite3_bind_int64(st, 3, ev[i].wall_ns);
            sqlite3_bind_text(st, 4, ev_severity_name(ev[i].sev), -1, SQLITE_STATIC);
            sqlite3_bind_text(st, 5, ev[i].source, -1, SQLITE_TRANSIENT);
            sqlite3_bind_text(st, 6, ev[i].user, -1, SQLITE_TRANSIENT);
            sqlite3_bind_text(st, 7, ev[i].text, -1, SQLITE_TRANSIENT);
            ok = step_ok(st);
            w->ev_after = ev[i].seq;
        }
        atomic_fetch_add(&r->cons.written_events, (uint64_t)ne);
    }
    ok = ok && exec(w->db, "COMMIT") == 0;
    return ok ? 0 : -1;
}

static void *writer_main(void *arg)
{
    struct rec *r = arg;
    struct writer w = {0};
    /* Events from just before the start (the "recording started" line) belong in the file. */
    w.ev_after = evlog_last_seq(&r->sim->log);
    w.ev_after = w.ev_after > 0 ? w.ev_after - 1 : 0;
    const char *what = "open";
    bool ok = w_open(r, &w) == 0;
    while (ok) {
        bool last = atomic_load(&r->stop);
        what = "write";
        ok = w_pass(r, &w) == 0;
        /* After stop nothing new arrives: drain the rings to the end. */
        if (last && (atomic_load(&r->prod.s_head) != atomic_load(&r->cons.s_tail) ||
                     atomic_load(&r->prod.p_head) != atomic_load(&r->cons.p_tail)))
            continue;
        if (last)
            break;
        struct timespec ts = {0, 50000000};
        if (atomic_load_explicit(&r->prod.s_head, memory_order_acquire) ==
            atomic_load_explicit(&r->cons.s_tail, memory_order_relaxed))
            nanosleep(&ts, NULL);
    }
    if (ok)
        exec(w.db, "CREATE INDEX IF NOT EXISTS sample_param_t ON sample(param, t_ns);");
    else {
        atomic_store(&r->failed, true);
        evlog_add(&r->sim->log, 0, EV_ERROR, "rec", NULL, "recording to %s failed (%s): %s",
                  r->path, what, w.db != NULL ? sqlite3_errmsg(w.db) : "cannot open");
    }
    sqlite3_finalize(w.ins_sample);
    sqlite3_finalize(w.ins_tm);
    sqlite3_finalize(w.ins_event);
    sqlite3_close(w.db);
    return NULL;
}

/* ---- control ---- */

struct match_ctx {
    struct rec *r;
    const struct pool *pool;
};

static void add_match(const struct pool_entry *e, void *ctx)
{
    struct match_ctx *m = ctx;
    pool_id id = (pool_id)(e - m->pool->e);
    for (int32_t i = 0; i < m->r->nids; i++)
        if (m->r->ids[i] == id)
            return;
    struct rec *r = m->r;
    r->ids[r->nids] = id;
    snprintf(r->names[r->nids], POOL_NAME_MAX, "%s", e->name);
    snprintf(r->units[r->nids], POOL_UNIT_MAX, "%s", e->unit);
    r->nids++;
}

static void rec_free(struct rec *r)
{
    if (r == NULL)
        return;
    free(r->ids);
    free(r->names);
    free(r->units);
    free(r->samples);
    free(r->packets);
    free(r);
}

struct rec *rec_start(struct sim *s, const char *path, const char (*patterns)[256], int n,
                      bool lossless, char *err, size_t errlen)
{
    const struct sim_core *c = s->core;
    if (access(path, F_OK) == 0) {
        snprintf(err, errlen, "record: %s exists already: record into a new file", path);
        return NULL;
    }
    struct rec *r = aligned_alloc(64, (sizeof(struct rec) + 63) / 64 * 64);
    if (r != NULL)
        memset(r, 0, sizeof(*r));
    size_t cap = (size_t)c->pool.count + 1;
    if (r == NULL || (r->ids = calloc(cap, sizeof(*r->ids))) == NULL ||
        (r->names = calloc(cap, sizeof(*r->names))) == NULL ||
        (r->units = calloc(cap, sizeof(*r->units))) == NULL ||
        (r->samples = malloc(sizeof(*r->samples) * REC_SAMPLES)) == NULL ||
        (r->packets = malloc(sizeof(*r->packets) * REC_PACKETS)) == NULL) {
        snprintf(err, errlen, "record: out of memory");
        rec_free(r);
        return NULL;
    }
    /* Touch the rings now, not page by page inside ticks. */
    memset(r->samples, 0, sizeof(*r->samples) * REC_SAMPLES);
    memset(r->packets, 0, sizeof(*r->packets) * REC_PACKETS);
    r->sim = s;
    r->lossless = lossless;
    r->prod.first = true;
    snprintf(r->path, sizeof(r->path), "%s", path);
    struct match_ctx m = {r, &c->pool};
    if (n == 0)
        pool_match(&c->pool, NULL, add_match, &m);
    for (int i = 0; i < n; i++)
        if (pool_match(&c->pool, patterns[i], add_match, &m) == 0) {
            snprintf(err, errlen, "record: no pool entry matches '%s' (see 'list')", patterns[i]);
            rec_free(r);
            return NULL;
        }
    snprintf(r->meta[0], sizeof(r->meta[0]), "%s", c->cfg.sc != NULL ? c->cfg.sc->name : "");
    snprintf(r->meta[1], sizeof(r->meta[1]), "%s", c->cfg.scen != NULL ? c->cfg.scen->name : "");
    simtime_format_utc(&c->epoch, 0, r->meta[2], sizeof(r->meta[2]));
    snprintf(r->meta[3], sizeof(r->meta[3]), "artss-recording 1");
    /* The TM packets from now on, not those already in the link's ring. */
    if (c->tms != NULL)
        r->prod.tm_after = c->tms->next_seq;
    /* Make sure the file can be created before saying yes. */
    FILE *probe = fopen(path, "wx");
    if (probe == NULL) {
        snprintf(err, errlen, "record: cannot create %s", path);
        rec_free(r);
        return NULL;
    }
    fclose(probe);
    unlink(path);
    if (pthread_create(&r->th, NULL, writer_main, r) != 0) {
        snprintf(err, errlen, "record: cannot start the writer thread");
        rec_free(r);
        return NULL;
    }
    return r;
}

void rec_stop(struct rec *r)
{
    if (r == NULL)
        return;
    atomic_store(&r->stop, true);
    pthread_join(r->th, NULL);
    rec_free(r);
}

void rec_describe(const struct rec *r, char *buf, size_t len)
{
    snprintf(buf, len,
             "recording %s entries %d samples %llu tm %llu events %llu dropped_ticks %llu "
             "dropped_tm %llu%s",
             r->path, r->nids, (unsigned long long)atomic_load(&r->cons.written_samples),
             (unsigned long long)atomic_load(&r->cons.written_packets),
             (unsigned long long)atomic_load(&r->cons.written_events),
             (unsigned long long)atomic_load(&r->prod.dropped),
             (unsigned long long)atomic_load(&r->prod.dropped_packets),
             atomic_load(&r->failed) ? " FAILED" : "");
}

const char *rec_path(const struct rec *r)
{
    return r->path;
}

bool rec_failed(const struct rec *r)
{
    return atomic_load(&r->failed);
}

/* Writing a recording's SQLite database: schema, blocks of samples, packets, events. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ops/rec_store.h"
#include "util/strbuf.h"

static int exec(sqlite3 *db, const char *sql)
{
    return sqlite3_exec(db, sql, NULL, NULL, NULL) == SQLITE_OK ? 0 : -1;
}

/* "CASE k.k WHEN 0 THEN P0 WHEN 1 THEN P1 ... END" over the REC_BLOCK columns named PREFIX. */
static void case_expr(struct strbuf *b, const char *prefix)
{
    sb_printf(b, "CASE k.k");
    for (int i = 0; i < REC_BLOCK; i++)
        sb_printf(b, " WHEN %d THEN %s%d", i, prefix, i);
    sb_printf(b, " END");
}

/* The schema (docs/operations.md). A block's samples are v0..v(n-1); their times are
 * t0 + k * dt when the samples are evenly spaced, else t0 + block_t.dK. A NULL value is an
 * invalid sample (SQLite has no NaN either: a NaN is stored as NULL). */
static void schema(struct strbuf *b)
{
    /* 16 KB pages: half the writes and a sixth of the reads (at WAL checkpoints) of the default
     * 4 KB, and fuller pages; the kernel's side of the writes was 40 % of the writer's CPU. */
    sb_printf(b, "PRAGMA page_size=16384;"
                 "PRAGMA journal_mode=WAL;"
                 /* One transaction with the meta and param rows (rec_store_create commits). */
                 "BEGIN;"
                 "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
                 "CREATE TABLE param(id INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, unit TEXT,"
                 " rule TEXT);"
                 "CREATE TABLE block(param INTEGER NOT NULL, t0 INTEGER NOT NULL,"
                 " t1 INTEGER NOT NULL, n INTEGER NOT NULL, dt INTEGER");
    for (int i = 0; i < REC_BLOCK; i++)
        sb_printf(b, ", v%d REAL", i);
    sb_printf(b, ");CREATE TABLE block_t(block INTEGER PRIMARY KEY");
    for (int i = 0; i < REC_BLOCK; i++)
        sb_printf(b, ", d%d INTEGER", i);
    sb_printf(b,
              ");CREATE INDEX block_param_t1 ON block(param, t1);"
              "CREATE TABLE k(k INTEGER PRIMARY KEY);"
              "WITH RECURSIVE c(x) AS (SELECT 0 UNION ALL SELECT x + 1 FROM c WHERE x < %d)"
              " INSERT INTO k SELECT x FROM c;"
              "CREATE TABLE tm(seq INTEGER PRIMARY KEY, t_ns INTEGER NOT NULL,"
              " data BLOB NOT NULL);"
              "CREATE TABLE event(seq INTEGER NOT NULL, sim_ns INTEGER NOT NULL,"
              " wall_ns INTEGER NOT NULL, severity TEXT, source TEXT, user TEXT, text TEXT);"
              "CREATE VIEW sample AS SELECT param, name, t_ns, eng, eng IS NOT NULL AS valid,"
              " block_t0, block_t1 FROM (SELECT b.param AS param, p.name AS name,"
              " b.t0 + CASE WHEN b.dt IS NOT NULL THEN k.k * b.dt ELSE ",
              REC_BLOCK - 1);
    case_expr(b, "bt.d");
    sb_printf(b, " END AS t_ns, ");
    case_expr(b, "b.v");
    sb_printf(b, " AS eng, b.t0 AS block_t0, b.t1 AS block_t1 FROM block b"
                 " JOIN k ON k.k < b.n JOIN param p ON p.id = b.param"
                 " LEFT JOIN block_t bt ON bt.block = b.rowid);");
}

static int prepare(struct rec_store *st)
{
    struct strbuf b;
    sb_init(&b);
    sb_printf(&b, "INSERT INTO block VALUES(?,?,?,?,?");
    for (int i = 0; i < REC_BLOCK; i++)
        sb_printf(&b, ",?");
    sb_printf(&b, ")");
    struct strbuf t;
    sb_init(&t);
    sb_printf(&t, "INSERT INTO block_t VALUES(?");
    for (int i = 0; i < REC_BLOCK; i++)
        sb_printf(&t, ",?");
    sb_printf(&t, ")");
    int rc = b.oom || t.oom ||
                     sqlite3_prepare_v2(st->db, b.p, -1, &st->ins_block, NULL) != SQLITE_OK ||
                     sqlite3_prepare_v2(st->db, t.p, -1, &st->ins_times, NULL) != SQLITE_OK ||
                     sqlite3_prepare_v2(st->db, "INSERT INTO tm VALUES(?,?,?)", -1, &st->ins_tm,
                                        NULL) != SQLITE_OK ||
                     sqlite3_prepare_v2(st->db, "INSERT INTO event VALUES(?,?,?,?,?,?,?)", -1,
                                        &st->ins_event, NULL) != SQLITE_OK
                 ? -1
                 : 0;
    sb_free(&b);
    sb_free(&t);
    return rc;
}

static int open_db(struct rec_store *st, const char *path, int flags, char *err, size_t errlen)
{
    if (sqlite3_open_v2(path, &st->db, flags | SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK) {
        snprintf(err, errlen, "cannot open %s: %s", path,
                 st->db != NULL ? sqlite3_errmsg(st->db) : "out of memory");
        return -1;
    }
    /* No fsync at all: a kill -9 of artss loses nothing the kernel has (the journal covers what
     * is not yet committed), and that is the guarantee a recording gives. Against a crash of the
     * operating system or a power cut it gives none (docs/operations.md): NORMAL's fsyncs at each
     * WAL checkpoint cost 0.2-0.3 s of a 36,000 s run at max speed, 20-40 ms of them at its end,
     * and their I/O slows the simulation thread on this class of VM. */
    exec(st->db, "PRAGMA synchronous=OFF");
    return 0;
}

static int alloc_blocks(struct rec_store *st, int32_t n, char *err, size_t errlen)
{
    st->nparams = n;
    st->open = calloc((size_t)(n > 0 ? n : 1), sizeof(*st->open));
    if (st->open == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    return 0;
}

int rec_store_create(struct rec_store *st, const char *path, const char *const *meta,
                     const struct rec_param_info *params, int32_t nparams, char *err, size_t errlen)
{
    memset(st, 0, sizeof(*st));
    if (open_db(st, path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, err, errlen) != 0)
        return -1;
    struct strbuf b;
    sb_init(&b);
    schema(&b);
    int rc = b.oom || exec(st->db, b.p) != 0 ? -1 : 0;
    sb_free(&b);
    sqlite3_stmt *q = NULL;
    if (rc == 0 &&
        sqlite3_prepare_v2(st->db, "INSERT INTO meta VALUES(?,?)", -1, &q, NULL) == SQLITE_OK) {
        for (int i = 0; meta[i] != NULL && rc == 0; i += 2) {
            sqlite3_bind_text(q, 1, meta[i], -1, SQLITE_STATIC);
            sqlite3_bind_text(q, 2, meta[i + 1], -1, SQLITE_STATIC);
            rc = sqlite3_step(q) == SQLITE_DONE ? 0 : -1;
            sqlite3_reset(q);
        }
    }
    sqlite3_finalize(q);
    q = NULL;
    if (rc == 0 && sqlite3_prepare_v2(st->db, "INSERT INTO param VALUES(?,?,?,?)", -1, &q, NULL) ==
                       SQLITE_OK) {
        for (int32_t i = 0; i < nparams && rc == 0; i++) {
            sqlite3_bind_int(q, 1, i);
            sqlite3_bind_text(q, 2, params[i].name, -1, SQLITE_STATIC);
            sqlite3_bind_text(q, 3, params[i].unit, -1, SQLITE_STATIC);
            sqlite3_bind_text(q, 4, params[i].rule, -1, SQLITE_STATIC);
            rc = sqlite3_step(q) == SQLITE_DONE ? 0 : -1;
            sqlite3_reset(q);
        }
    }
    sqlite3_finalize(q);
    if (rc != 0 || exec(st->db, "COMMIT") != 0 || prepare(st) != 0) {
        snprintf(err, errlen, "cannot create %s: %s", path, sqlite3_errmsg(st->db));
        return -1;
    }
    return alloc_blocks(st, nparams, err, errlen);
}

int rec_store_open(struct rec_store *st, const char *path, char *err, size_t errlen)
{
    memset(st, 0, sizeof(*st));
    if (open_db(st, path, SQLITE_OPEN_READWRITE, err, errlen) != 0)
        return -1;
    sqlite3_stmt *q = NULL;
    int32_t n = -1;
    if (sqlite3_prepare_v2(st->db, "SELECT count(*) FROM param", -1, &q, NULL) == SQLITE_OK &&
        sqlite3_step(q) == SQLITE_ROW)
        n = sqlite3_column_int(q, 0);
    sqlite3_finalize(q);
    if (n < 0 || prepare(st) != 0) {
        snprintf(err, errlen, "%s is not an ARTSS recording of format '%s': %s", path, REC_FORMAT,
                 sqlite3_errmsg(st->db));
        return -1;
    }
    return alloc_blocks(st, n, err, errlen);
}

void rec_store_close(struct rec_store *st)
{
    sqlite3_finalize(st->ins_block);
    sqlite3_finalize(st->ins_times);
    sqlite3_finalize(st->ins_tm);
    sqlite3_finalize(st->ins_event);
    sqlite3_close(st->db);
    free(st->open);
    memset(st, 0, sizeof(*st));
}

int rec_store_begin(struct rec_store *st)
{
    return exec(st->db, "BEGIN");
}

int rec_store_commit(struct rec_store *st)
{
    return exec(st->db, "COMMIT");
}

static bool step_ok(sqlite3_stmt *q)
{
    int rc = sqlite3_step(q);
    sqlite3_reset(q);
    return rc == SQLITE_DONE;
}

static int write_block(struct rec_store *st, int32_t param, struct rec_block *b)
{
    if (b->n == 0)
        return 0;
    int64_t dt = b->n > 1 ? b->t[1] - b->t[0] : 0;
    bool even = true;
    for (int i = 2; i < b->n && even; i++)
        even = b->t[i] - b->t[i - 1] == dt;
    sqlite3_stmt *q = st->ins_block;
    sqlite3_bind_int(q, 1, param);
    sqlite3_bind_int64(q, 2, b->t[0]);
    sqlite3_bind_int64(q, 3, b->t[b->n - 1]);
    sqlite3_bind_int(q, 4, b->n);
    if (even)
        sqlite3_bind_int64(q, 5, dt);
    else
        sqlite3_bind_null(q, 5);
    for (int i = 0; i < REC_BLOCK; i++) {
        if (i < b->n && b->valid[i])
            sqlite3_bind_double(q, 6 + i, b->v[i]);
        else
            sqlite3_bind_null(q, 6 + i);
    }
    if (!step_ok(q))
        return -1;
    if (!even) {
        sqlite3_stmt *tq = st->ins_times;
        sqlite3_bind_int64(tq, 1, sqlite3_last_insert_rowid(st->db));
        for (int i = 0; i < REC_BLOCK; i++) {
            if (i < b->n)
                sqlite3_bind_int64(tq, 2 + i, b->t[i] - b->t[0]);
            else
                sqlite3_bind_null(tq, 2 + i);
        }
        if (!step_ok(tq))
            return -1;
    }
    st->rows++;
    b->n = 0;
    return 0;
}

int rec_store_sample(struct rec_store *st, int32_t param, int64_t t_ns, bool valid, double eng)
{
    if (param < 0 || param >= st->nparams)
        return -1;
    struct rec_block *b = &st->open[param];
    /* Time went back (a restore): a block's samples stay in time order. */
    if (b->n > 0 && t_ns <= b->t[b->n - 1] && write_block(st, param, b) != 0)
        return -1;
    b->t[b->n] = t_ns;
    b->v[b->n] = eng;
    b->valid[b->n] = valid;
    return ++b->n == REC_BLOCK ? write_block(st, param, b) : 0;
}

int rec_store_flush(struct rec_store *st)
{
    for (int32_t i = 0; i < st->nparams; i++)
        if (write_block(st, i, &st->open[i]) != 0)
            return -1;
    return 0;
}

int rec_store_packet(struct rec_store *st, uint64_t seq, int64_t t_ns, const uint8_t *data,
                     size_t len)
{
    sqlite3_stmt *q = st->ins_tm;
    sqlite3_bind_int64(q, 1, (sqlite3_int64)seq);
    sqlite3_bind_int64(q, 2, t_ns);
    sqlite3_bind_blob(q, 3, data, (int)len, SQLITE_STATIC);
    return step_ok(q) ? 0 : -1;
}

int rec_store_event(struct rec_store *st, uint64_t seq, int64_t sim_ns, int64_t wall_ns,
                    const char *sev, const char *source, const char *user, const char *text)
{
    sqlite3_stmt *q = st->ins_event;
    sqlite3_bind_int64(q, 1, (sqlite3_int64)seq);
    sqlite3_bind_int64(q, 2, sim_ns);
    sqlite3_bind_int64(q, 3, wall_ns);
    sqlite3_bind_text(q, 4, sev, -1, SQLITE_STATIC);
    sqlite3_bind_text(q, 5, source, -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(q, 6, user, -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(q, 7, text, -1, SQLITE_TRANSIENT);
    return step_ok(q) ? 0 : -1;
}

const char *rec_store_error(const struct rec_store *st)
{
    return st->db != NULL ? sqlite3_errmsg(st->db) : "cannot open";
}

/* The fleet feed: one compact message a second with every spacecraft of the fleet (name,
 * position, modes, halted, alarms, anomalies, forced entries), for the console's views of the
 * whole fleet (3D orbit, ground track, fleet overview), whatever its size. A page's subscription
 * holds at most CON_MAX_SUB names, so these views cannot subscribe to a thousand spacecraft; the
 * feed is built once for all clients, from one short hold of the simulator lock (copy under the
 * lock, format after it), and sent to the clients that asked for it (`feed ID`). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "console/con_internal.h"
#include "ops/ops.h"
#include "tmtc/tms.h"

/* The pool entries of every spacecraft in the feed, in this order ("entries" of the message). */
static const char *const feed_entries[CON_FEED_NVAL] = {
    "FDM.R_ECI_X", "FDM.R_ECI_Y", "FDM.R_ECI_Z", "FDM.LON",
    "FDM.LAT",     "ACE.MODE",    "TOC.MODE",    "EPS.MODE",
};
/* Decimals of each (km: 100 m is far below a pixel; degrees: 10 m on the ground). */
static const int feed_decimals[CON_FEED_NVAL] = {1, 1, 1, 4, 4, 0, 0, 0};

struct feed_row {
    char name[CL_SC_MAX];
    char halted[32]; /* the model whose state failed, "" when running */
    int alarms, anomalies, forced;
    double v[CON_FEED_NVAL]; /* NAN: the spacecraft has no such entry, or it is invalid */
};

struct feed_ids {
    pool_id id[CON_FEED_NVAL];
    uint64_t forced_gen; /* pool.forced_gen when `forced` was counted */
    int forced;
    bool counted;
};

struct con_feed {
    int64_t taken_ns; /* CLOCK_MONOTONIC of the last refresh; 0 = never */
    uint64_t seq;     /* refreshes so far: a client sends each one once */
    int misses;       /* refreshes skipped in a row because the lock was busy */
    uint64_t gen;     /* sim generation the ids were found for */
    int n, cap;
    struct feed_ids *ids;
    struct feed_row *rows;
    struct strbuf msg; /* the message, without the LWS_PRE headroom */
};

void con_feed_free(struct con_feed *f)
{
    if (f == NULL)
        return;
    free(f->ids);
    free(f->rows);
    sb_free(&f->msg);
    free(f);
}

/* The ids of the feed's entries in each spacecraft's pool, found again when init (or a restart
 * of one spacecraft) built new cores or the fleet changed size. Lock held. */
static bool find_ids(struct con_feed *f, const struct sim *s, int n)
{
    if (n > f->cap) {
        struct feed_ids *ids = realloc(f->ids, (size_t)n * sizeof(*ids));
        if (ids == NULL)
            return false;
        f->ids = ids;
        struct feed_row *rows = realloc(f->rows, (size_t)n * sizeof(*rows));
        if (rows == NULL)
            return false;
        f->rows = rows;
        f->cap = n;
    }
    for (int k = 0; k < n; k++) {
        const struct pool *p = &sim_sc(s, k)->pool;
        for (int i = 0; i < CON_FEED_NVAL; i++)
            f->ids[k].id[i] = pool_find(p, feed_entries[i]);
        f->ids[k].counted = false;
    }
    f->n = n;
    f->gen = s->generation;
    return true;
}

/* Copies every spacecraft's row. Lock held: only plain reads, a few per spacecraft (the forced
 * count, which walks the whole pool, only when a force or release changed it). */
static void copy_rows(struct con_feed *f, const struct sim *s)
{
    for (int k = 0; k < f->n; k++) {
        const struct sim_core *c = sim_sc(s, k);
        struct feed_ids *ids = &f->ids[k];
        struct feed_row *r = &f->rows[k];
        snprintf(r->name, sizeof(r->name), "%s", c->cfg.sc_name);
        snprintf(r->halted, sizeof(r->halted), "%s",
                 c->halted ? c->models[c->halt_model].def->name : "");
        r->alarms = c->tms != NULL ? tms_alarms(c->tms) : 0;
        r->anomalies = s->ops != NULL ? s->ops->anom[c->cfg.member].n : 0;
        if (!ids->counted || ids->forced_gen != c->pool.forced_gen) {
            ids->forced = pool_forced_count(&c->pool);
            ids->forced_gen = c->pool.forced_gen;
            ids->counted = true;
        }
        r->forced = ids->forced;
        for (int i = 0; i < CON_FEED_NVAL; i++) {
            pool_id id = ids->id[i];
            /* (An id is checked against the pool: `init NAME:` swaps in a core without a new
             * generation, built from the same data, but its files may have changed.) */
            r->v[i] = id >= 0 && id < c->pool.count && c->pool.e[id].valid
                          ? pool_reported(&c->pool, id)
                          : NAN;
        }
    }
}

static void format_msg(struct con_feed *f, double sim_s, double utc_ms, int workers)
{
    struct strbuf *b = &f->msg;
    sb_clear(b);
    sb_printf(b, "{\"t\":\"fleet\",\"seq\":%llu,\"sim_s\":", (unsigned long long)f->seq);
    con_json_num(b, sim_s);
    sb_add(b, ",\"utc_ms\":", 10);
    con_json_num(b, utc_ms);
    sb_printf(b, ",\"workers\":%d,\"entries\":[", workers);
    for (int i = 0; i < CON_FEED_NVAL; i++)
        sb_printf(b, "%s\"%s\"", i ? "," : "", feed_entries[i]);
    /* Each spacecraft: [name, halted model or null, alarms, anomalies, forced, entries...]. */
    sb_add(b, "],\"sc\":[", 8);
    for (int k = 0; k < f->n; k++) {
        const struct feed_row *r = &f->rows[k];
        sb_add(b, k ? ",[" : "[", k ? 2 : 1);
        con_json_str(b, r->name);
        if (r->halted[0] != '\0') {
            sb_add(b, ",", 1);
            con_json_str(b, r->halted);
        } else
            sb_add(b, ",null", 5);
        sb_printf(b, ",%d,%d,%d", r->alarms, r->anomalies, r->forced);
        for (int i = 0; i < CON_FEED_NVAL; i++) {
            if (isfinite(r->v[i]))
                sb_printf(b, ",%.*f", feed_decimals[i], r->v[i]);
            else
                sb_add(b, ",null", 5);
        }
        sb_add(b, "]", 1);
    }
    sb_add(b, "]}", 2);
}

/* Builds the feed anew when it is older than CON_FEED_NS. The lock is tried first, as for the
 * snapshot (con_snap_refresh): free whenever the simulation thread sleeps between ticks; only
 * after a few busy tries in a row do we queue for it, so that the feed still progresses. */
static void refresh(struct con_server *srv)
{
    struct con_feed *f = srv->feed;
    int64_t now = con_now_ns();
    if (f->taken_ns != 0 && now - f->taken_ns < CON_FEED_NS)
        return;
    struct sim *s = srv->sim;
    if (pthread_mutex_trylock(&s->mu) != 0) {
        if (++f->misses < 4)
            return;
        sim_lock(s);
    }
    f->misses = 0;
    int n = sim_fleet_count(s);
    if ((n != f->n || s->generation != f->gen) && !find_ids(f, s, n)) {
        sim_unlock(s);
        return;
    }
    copy_rows(f, s);
    double sim_s = (double)s->core->t_ns * 1e-9;
    double utc_ms = con_utc_ms(&s->core->epoch, s->core->t_ns);
    int workers = sim_workers_count(s);
    sim_unlock(s);
    f->seq++;
    format_msg(f, sim_s, utc_ms, workers);
    f->taken_ns = now;
}

void con_feed_request(struct con_ws *w, long id)
{
    struct con_server *srv = w->srv;
    if (srv->feed == NULL) {
        srv->feed = calloc(1, sizeof(*srv->feed));
        if (srv->feed == NULL) {
            con_ws_error(w, "feed", id, "out of memory");
            return;
        }
        sb_init(&srv->feed->msg);
    }
    w->feed = true;
    w->feed_seq = 0; /* the current one goes out with the next live update */
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_printf(&b, "{\"t\":\"feed\",\"id\":%ld,\"ok\":true,\"period_ms\":%lld}", id,
              CON_FEED_NS / 1000000LL);
    con_ws_push(w, &b, false);
}

void con_feed_send(struct con_ws *w)
{
    struct con_server *srv = w->srv;
    if (!w->feed || srv->feed == NULL)
        return;
    refresh(srv);
    const struct con_feed *f = srv->feed;
    /* A client still taking earlier messages gets the feed at a later timer (the newest then):
     * it is held back, not queued behind them. */
    if (f->seq == 0 || f->seq == w->feed_seq || w->qn >= CON_LIVE_SKIP || f->msg.oom)
        return;
    struct strbuf b;
    con_ws_msg_new(&b);
    sb_add(&b, f->msg.p, f->msg.len);
    w->feed_seq = f->seq;
    con_ws_push(w, &b, false);
}

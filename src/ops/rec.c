/* The recorder: the profile's schedule applied on the simulation thread, lock-free single-
 * producer/single-consumer rings in a memory-mapped journal, and a writer thread that owns the
 * SQLite connection (rec_store.c). */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "kernel/sim.h"
#include "ops/rec.h"
#include "ops/rec_journal.h"
#include "ops/rec_profile.h"
#include "ops/rec_store.h"
#include "tmtc/tms.h"

#define REC_EVENTS       256
#define REC_PASS_NS      100000000LL    /* a transaction per 100 ms of wall time at most */
#define REC_FLUSH_SIM_NS 600000000000LL /* partial blocks written every 10 min simulated, */
#define REC_FLUSH_WALL   30000000000LL  /* or 30 s of wall time, */
#define REC_WAIT_NS      200000L        /* a full ring is polled every 0.2 ms */
#define REC_PACE_NS      50000000LL     /* the writer's passes: one per 50 ms at most, */
#define REC_POLL_NS      10000000L      /* the rings' fill looked at every 10 ms meanwhile */
#define REC_CHUNK        8              /* exact_run()'s items per quick test */

/* A slot is head & (REC_SAMPLES - 1): no division per sample. */
_Static_assert((REC_SAMPLES & (REC_SAMPLES - 1)) == 0, "REC_SAMPLES is a power of two");

/* One recorded entry on the simulation thread: 32 bytes, its pool entry by pointer, so that a
 * bucket's check is a walk over a packed array. */
struct rec_item {
    const struct pool_entry *e;
    double last, deadband; /* the value last recorded; REC_CHANGE's deadband */
    double cmp;            /* last when valid and finite, else NaN (put) */
    int32_t param;         /* its id in the recording */
    int32_t chunk;         /* deadband-0 items: its chunk of exact_run() (else -1) */
    bool last_valid;
};

/* The entries checked on the same ticks (multiples of period), by rule: items[first ..
 * first + n_model) are recorded when written this tick, the n_exact after them when they
 * changed at all (deadband 0), the n_change after those when they changed beyond their deadband,
 * the n_every after those at every check. */
struct rec_bucket {
    int64_t period, next;
    uint32_t gen; /* the pool's invalid_gen at its last check (exact_run) */
    int32_t first, n_model, n_exact, n_change, n_every;
};

struct writer {
    struct rec_store st;
    uint64_t ev_after, s_cons;
    int64_t flushed_sim, flushed_wall, last_t;
};

struct rec {
    struct sim *sim;
    char path[1024];
    int32_t nids;
    char (*names)[POOL_NAME_MAX];
    char (*units)[POOL_UNIT_MAX];
    char (*rules)[48];
    char meta[7][1200];

    struct rec_item *items;
    int32_t *nan_items;                 /* per chunk of exact_run(): its items whose cmp is NaN */
    const struct pool_entry *pool_base; /* the pool the items point into */
    struct rec_bucket buckets[16];
    int nbuckets;
    int64_t last_tick;

    struct rec_journal j;
    /* Simulation thread only. */
    uint64_t tm_after, tm_count;
    uint64_t s_limit, p_limit; /* wait_room's view of the rings' free space */
    bool framed;               /* ccsds profile: the units are TM frames behind their marker */
    _Alignas(64) _Atomic uint64_t waits, wait_ns; /* ticks that waited for the writer */
    /* Writer only, read by status. */
    _Alignas(64) _Atomic uint64_t written_samples, written_packets, written_events, rows;
    _Alignas(64) atomic_bool stop;
    atomic_bool failed;
    pthread_mutex_t mu; /* with cv: rec_stop wakes the writer from its sleep between passes */
    pthread_cond_t cv;
    pthread_t th;
    struct writer w; /* the writer thread's own */
};

static int64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

/* Waits until a ring whose producer is at HEAD has room for n more (the writer makes room at its
 * next flush). What the tick has put so far is published first, so that the writer sees it. */
static void wait_room(struct rec *r, uint64_t head, _Atomic uint64_t *pub, _Atomic uint64_t *dur,
                      uint64_t cap, uint64_t n, uint64_t *limit)
{
    /* LIMIT is the durable position last seen plus cap: slots below it were free then and still
     * are, so most ticks need not read the line the writer stores to. */
    if (head + n <= *limit)
        return;
    *limit = atomic_load_explicit(dur, memory_order_acquire) + cap;
    if (head + n <= *limit)
        return;
    atomic_store_explicit(pub, head, memory_order_release);
    int64_t t0 = mono_ns();
    while (head + n - atomic_load_explicit(dur, memory_order_acquire) > cap) {
        if (atomic_load(&r->failed))
            return;
        struct timespec ts = {0, REC_WAIT_NS};
        nanosleep(&ts, NULL);
    }
    *limit = atomic_load_explicit(dur, memory_order_acquire) + cap;
    atomic_fetch_add(&r->waits, 1);
    atomic_fetch_add(&r->wait_ns, (uint64_t)(mono_ns() - t0));
}

/* One TM unit into the packet ring, as the TCP TM port sends it: a packet as it is; in the ccsds
 * profile a frame behind its sync marker, randomised when the profile says (lk_link_wrap, the
 * function the port itself uses), so that replay serves the stream the ground received. */
static void push_packet(void *ctx, const uint8_t *p, size_t n)
{
    struct rec *r = ctx;
    struct rec_jhdr *h = r->j.hdr;
    uint64_t head = atomic_load_explicit(&h->p_head, memory_order_relaxed);
    wait_room(r, head, &h->p_head, &h->p_dur, h->p_cap, 1, &r->p_limit);
    if (atomic_load_explicit(&r->failed, memory_order_relaxed))
        return;
    struct rec_jpacket *slot = &r->j.packets[head % h->p_cap];
    slot->t_ns = r->sim->core->t_ns;
    slot->seq = ++r->tm_count;
    if (r->framed && n <= LK_TMF_MAX) {
        slot->len = (uint32_t)lk_link_wrap(&r->sim->core->tms->link.prof, p, n, slot->data);
    } else {
        slot->len = (uint32_t)(n < REC_UNIT_MAX ? n : REC_UNIT_MAX);
        memcpy(slot->data, p, slot->len);
    }
    atomic_store_explicit(&h->p_head, head + 1, memory_order_release);
}

/* Records item IT's entry at the tick's time into ring slot HEAD. */
static inline void put(struct rec *r, struct rec_item *it, int64_t t, uint64_t head)
{
    const struct pool_entry *e = it->e;
    struct rec_jsample *sl = &r->j.samples[head & (REC_SAMPLES - 1)];
    sl->t_ns = t;
    sl->param = it->param;
    sl->valid = e->valid;
    sl->eng = e->eng;
    it->last_valid = e->valid;
    it->last = e->eng;
    /* For the deadband-0 check (x == cmp): an infinity is then recorded at every check as
     * fabs(inf - inf) > 0 would have it; NaN after an invalid sample makes the quick test of
     * exact_run() look at the entry again at every check, until it is valid again. */
    const double cmp = e->valid && isfinite(e->eng) ? e->eng : NAN;
    if (it->chunk >= 0)
        r->nan_items[it->chunk] += (int32_t)isnan(cmp) - (int32_t)isnan(it->cmp);
    it->cmp = cmp;
}

/* The exact check (deadband 0) of the N items at IT, as the deadband check of sample_bucket with
 * deadband 0, where |x - last| <= 0 is x == last for finite values and a NaN or infinity compares
 * unequal to cmp. Items that changed since they were last recorded are put from HEAD on. An
 * unchanged valid item whose value differs from cmp in its bits (0 and -0) takes them, so that
 * exact_run's quick test passes it over at the next check: x == cmp is the same test after. */
static uint64_t exact_items(struct rec *r, struct rec_item *it, int32_t n, int64_t t, uint64_t head)
{
    for (int32_t i = 0; i < n; i++, it++) {
        const struct pool_entry *e = it->e;
        const bool v = e->valid;
        const bool ch = (v != it->last_valid) | (v & !(e->eng == it->cmp));
        if (ch)
            put(r, it, t, head++);
        else if (v)
            it->cmp = e->eng;
    }
    return head;
}

static inline uint64_t bits(const double *x)
{
    uint64_t u;
    memcpy(&u, x, sizeof(u));
    return u;
}

/* The exact check of a bucket's N deadband-0 items, REC_CHUNK at a time (the last chunk may be
 * shorter). Nearly all of them are unchanged at nearly every check (the default profile's 60
 * entries checked at every tick changed 110 times in 3.6 million ticks), so a chunk is first
 * looked at with a test of a few instructions an item and no branch: has each item's value the
 * same bits as its cmp? Only a chunk where that fails, or which holds an item whose cmp is NaN
 * (last recorded invalid or not finite), goes through exact_items. Nothing is missed: an item
 * that changed is either valid with a value unequal to a cmp that is not NaN, and so different in
 * its bits, or was valid and is invalid now, which only pool_invalidate or a restore can do:
 * both count in the pool's invalid_gen, and the first check of a bucket after it moved is the
 * full one (QUICK false). */
static uint64_t exact_run(struct rec *r, struct rec_item *it, int32_t n, int64_t t, uint64_t head,
                          bool quick)
{
    for (int32_t i = 0; i < n; i += REC_CHUNK) {
        const struct rec_item *c = &it[i];
        const int32_t m = n - i < REC_CHUNK ? n - i : REC_CHUNK;
        uint64_t differ = 0;
        for (int32_t k = 0; k < m; k++)
            differ |= bits(&c[k].e->eng) ^ bits(&c[k].cmp);
        if ((differ != 0) | (r->nan_items[c->chunk] != 0) | !quick)
            head = exact_items(r, &it[i], m, t, head);
    }
    return head;
}

/* Copies the entries of bucket BK that are due (ALL: every one) at the current tick. The loops
 * are one per rule and branch only on a sample to take: most checks find nothing to record. */
static uint64_t sample_bucket(struct rec *r, const struct sim_core *c, struct rec_bucket *bk,
                              uint64_t head, bool all)
{
    const int64_t t = c->t_ns;
    struct rec_item *it = &r->items[bk->first];
    struct rec_jhdr *h = r->j.hdr;
    const int32_t n = bk->n_model + bk->n_exact + bk->n_change + bk->n_every;
    wait_room(r, head, &h->s_head, &h->s_dur, REC_SAMPLES, (uint64_t)n, &r->s_limit);
    if (all) {
        for (int32_t i = 0; i < n; i++)
            put(r, &it[i], t, head++);
        return head;
    }
    for (int32_t i = 0; i < bk->n_model; i++, it++)
        if (it->e->t_ns == t)
            put(r, it, t, head++);
    head = exact_run(r, it, bk->n_exact, t, head, bk->gen == c->pool.invalid_gen);
    bk->gen = c->pool.invalid_gen;
    it += bk->n_exact;
    for (int32_t i = 0; i < bk->n_change; i++, it++) {
        /* A change of validity, or of a valid value beyond the deadband (fabs(NaN) <= d is
         * false: a NaN is always recorded), computed without branches: the one branch is on the
         * outcome, which is nearly always "unchanged". */
        const struct pool_entry *e = it->e;
        const bool v = e->valid;
        const bool ch = (v != it->last_valid) | (v & !(fabs(e->eng - it->last) <= it->deadband));
        if (ch)
            put(r, it, t, head++);
    }
    for (int32_t i = 0; i < bk->n_every; i++, it++)
        put(r, it, t, head++);
    return head;
}

/* Points the items into C's pool (a recorder outlives no core, but costs nothing to make sure). */
static void rebase(struct rec *r, const struct sim_core *c)
{
    for (int32_t i = 0; i < r->nids; i++)
        r->items[i].e = c->pool.e + (r->items[i].e - r->pool_base);
    r->pool_base = c->pool.e;
    /* Another pool: its validity is not the one the items' last samples saw. */
    for (int b = 0; b < r->nbuckets; b++)
        r->buckets[b].gen = ~c->pool.invalid_gen;
}

/* The first tick after C's current one on which work of PERIOD ticks is due: on the core's own
 * schedule, shifted by its phase (kernel/sim.h, sim_core_due), so that a bucket of a model's
 * period checks on the ticks that model writes, whatever fleet member it records. */
static int64_t next_due(const struct sim_core *c, int64_t period)
{
    return ((c->tick + c->phase) / period + 1) * period - c->phase;
}

/* Every entry at the current time (the start, and after simulation time went back), and the
 * schedule from the next tick on. */
static void sample_all(struct rec *r, const struct sim_core *c)
{
    struct rec_jhdr *h = r->j.hdr;
    uint64_t head = atomic_load_explicit(&h->s_head, memory_order_relaxed);
    for (int b = 0; b < r->nbuckets; b++) {
        struct rec_bucket *bk = &r->buckets[b];
        head = sample_bucket(r, c, bk, head, true);
        bk->next = next_due(c, bk->period);
    }
    atomic_store_explicit(&h->s_head, head, memory_order_release);
    r->last_tick = c->tick;
}

void rec_tick(struct rec *r, const struct sim_core *c)
{
    if (atomic_load_explicit(&r->failed, memory_order_relaxed))
        return;
    if (c->pool.e != r->pool_base)
        rebase(r, c);
    if (c->tick <= r->last_tick) {
        /* Simulation time went back (restore): the recording starts again from here. */
        sample_all(r, c);
    } else {
        r->last_tick = c->tick;
        struct rec_jhdr *h = r->j.hdr;
        const uint64_t head0 = atomic_load_explicit(&h->s_head, memory_order_relaxed);
        uint64_t head = head0;
        for (int b = 0; b < r->nbuckets; b++) {
            struct rec_bucket *bk = &r->buckets[b];
            if (c->tick < bk->next)
                continue;
            /* The next due tick; no division on the usual step of one tick. */
            bk->next = c->tick == bk->next ? bk->next + bk->period : next_due(c, bk->period);
            head = sample_bucket(r, c, bk, head, false);
        }
        if (head != head0)
            atomic_store_explicit(&h->s_head, head, memory_order_release);
    }
    uint64_t lost = 0;
    if (c->tms != NULL && r->framed && c->tms->next_fseq != r->tm_after)
        r->tm_after = tms_read_frames(c->tms, r->tm_after, &lost, push_packet, r);
    else if (c->tms != NULL && !r->framed && c->tms->next_seq != r->tm_after)
        r->tm_after = tms_read(c->tms, r->tm_after, &lost, push_packet, r);
}

/* The log's tap: every event into the journal as it is logged, so that a kill loses none of
 * those the writer has not committed yet. */
static void ev_tap(void *ctx, const struct ev_entry *e)
{
    struct rec *r = ctx;
    rec_journal_event(&r->j, e);
}

/* ---- the writer thread ---- */

static int w_events(struct rec *r, struct writer *w)
{
    struct ev_entry ev[REC_EVENTS];
    int ne;
    while ((ne = evlog_since(&r->sim->log, w->ev_after, ev, REC_EVENTS)) > 0) {
        for (int i = 0; i < ne; i++) {
            if (rec_store_event(&w->st, ev[i].seq, ev[i].sim_ns, ev[i].wall_ns,
                                ev_severity_name(ev[i].sev), ev[i].source, ev[i].user,
                                ev[i].text) != 0)
                return -1;
            w->ev_after = ev[i].seq;
        }
        atomic_fetch_add(&r->written_events, (uint64_t)ne);
    }
    return 0;
}

/* One transaction: the samples and packets in the rings now (up to REC_PASS_NS of work), new
 * events, and, when due, the partial blocks, after which the samples' ring space is free. */
static int w_pass(struct rec *r, struct writer *w, bool last)
{
    struct rec_jhdr *h = r->j.hdr;
    int64_t t0 = mono_ns();
    if (rec_store_begin(&w->st) != 0)
        return -1;
    uint64_t head = atomic_load_explicit(&h->s_head, memory_order_acquire);
    uint64_t n = 0;
    while (w->s_cons != head) {
        const struct rec_jsample *sl = &r->j.samples[w->s_cons % h->s_cap];
        if (rec_store_sample(&w->st, sl->param, sl->t_ns, sl->valid != 0, sl->eng) != 0)
            return -1;
        w->last_t = sl->t_ns;
        w->s_cons++;
        if (++n % 4096 == 0) {
            if (mono_ns() - t0 > REC_PASS_NS)
                break;
            head = atomic_load_explicit(&h->s_head, memory_order_acquire);
        }
    }
    atomic_fetch_add(&r->written_samples, n);
    uint64_t pt = atomic_load_explicit(&h->p_dur, memory_order_relaxed);
    uint64_t ph = atomic_load_explicit(&h->p_head, memory_order_acquire);
    for (; pt != ph; pt++) {
        const struct rec_jpacket *p = &r->j.packets[pt % h->p_cap];
        if (rec_store_packet(&w->st, p->seq, p->t_ns, p->data, p->len) != 0)
            return -1;
        atomic_fetch_add(&r->written_packets, 1);
    }
    if (w_events(r, w) != 0)
        return -1;
    int64_t now = mono_ns();
    bool flush = last || w->last_t - w->flushed_sim >= REC_FLUSH_SIM_NS ||
                 now - w->flushed_wall >= REC_FLUSH_WALL ||
                 w->s_cons - atomic_load_explicit(&h->s_dur, memory_order_relaxed) >= h->s_cap / 2;
    if (flush && rec_store_flush(&w->st) != 0)
        return -1;
    if (rec_store_commit(&w->st) != 0)
        return -1;
    atomic_store(&r->rows, w->st.rows);
    /* What is committed is what the rings no longer need to keep. */
    atomic_store_explicit(&h->p_dur, pt, memory_order_release);
    if (flush) {
        w->flushed_sim = w->last_t;
        w->flushed_wall = now;
        atomic_store_explicit(&h->s_dur, w->s_cons, memory_order_release);
    }
    return 0;
}

static bool rings_empty(struct rec *r, const struct writer *w)
{
    struct rec_jhdr *h = r->j.hdr;
    return atomic_load(&h->s_head) == w->s_cons &&
           atomic_load(&h->p_head) == atomic_load(&h->p_dur);
}

/* Sleeps NS, or until rec_stop: a stop does not wait out the sleep. */
static void w_sleep(struct rec *r, long ns)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    ts.tv_nsec += ns;
    ts.tv_sec += ts.tv_nsec / 1000000000L;
    ts.tv_nsec %= 1000000000L;
    pthread_mutex_lock(&r->mu);
    while (!atomic_load(&r->stop) && pthread_cond_timedwait(&r->cv, &r->mu, &ts) == 0)
        ;
    pthread_mutex_unlock(&r->mu);
}

/* Waits until REC_PACE_NS after the start T0 of the last pass, or less when a ring fills up (a
 * quarter of the samples or half the packets not yet taken) or the recording stops. Each commit
 * rewrites every page its rows touched, among them most pages of the index on (param, t1), so
 * that at maximum speed a pass per 50 ms, not per 15, halves what the writer writes. */
static void w_pace(struct rec *r, const struct writer *w, int64_t t0)
{
    struct rec_jhdr *h = r->j.hdr;
    for (;;) {
        int64_t left = t0 + REC_PACE_NS - mono_ns();
        uint64_t s_new = atomic_load_explicit(&h->s_head, memory_order_acquire) - w->s_cons;
        uint64_t p_new = atomic_load_explicit(&h->p_head, memory_order_acquire) -
                         atomic_load_explicit(&h->p_dur, memory_order_relaxed);
        if (left <= 0 || s_new >= REC_SAMPLES / 4 || p_new >= h->p_cap / 2 || atomic_load(&r->stop))
            return;
        w_sleep(r, left < REC_POLL_NS ? (long)left : REC_POLL_NS);
    }
}

static void *writer_main(void *arg)
{
    struct rec *r = arg;
    struct writer *w = &r->w;
    bool ok = true;
    while (ok) {
        /* After stop the simulation thread adds nothing more: drain, flush, done. */
        bool last = atomic_load(&r->stop);
        int64_t t0 = mono_ns();
        ok = w_pass(r, w, last) == 0;
        if (last && rings_empty(r, w))
            break;
        if (!last)
            w_pace(r, w, t0);
    }
    if (!ok) {
        atomic_store(&r->failed, true);
        evlog_add(&r->sim->log, 0, EV_ERROR, "rec", NULL, "recording to %s failed: %s", r->path,
                  rec_store_error(&w->st));
    }
    rec_store_close(&w->st);
    /* Everything is in the database: the journal has done its job. */
    if (ok)
        rec_journal_remove(&r->j);
    return NULL;
}

/* Creates the database with the recording's meta and params (before the writer starts). */
static int create_store(struct rec *r, char *err, size_t errlen)
{
    const char *meta[2 * 7 + 1] = {"spacecraft", r->meta[0], "scenario", r->meta[1], "epoch_utc",
                                   r->meta[2],   "format",   r->meta[3], "profile",  r->meta[4],
                                   "tm_unit",    r->meta[5], "link",     r->meta[6], NULL};
    struct rec_param_info *pi = calloc((size_t)r->nids + 1, sizeof(*pi));
    if (pi == NULL) {
        snprintf(err, errlen, "record: out of memory");
        return -1;
    }
    for (int32_t i = 0; i < r->nids; i++)
        pi[i] = (struct rec_param_info){r->names[i], r->units[i], r->rules[i]};
    char why[400];
    int rc = rec_store_create(&r->w.st, r->path, meta, pi, r->nids, why, sizeof(why));
    free(pi);
    if (rc != 0) {
        snprintf(err, errlen, "record: %s", why);
        rec_store_close(&r->w.st);
        unlink(r->path);
    }
    return rc;
}

/* ---- control ---- */

static void rec_free(struct rec *r)
{
    if (r == NULL)
        return;
    rec_journal_close(&r->j);
    pthread_cond_destroy(&r->cv);
    pthread_mutex_destroy(&r->mu);
    free(r->names);
    free(r->units);
    free(r->rules);
    free(r->items);
    free(r->nan_items);
    free(r);
}

/* Groups the items by check period, so that a tick looks only at the entries due, and within a
 * period by rule, so that each rule's check is a loop of its own. */
static int build_schedule(struct rec *r, const struct sim_core *c, const struct rec_entry_rule *er,
                          char *err, size_t errlen)
{
    /* REC_OFF stands for "change with deadband 0" here (no entry is recorded with it). */
    static const enum rec_kind order[4] = {REC_MODEL, REC_OFF, REC_CHANGE, REC_EVERY};
    int32_t k = 0, nchunks = 0;
    r->nbuckets = 0;
    r->pool_base = c->pool.e;
    for (int32_t i = 0; i < r->nids; i++) {
        bool seen = false;
        for (int b = 0; b < r->nbuckets && !seen; b++)
            seen = r->buckets[b].period == er[i].check_ticks;
        if (seen)
            continue;
        if (r->nbuckets == (int)(sizeof(r->buckets) / sizeof(r->buckets[0]))) {
            snprintf(err, errlen, "record: the profile has more than %d different periods",
                     r->nbuckets);
            return -1;
        }
        struct rec_bucket *bk = &r->buckets[r->nbuckets++];
        bk->period = er[i].check_ticks;
        bk->gen = ~c->pool.invalid_gen; /* the first check is the full one */
        bk->first = k;
        int32_t *count[4] = {&bk->n_model, &bk->n_exact, &bk->n_change, &bk->n_every};
        for (int o = 0; o < 4; o++) {
            int32_t k0 = k;
            for (int32_t j = i; j < r->nids; j++) {
                bool exact = er[j].kind == REC_CHANGE && er[j].deadband == 0;
                enum rec_kind kind = exact ? REC_OFF : er[j].kind;
                if (er[j].check_ticks != bk->period || kind != order[o])
                    continue;
                r->items[k] = (struct rec_item){.e = &c->pool.e[er[j].id],
                                                .param = j,
                                                .deadband = er[j].deadband,
                                                .chunk = order[o] == REC_OFF ? nchunks : -1};
                k++;
                /* The next REC_CHUNK deadband-0 items of this bucket are exact_run()'s next. */
                if (order[o] == REC_OFF && (k - k0) % REC_CHUNK == 0)
                    nchunks++;
            }
            if (order[o] == REC_OFF && (k - k0) % REC_CHUNK != 0)
                nchunks++;
            *count[o] = k - k0;
        }
    }
    return 0;
}

struct rec *rec_start(struct sim *s, const char *path, const struct rec_profile *profile, char *err,
                      size_t errlen)
{
    const struct sim_core *c = s->core;
    if (access(path, F_OK) == 0) {
        snprintf(err, errlen, "record: %s exists already: record into a new file", path);
        return NULL;
    }
    struct rec *r = aligned_alloc(64, (sizeof(struct rec) + 63) / 64 * 64);
    struct rec_entry_rule *er = calloc(POOL_CAPACITY, sizeof(*er));
    if (r != NULL) {
        memset(r, 0, sizeof(*r));
        r->j.fd = -1;
    }
    r = r != NULL && er != NULL ? r : (free(r), NULL);
    int32_t n = r != NULL ? rec_profile_resolve(profile, c, er, err, errlen) : -1;
    if (r == NULL || n < 0) {
        if (r == NULL)
            snprintf(err, errlen, "record: out of memory");
        free(er);
        free(r);
        return NULL;
    }
    r->nids = n;
    pthread_condattr_t ca;
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_mutex_init(&r->mu, NULL);
    pthread_cond_init(&r->cv, &ca);
    pthread_condattr_destroy(&ca);
    size_t cap = (size_t)n + 1;
    if ((r->names = calloc(cap, sizeof(*r->names))) == NULL ||
        (r->units = calloc(cap, sizeof(*r->units))) == NULL ||
        (r->rules = calloc(cap, sizeof(*r->rules))) == NULL ||
        (r->items = calloc(cap, sizeof(*r->items))) == NULL ||
        (r->nan_items = calloc(cap, sizeof(*r->nan_items))) == NULL) {
        snprintf(err, errlen, "record: out of memory");
        goto fail;
    }
    for (int32_t i = 0; i < n; i++) {
        snprintf(r->names[i], POOL_NAME_MAX, "%s", c->pool.e[er[i].id].name);
        snprintf(r->units[i], POOL_UNIT_MAX, "%s", c->pool.e[er[i].id].unit);
        snprintf(r->rules[i], sizeof(r->rules[i]), "%s", er[i].rule_text);
    }
    if (build_schedule(r, c, er, err, errlen) != 0)
        goto fail;
    r->sim = s;
    snprintf(r->path, sizeof(r->path), "%s", path);
    snprintf(r->meta[0], sizeof(r->meta[0]), "%s", c->cfg.sc != NULL ? c->cfg.sc->name : "");
    snprintf(r->meta[1], sizeof(r->meta[1]), "%s", c->cfg.scen != NULL ? c->cfg.scen->name : "");
    simtime_format_utc(&c->epoch, 0, r->meta[2], sizeof(r->meta[2]));
    snprintf(r->meta[3], sizeof(r->meta[3]), "%s", REC_FORMAT);
    snprintf(r->meta[4], sizeof(r->meta[4]), "%s%s%s", profile->name,
             profile->path[0] != '\0' ? " " : "", profile->path);
    /* What the TCP TM port sends, one unit per row of tm (docs/operations.md, "Replay"), and
     * the link profile that made them. */
    const struct lk_profile *lp = c->tms != NULL ? &c->tms->link.prof : NULL;
    r->framed = lp != NULL && lp->kind == LK_PROFILE_CCSDS;
    snprintf(r->meta[5], sizeof(r->meta[5]), "%s",
             r->framed ? "ccsds-tm-frame-asm" : "ccsds-space-packet");
    if (r->framed)
        snprintf(r->meta[6], sizeof(r->meta[6]),
                 "ccsds scid %u frame_length %u ocf %s fecf %s randomise %s reed_solomon %u "
                 "file %s",
                 (unsigned)lp->scid, (unsigned)lp->tm_frame_len, lp->tm_ocf ? "true" : "false",
                 lp->tm_fecf ? "true" : "false", lp->tm_randomise ? "true" : "false",
                 (unsigned)lp->tm_rs_depth, lp->path);
    else
        snprintf(r->meta[6], sizeof(r->meta[6]), "packet%s%s",
                 lp != NULL && lp->path[0] != '\0' ? " " : "", lp != NULL ? lp->path : "");
    /* The TM units from now on, not those already in the link's ring. */
    if (c->tms != NULL)
        r->tm_after = r->framed ? c->tms->next_fseq : c->tms->next_seq;
    if (rec_journal_create(&r->j, path, n, err, errlen) != 0)
        goto fail;
    if (create_store(r, err, errlen) != 0) {
        rec_journal_remove(&r->j);
        goto fail;
    }
    r->w.flushed_wall = mono_ns();
    /* Events from now on (the "recording started" line is logged after this returns) belong in
     * the file, and go to the journal as they happen. */
    r->w.ev_after = evlog_set_tap(&s->log, ev_tap, r);
    sample_all(r, c);
    if (pthread_create(&r->th, NULL, writer_main, r) != 0) {
        evlog_set_tap(&s->log, NULL, NULL);
        snprintf(err, errlen, "record: cannot start the writer thread");
        rec_store_close(&r->w.st);
        unlink(path);
        rec_journal_remove(&r->j);
        goto fail;
    }
    free(er);
    return r;
fail:
    free(er);
    rec_free(r);
    return NULL;
}

void rec_stop(struct rec *r)
{
    if (r == NULL)
        return;
    /* Before the writer's last pass, which takes the remaining events from the log and then
     * removes the journal. */
    evlog_set_tap(&r->sim->log, NULL, NULL);
    pthread_mutex_lock(&r->mu);
    atomic_store(&r->stop, true);
    pthread_cond_signal(&r->cv);
    pthread_mutex_unlock(&r->mu);
    pthread_join(r->th, NULL);
    rec_free(r);
}

void rec_describe(const struct rec *r, char *buf, size_t len)
{
    snprintf(buf, len,
             "recording %s profile %s entries %d samples %llu rows %llu tm %llu events %llu "
             "writer_waits %llu (%.1f ms)%s",
             r->path, r->meta[4], r->nids, (unsigned long long)atomic_load(&r->written_samples),
             (unsigned long long)atomic_load(&r->rows),
             (unsigned long long)atomic_load(&r->written_packets),
             (unsigned long long)atomic_load(&r->written_events),
             (unsigned long long)atomic_load(&r->waits), (double)atomic_load(&r->wait_ns) * 1e-6,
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

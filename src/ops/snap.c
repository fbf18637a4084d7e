/* Snapshot files: a fixed header (magic, version, spacecraft, scenario, layout fingerprint,
 * payload length, checksum) and the state sections as bytes. A restore decodes the payload into a
 * staging copy, checks every field of it against the running simulation, and only then copies it
 * over the live state. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kernel/sim.h"
#include "ops/anom.h"
#include "ops/snap.h"
#include "tmtc/tms.h"
#include "util/fconf.h"

#define SNAP_MAGIC "ARTSSNAP"

struct snap_header {
    char magic[8];
    uint32_t version;
    uint32_t header_bytes;
    char spacecraft[64];
    char scenario[64];
    uint64_t layout;
    uint64_t payload_bytes;
    uint64_t checksum; /* FNV-1a 64 of the header (this field zero) and the payload */
    int64_t t_ns;
};

/* FNV-1a, 64 bits: the standard offset basis and prime. */
#define FNV0     14695981039346656037ULL
#define FNVPRIME 1099511628211ULL

static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= FNVPRIME;
    }
    return h;
}

uint64_t snap_layout(const struct sim *s)
{
    const struct sim_core *c = s->core;
    uint64_t h = FNV0;
    size_t sizes[] = {sizeof(struct pool_entry), sizeof(struct tm_state), sizeof(struct tc_state),
                      sizeof(struct tc_cmd),     sizeof(struct anom_set), c->state_bytes,
                      (size_t)c->nmodels,        c->tms != NULL ? 1u : 0u};
    h = fnv(h, sizes, sizeof(sizes));
    for (int i = 0; i < c->nmodels; i++) {
        h = fnv(h, c->models[i].def->name, strlen(c->models[i].def->name) + 1);
        h = fnv(h, &c->models[i].def->state_size, sizeof(size_t));
    }
    h = fnv(h, &c->pool.count, sizeof(c->pool.count));
    for (pool_id i = 0; i < c->pool.count; i++)
        h = fnv(h, c->pool.e[i].name, strlen(c->pool.e[i].name) + 1);
    return h;
}

/* Where each part of the state lives: the running core, or a staging copy of a file's payload. */
struct view {
    int64_t *tick, *t_ns;
    uint64_t *runs; /* nmodels, strided by stride_runs bytes */
    size_t stride_runs;
    unsigned char *arena;
    struct pool_entry *pool;
    struct tm_state *tm;
    struct tc_state *tc;
    int *nqueue;
    struct tc_cmd *queue;
    char (*queue_user)[16];
    struct anom_set *anom;
};

struct stage {
    int64_t tick, t_ns;
    uint64_t runs[SIM_MAX_MODELS];
    struct tm_state tm;
    struct tc_state tc;
    int nqueue;
    struct tc_cmd queue[TMS_QUEUE];
    char queue_user[TMS_QUEUE][16];
    struct anom_set anom;
    unsigned char *arena;
    struct pool_entry *pool;
};

static void view_live(struct sim *s, struct anom_set *anom, struct view *v)
{
    struct sim_core *c = s->core;
    *v = (struct view){&c->tick,
                       &c->t_ns,
                       &c->models[0].runs,
                       sizeof(c->models[0]),
                       c->state_arena,
                       c->pool.e,
                       NULL,
                       NULL,
                       NULL,
                       NULL,
                       NULL,
                       anom};
    if (c->tms != NULL) {
        struct tms *t = c->tms;
        v->tm = &t->tm, v->tc = &t->tc, v->nqueue = &t->nqueue;
        v->queue = t->queue, v->queue_user = t->queue_user;
    }
}

static void view_stage(struct stage *st, bool tms, struct view *v)
{
    *v = (struct view){&st->tick, &st->t_ns, st->runs, sizeof(st->runs[0]),
                       st->arena, st->pool,  NULL,     NULL,
                       NULL,      NULL,      NULL,     &st->anom};
    if (tms) {
        v->tm = &st->tm, v->tc = &st->tc, v->nqueue = &st->nqueue;
        v->queue = st->queue, v->queue_user = st->queue_user;
    }
}

/* The payload's sections, in file order; the same table serves writing, reading and applying. */
struct section {
    void *p;
    size_t n;
};

static int sections(const struct sim_core *c, const struct view *v, struct section *sec)
{
    int n = 0;
    sec[n++] = (struct section){v->tick, sizeof(int64_t)};
    sec[n++] = (struct section){v->t_ns, sizeof(int64_t)};
    for (int i = 0; i < c->nmodels; i++)
        sec[n++] = (struct section){(unsigned char *)v->runs + (size_t)i * v->stride_runs,
                                    sizeof(uint64_t)};
    sec[n++] = (struct section){v->arena, c->state_bytes};
    sec[n++] = (struct section){v->pool, sizeof(struct pool_entry) * (size_t)c->pool.count};
    if (c->tms != NULL) {
        /* The outgoing packet ring and its sequence belong to the link's readers, not to the
         * spacecraft: they are not restored, so a connected ground station sees a continuous
         * stream. */
        sec[n++] = (struct section){v->tm, sizeof(struct tm_state)};
        sec[n++] = (struct section){v->tc, sizeof(struct tc_state)};
        sec[n++] = (struct section){v->nqueue, sizeof(int)};
        sec[n++] = (struct section){v->queue, sizeof(struct tc_cmd) * TMS_QUEUE};
        sec[n++] = (struct section){v->queue_user, sizeof(char[16]) * TMS_QUEUE};
    }
    sec[n++] = (struct section){v->anom, sizeof(struct anom_set)};
    return n;
}

static size_t payload_size(const struct section *sec, int n)
{
    size_t payload = 0;
    for (int i = 0; i < n; i++)
        payload += sec[i].n;
    return payload;
}

static void header_for(struct sim *s, struct snap_header *h, size_t payload)
{
    const struct sim_core *c = s->core;
    memset(h, 0, sizeof(*h));
    memcpy(h->magic, SNAP_MAGIC, 8);
    h->version = SNAP_VERSION;
    h->header_bytes = (uint32_t)sizeof(*h);
    /* A core built without files (unit tests, benchmarks) has no names. */
    snprintf(h->spacecraft, sizeof(h->spacecraft), "%s", c->cfg.sc != NULL ? c->cfg.sc->name : "");
    snprintf(h->scenario, sizeof(h->scenario), "%s", c->cfg.scen != NULL ? c->cfg.scen->name : "");
    h->layout = snap_layout(s);
    h->payload_bytes = payload;
    h->t_ns = c->t_ns;
}

int snap_encode(struct sim *s, const struct anom_set *anom, unsigned char **buf, size_t *len,
                char *err, size_t errlen)
{
    struct view v;
    view_live(s, (struct anom_set *)anom, &v);
    struct section sec[SIM_MAX_MODELS + 16];
    int n = sections(s->core, &v, sec);
    size_t payload = payload_size(sec, n);
    struct snap_header h;
    header_for(s, &h, payload);
    unsigned char *b = malloc(sizeof(h) + payload);
    if (b == NULL) {
        snprintf(err, errlen, "save: out of memory");
        return -1;
    }
    size_t off = sizeof(h);
    for (int i = 0; i < n; i++) {
        if (sec[i].n > 0)
            memcpy(b + off, sec[i].p, sec[i].n);
        off += sec[i].n;
    }
    h.checksum = fnv(fnv(FNV0, &h, sizeof(h)), b + sizeof(h), payload);
    memcpy(b, &h, sizeof(h));
    *buf = b;
    *len = off;
    return 0;
}

/* A flag byte must be 0 or 1: anything else is not a C bool (and reading it as one is undefined
 * behaviour), so flags are checked as bytes before the staged copy is read as structs. */
static bool flag_ok(const bool *b)
{
    unsigned char u;
    memcpy(&u, b, 1);
    return u <= 1;
}

static bool str_ok(const char *p, size_t cap)
{
    return memchr(p, '\0', cap) != NULL;
}

#define FAIL(...)                                                                                  \
    do {                                                                                           \
        snprintf(why, whylen, __VA_ARGS__);                                                        \
        return -1;                                                                                 \
    } while (0)

static int check_pool(const struct pool *live, const struct pool_entry *e, int64_t t_ns, char *why,
                      size_t whylen)
{
    for (pool_id i = 0; i < live->count; i++) {
        const struct pool_entry *a = &e[i], *b = &live->e[i];
        if (memcmp(a->name, b->name, POOL_NAME_MAX) != 0 ||
            memcmp(a->unit, b->unit, POOL_UNIT_MAX) != 0 ||
            memcmp(a->owner, b->owner, POOL_OWNER_MAX) != 0)
            FAIL("pool entry %d is not %s [%s] of %s as in this simulation", i, b->name, b->unit,
                 b->owner);
        if (!flag_ok(&a->valid) || !flag_ok(&a->raw_valid) || !flag_ok(&a->forced))
            FAIL("pool entry %s: a flag is neither 0 nor 1", b->name);
        if (a->valid && !isfinite(a->eng))
            FAIL("pool entry %s: valid but not a finite value", b->name);
        if (a->forced && !isfinite(a->forced_eng))
            FAIL("pool entry %s: forced to a value that is not finite", b->name);
        if (a->t_ns < 0 || a->t_ns > t_ns)
            FAIL("pool entry %s: written at %lld ns, outside 0..%lld", b->name, (long long)a->t_ns,
                 (long long)t_ns);
    }
    return 0;
}

static int check_tm(const struct tm_state *tm, const struct tmdb *db, char *why, size_t whylen)
{
    if (tm->minor_id >= TM_MINOR_FRAMES)
        FAIL("TM: minor frame id %u out of 0..%d", tm->minor_id, TM_MINOR_FRAMES - 1);
    if (tm->mode > TM_MODE_DWELL)
        FAIL("TM: mode %u is neither normal nor dwell", tm->mode);
    if (tm->ndwell > TM_DWELL_MAX)
        FAIL("TM: %u dwell parameters, at most %d", tm->ndwell, TM_DWELL_MAX);
    for (int i = 0; i < tm->ndwell; i++)
        if (tm->dwell[i] >= db->nparams)
            FAIL("TM: dwell parameter %u out of 0..%d", tm->dwell[i], db->nparams - 1);
    for (int i = 0; i < TMDB_MAX_PARAMS; i++) {
        if (tm->level[i] > TM_LIM_HARD_HIGH)
            FAIL("TM: limit state %u of parameter %d is not a limit state", tm->level[i], i);
        if (!flag_ok(&tm->s[i].valid) || !flag_ok(&tm->s[i].fresh))
            FAIL("TM: a sample flag of parameter %d is neither 0 nor 1", i);
    }
    return 0;
}

static int check_tc(const struct stage *st, const struct tcdb *db, char *why, size_t whylen)
{
    const struct tc_state *tc = &st->tc;
    uint64_t sum = 0;
    for (int r = 0; r < TC_REJ_COUNT; r++)
        sum += tc->by_reason[r];
    if (sum != tc->rejected)
        FAIL("TC: %u rejected but %llu by reason", tc->rejected, (unsigned long long)sum);
    if (tc->last_reject >= TC_REJ_COUNT)
        FAIL("TC: last reject code %u out of 0..%d", tc->last_reject, TC_REJ_COUNT - 1);
    bool armed_known = tc->armed == 0;
    for (int k = 0; k < db->ncmds && !armed_known; k++)
        armed_known = db->c[k].opcode == tc->armed;
    if (!armed_known)
        FAIL("TC: armed opcode 0x%04x is not in the TC database", tc->armed);
    if (tc->arm_t_ns < 0 || tc->arm_t_ns > st->t_ns)
        FAIL("TC: arm time %lld ns outside 0..%lld", (long long)tc->arm_t_ns, (long long)st->t_ns);
    if (st->nqueue < 0 || st->nqueue > TMS_QUEUE)
        FAIL("TC: %d queued commands, at most %d", st->nqueue, TMS_QUEUE);
    for (int i = 0; i < st->nqueue; i++) {
        const struct tc_cmd *q = &st->queue[i];
        if (q->def < 0 || q->def >= db->ncmds)
            FAIL("TC: queued command %d: definition %d out of 0..%d", i, q->def, db->ncmds - 1);
        const struct tc_def *d = &db->c[q->def];
        if (!str_ok(q->mnemonic, sizeof(q->mnemonic)) || strcmp(q->mnemonic, d->mnemonic) != 0 ||
            !str_ok(q->target, sizeof(q->target)) || strcmp(q->target, d->target) != 0 ||
            !str_ok(q->handler, sizeof(q->handler)) || strcmp(q->handler, d->handler) != 0 ||
            q->opcode != d->opcode)
            FAIL("TC: queued command %d does not match %s in the TC database", i, d->mnemonic);
        if (!flag_ok(&q->critical) || !isfinite(q->value))
            FAIL("TC: queued command %d (%s): bad flag or value", i, d->mnemonic);
        if (!str_ok(st->queue_user[i], sizeof(st->queue_user[i])))
            FAIL("TC: queued command %d: its sender's name is not terminated", i);
    }
    return 0;
}

static int check_anom(const struct anom_set *a, const struct sim_core *c, int64_t t_ns, char *why,
                      size_t whylen)
{
    if (a->n < 0 || a->n > ANOM_MAX_ACTIVE)
        FAIL("anomalies: %d active, at most %d", a->n, ANOM_MAX_ACTIVE);
    for (int i = 0; i < a->n; i++) {
        const struct anom_active *x = &a->a[i];
        if (x->model < 0 || x->model >= c->nmodels)
            FAIL("anomaly %d: model %d out of 0..%d", i, x->model, c->nmodels - 1);
        const struct model_def *d = c->models[x->model].def;
        if (x->index < 0 || x->index >= d->nanomalies)
            FAIL("anomaly %d: %s has no anomaly %d", i, d->name, x->index);
        if (x->nargs < 0 || x->nargs > ANOM_MAX_PARAMS || x->nargs > d->anomalies[x->index].nparams)
            FAIL("anomaly %s.%s: %d parameters", d->name, d->anomalies[x->index].name, x->nargs);
        for (int k = 0; k < x->nargs; k++)
            if (!isfinite(x->args[k]))
                FAIL("anomaly %s.%s: parameter %d not finite", d->name, d->anomalies[x->index].name,
                     k);
        if (x->t_ns < 0 || x->t_ns > t_ns)
            FAIL("anomaly %s.%s: injected at %lld ns, outside 0..%lld", d->name,
                 d->anomalies[x->index].name, (long long)x->t_ns, (long long)t_ns);
    }
    return 0;
}

/* Every field of the staged payload, against the running core. */
static int check_stage(const struct stage *st, const struct sim_core *c, int64_t header_t,
                       char *why, size_t whylen)
{
    /* A hundred years of simulated time is far beyond any scenario and far below overflow. */
    const int64_t max_ticks = 100LL * 366 * 86400 * 100;
    if (st->tick < 0 || st->tick > max_ticks || st->t_ns != st->tick * MODEL_TICK_NS ||
        st->t_ns != header_t)
        FAIL("kernel: tick %lld and time %lld ns do not agree (or are out of range)",
             (long long)st->tick, (long long)st->t_ns);
    for (int i = 0; i < c->nmodels; i++)
        if (st->runs[i] > (uint64_t)st->tick + 1)
            FAIL("model %s: %lld runs in %lld ticks", c->models[i].def->name,
                 (long long)st->runs[i], (long long)st->tick);
    for (int i = 0; i < c->nmodels; i++) {
        const struct model_def *d = c->models[i].def;
        size_t at = (size_t)((unsigned char *)c->models[i].state - c->state_arena);
        char mwhy[200];
        if (d->state_ok != NULL &&
            d->state_ok(st->arena + at, c->models[i].params, mwhy, sizeof(mwhy)) != 0)
            FAIL("model %s: %s", d->name, mwhy);
        if (d->state_time_s != NULL) {
            double ts = d->state_time_s(st->arena + at), t = NS_TO_S(st->t_ns);
            if (!(fabs(ts - t) <= 1e-6))
                FAIL("model %s: its state is at t=%.9g s, the snapshot at t=%.9g s", d->name, ts,
                     t);
        }
    }
    if (check_pool(&c->pool, st->pool, st->t_ns, why, whylen) != 0)
        return -1;
    if (c->tms != NULL && (check_tm(&st->tm, c->tms->tmdb, why, whylen) != 0 ||
                           check_tc(st, c->tms->tcdb, why, whylen) != 0))
        return -1;
    return check_anom(&st->anom, c, st->t_ns, why, whylen);
}

static int apply_or_check(struct sim *s, struct anom_set *anom, const unsigned char *buf,
                          size_t len, const char *name, bool commit, char *err, size_t errlen);

int snap_apply(struct sim *s, struct anom_set *anom, const unsigned char *buf, size_t len,
               const char *name, char *err, size_t errlen)
{
    return apply_or_check(s, anom, buf, len, name, true, err, errlen);
}

int snap_check(struct sim *s, struct anom_set *anom, const unsigned char *buf, size_t len,
               const char *name, char *err, size_t errlen)
{
    return apply_or_check(s, anom, buf, len, name, false, err, errlen);
}

int snap_time(const unsigned char *buf, size_t len, int64_t *t_ns)
{
    struct snap_header h;
    if (len < sizeof(h) || memcmp(buf, SNAP_MAGIC, 8) != 0)
        return -1;
    memcpy(&h, buf, sizeof(h));
    *t_ns = h.t_ns;
    return 0;
}

static int apply_or_check(struct sim *s, struct anom_set *anom, const unsigned char *buf,
                          size_t len, const char *name, bool commit, char *err, size_t errlen)
{
    struct sim_core *c = s->core;
    struct stage *st = calloc(1, sizeof(*st));
    if (st != NULL) {
        st->arena = malloc(c->state_bytes > 0 ? c->state_bytes : 1);
        st->pool =
            malloc(sizeof(struct pool_entry) * (size_t)(c->pool.count > 0 ? c->pool.count : 1));
    }
    struct view live, staged;
    view_live(s, anom, &live);
    struct section lsec[SIM_MAX_MODELS + 16], ssec[SIM_MAX_MODELS + 16];
    int n = sections(c, &live, lsec);
    size_t payload = payload_size(lsec, n);
    struct snap_header h, want;
    header_for(s, &want, payload);
    char why[400];
    int rc = -1;
    if (st == NULL || st->arena == NULL || st->pool == NULL) {
        snprintf(err, errlen, "restore: out of memory");
    } else if (len < 8 || memcmp(buf, SNAP_MAGIC, 8) != 0) {
        snprintf(err, errlen, "restore: %s is not an ARTSS snapshot", name);
    } else if (len < sizeof(h)) {
        snprintf(err, errlen, "restore: %s is truncated: %zu bytes, shorter than the header (%zu)",
                 name, len, sizeof(h));
    } else if (memcpy(&h, buf, sizeof(h)), h.version != SNAP_VERSION) {
        snprintf(err, errlen, "restore: %s has snapshot format version %u; this build reads %u",
                 name, h.version, SNAP_VERSION);
    } else if (h.header_bytes != sizeof(h)) {
        snprintf(err, errlen, "restore: %s has a header of %u bytes; version %u has %zu", name,
                 h.header_bytes, SNAP_VERSION, sizeof(h));
    } else if (!str_ok(h.spacecraft, sizeof(h.spacecraft)) ||
               strcmp(h.spacecraft, want.spacecraft) != 0) {
        snprintf(err, errlen, "restore: %s is of spacecraft '%.63s', this simulation runs '%s'",
                 name, h.spacecraft, want.spacecraft);
    } else if (h.layout != want.layout) {
        snprintf(err, errlen,
                 "restore: %s was saved by a build or configuration with another state layout "
                 "(fingerprint %016llx, this one %016llx)",
                 name, (unsigned long long)h.layout, (unsigned long long)want.layout);
    } else if (h.payload_bytes != payload) {
        snprintf(err, errlen,
                 "restore: %s: its header announces %llu payload bytes, this layout has %zu", name,
                 (unsigned long long)h.payload_bytes, payload);
    } else if (len - sizeof(h) != payload) {
        snprintf(err, errlen,
                 "restore: %s is truncated or has extra bytes: %zu payload bytes, %zu expected",
                 name, len - sizeof(h), payload);
    } else {
        uint64_t file_sum = h.checksum;
        h.checksum = 0;
        uint64_t sum = fnv(fnv(FNV0, &h, sizeof(h)), buf + sizeof(h), payload);
        view_stage(st, c->tms != NULL, &staged);
        sections(c, &staged, ssec);
        size_t off = sizeof(h);
        for (int i = 0; i < n; i++) {
            if (ssec[i].n > 0)
                memcpy(ssec[i].p, buf + off, ssec[i].n);
            off += ssec[i].n;
        }
        if (sum != file_sum) {
            snprintf(err, errlen, "restore: %s is damaged (checksum mismatch)", name);
        } else if (check_stage(st, c, h.t_ns, why, sizeof(why)) != 0) {
            snprintf(err, errlen, "restore: %s refused: %s", name, why);
        } else {
            /* Everything checked: only now does the running simulation change. */
            for (int i = 0; i < n && commit; i++)
                if (lsec[i].n > 0)
                    memcpy(lsec[i].p, ssec[i].p, lsec[i].n);
            if (commit) { /* every model's state passed its check: a halted spacecraft runs again */
                c->halted = false;
                c->pool.invalid_gen++; /* restored entries may be invalid ones */
            }
            if (commit && c->tms != NULL)
                tms_forget_tags(c->tms);
            rc = 0;
        }
    }
    if (st != NULL) {
        free(st->arena);
        free(st->pool);
    }
    free(st);
    return rc;
}

int snap_save(struct sim *s, const struct anom_set *anom, const char *root, const char *name,
              char *err, size_t errlen)
{
    unsigned char *buf;
    size_t len;
    if (snap_encode(s, anom, &buf, &len, err, errlen) != 0)
        return -1;
    char why[600];
    int rc = fconf_write(root, name, buf, len, NULL, 0, why, sizeof(why));
    if (rc != 0)
        snprintf(err, errlen, "save: %s", why);
    free(buf);
    return rc;
}

int snap_restore(struct sim *s, struct anom_set *anom, const char *root, const char *name,
                 char *err, size_t errlen)
{
    char *buf, why[600];
    size_t len;
    if (fconf_read(root, name, SNAP_MAX_BYTES, &buf, &len, NULL, 0, why, sizeof(why)) != 0) {
        snprintf(err, errlen, "restore: %s", why);
        return -1;
    }
    int rc = snap_apply(s, anom, (const unsigned char *)buf, len, name, err, errlen);
    free(buf);
    return rc;
}

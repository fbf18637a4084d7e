/* The data pool: the paper's "shared memory section". Every simulation variable and telemetry point
 * is a named entry (e.g. "AOCS.ESA.ROLL") with engineering value, raw value, unit, timestamp and
 * validity. Models bind entries by name once at start-up and then use integer ids, so no name
 * lookup ever happens inside a tick. */
#ifndef ARTSS_POOL_H
#define ARTSS_POOL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define POOL_NAME_MAX  48
#define POOL_UNIT_MAX  16
#define POOL_OWNER_MAX 16
#define POOL_CAPACITY  4096

typedef int32_t pool_id; /* index into the pool; negative means "not bound" */

struct pool_entry {
    char name[POOL_NAME_MAX];
    char unit[POOL_UNIT_MAX];   /* SI or engineering unit, "" for dimensionless */
    char owner[POOL_OWNER_MAX]; /* the model (or kernel part) that writes it */
    double eng;                 /* engineering value as the model computed it */
    int64_t raw;                /* raw telemetry count, when raw_valid */
    int64_t t_ns;               /* simulation time of the last write */
    bool valid;                 /* false until first written, or when the source says so */
    bool raw_valid;
    bool forced; /* telemetry modification active: reports show forced_eng */
    double forced_eng;
};

struct pool {
    int32_t count;
    /* Incremented whenever an entry may have turned invalid (pool_invalidate, a snapshot
     * restore): the recorder's quick check of unchanged entries looks at values only, and
     * relies on this for validity (ops/rec.c, exact_run). 32 bits, in what was padding, so that
     * the entries keep their alignment. */
    uint32_t invalid_gen;
    /* Incremented by every pool_force and pool_release: what the reported values depend on
     * besides the entries' writes (event-file checks skip conditions nothing has touched). */
    uint64_t forced_gen;
    struct pool_entry e[POOL_CAPACITY];
};

void pool_clear(struct pool *p);

/* Checks that NAME is upper-case words of [A-Z0-9_] joined by dots. */
bool pool_name_ok(const char *name);

/* Declares a new entry and returns its id, or a negative value with a reason in err (bad name,
 * duplicate, pool full). */
pool_id pool_define(struct pool *p, const char *name, const char *unit, const char *owner,
                    char *err, size_t errlen);

/* Returns the id of NAME, or -1. Linear: for start-up binding and control commands only. */
pool_id pool_find(const struct pool *p, const char *name);

/* Writes an engineering value at simulation time t_ns; marks the entry valid. */
static inline void pool_put(struct pool *p, pool_id id, double eng, int64_t t_ns)
{
    struct pool_entry *e = &p->e[id];
    e->eng = eng;
    e->t_ns = t_ns;
    e->valid = true;
}

/* Writes a raw telemetry count together with its engineering value. */
static inline void pool_put_raw(struct pool *p, pool_id id, int64_t raw, double eng, int64_t t_ns)
{
    struct pool_entry *e = &p->e[id];
    e->raw = raw;
    e->raw_valid = true;
    e->eng = eng;
    e->t_ns = t_ns;
    e->valid = true;
}

static inline void pool_invalidate(struct pool *p, pool_id id, int64_t t_ns)
{
    p->e[id].valid = false;
    p->invalid_gen++;
    p->e[id].t_ns = t_ns;
}

/* The true value, as models see it. Telemetry modification never changes what models read. */
static inline double pool_get(const struct pool *p, pool_id id)
{
    return p->e[id].eng;
}

/* The value telemetry and displays report: the forced value while telemetry modification is on. */
static inline double pool_reported(const struct pool *p, pool_id id)
{
    const struct pool_entry *e = &p->e[id];
    return e->forced ? e->forced_eng : e->eng;
}

void pool_force(struct pool *p, pool_id id, double eng);
void pool_release(struct pool *p, pool_id id);
int32_t pool_forced_count(const struct pool *p);

/* Calls fn for every entry whose name matches the shell-style PATTERN ("AOCS.*", "*ROLL*");
 * a NULL or empty pattern matches everything. Returns the number of matches. */
int32_t pool_match(const struct pool *p, const char *pattern,
                   void (*fn)(const struct pool_entry *e, void *ctx), void *ctx);

#endif

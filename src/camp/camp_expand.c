/* The campaign matrix: scenarios x procedures x anomaly sets x seeds, the seed varying fastest.
 * A run's id names its four coordinates, so it stays the same when runs are added to or removed
 * from the matrix, and its dispersion samples (drawn from the id) stay too. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "camp/camp.h"

long camp_nruns(const struct camp *c)
{
    return (long)c->nscen * c->nproc * c->nanom * (long)c->seed_count;
}

void camp_sample(const struct camp *c, int d, const char *id, char *out, size_t len)
{
    const struct camp_disp *p = &c->disp[d];
    struct camp_rng r;
    camp_rng_seed(&r, c->seed, camp_fnv1a(id), (uint64_t)d);
    switch (p->dist) {
    case CAMP_UNIFORM:
        snprintf(out, len, "%.17g", p->a + (p->b - p->a) * camp_rng_uniform(&r));
        break;
    case CAMP_NORMAL:
        snprintf(out, len, "%.17g", p->a + p->b * camp_rng_normal(&r));
        break;
    case CAMP_CHOICE: {
        int k = (int)(camp_rng_uniform(&r) * p->nvalues);
        snprintf(out, len, "%s", p->values[k < p->nvalues ? k : p->nvalues - 1]);
        break;
    }
    }
}

void camp_run_at(const struct camp *c, long index, struct camp_run *r)
{
    memset(r, 0, sizeof(*r));
    r->index = index;
    long k = index;
    r->seed = c->seed_from + (uint64_t)(k % (long)c->seed_count);
    k /= (long)c->seed_count;
    r->anom = (int)(k % c->nanom);
    k /= c->nanom;
    r->proc = (int)(k % c->nproc);
    r->scen = (int)(k / c->nproc);
    snprintf(r->id, sizeof(r->id), "%s.%s.%s.%llu", c->scen_name[r->scen], c->proc[r->proc].name,
             c->anom[r->anom].name, (unsigned long long)r->seed);
    struct cfg_override *o = &r->ov.o[r->ov.n++];
    o->file = CFG_SCENARIO;
    snprintf(o->path, sizeof(o->path), "seed");
    snprintf(o->value, sizeof(o->value), "%llu", (unsigned long long)r->seed);
    for (int d = 0; d < c->ndisp; d++) {
        o = &r->ov.o[r->ov.n++];
        o->file = c->disp[d].file;
        snprintf(o->path, sizeof(o->path), "%s", c->disp[d].path);
        camp_sample(c, d, r->id, o->value, sizeof(o->value));
    }
}

/* Index of NAME among N names STRIDE bytes apart, or -1. */
static int lookup(const char *name, size_t len, const char *names, int n, size_t stride)
{
    for (int i = 0; i < n; i++) {
        const char *s = names + (size_t)i * stride;
        if (strlen(s) == len && strncmp(s, name, len) == 0)
            return i;
    }
    return -1;
}

long camp_find(const struct camp *c, const char *id)
{
    const char *p[4];
    p[0] = id;
    for (int i = 1; i < 4; i++) {
        const char *dot = strchr(p[i - 1], '.');
        if (dot == NULL)
            return -1;
        p[i] = dot + 1;
    }
    int sc = lookup(p[0], (size_t)(p[1] - p[0] - 1), c->scen_name[0], c->nscen, CAMP_NAME_MAX);
    int pr = lookup(p[1], (size_t)(p[2] - p[1] - 1), c->proc[0].name, c->nproc,
                    sizeof(struct camp_proc));
    int an = lookup(p[2], (size_t)(p[3] - p[2] - 1), c->anom[0].name, c->nanom,
                    sizeof(struct camp_anomset));
    char *end;
    unsigned long long seed = strtoull(p[3], &end, 10);
    if (sc < 0 || pr < 0 || an < 0 || *end != '\0' || p[3][0] < '0' || p[3][0] > '9' ||
        seed < c->seed_from || seed - c->seed_from >= c->seed_count)
        return -1;
    return (((long)sc * c->nproc + pr) * c->nanom + an) * (long)c->seed_count +
           (long)(seed - c->seed_from);
}

/* The data pool: definition, lookup, telemetry modification and pattern matching of entries. */
#include "kernel/pool.h"

#include <fnmatch.h>
#include <stdio.h>
#include <string.h>

void pool_clear(struct pool *p)
{
    memset(p, 0, sizeof(*p));
}

bool pool_name_ok(const char *name)
{
    size_t n = strlen(name);
    if (n == 0 || n >= POOL_NAME_MAX || name[0] == '.' || name[n - 1] == '.')
        return false;
    for (size_t i = 0; i < n; i++) {
        char c = name[i];
        bool word = (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
        if (c == '.' && name[i + 1] == '.')
            return false;
        if (!word && c != '.')
            return false;
    }
    return true;
}

pool_id pool_define(struct pool *p, const char *name, const char *unit, const char *owner,
                    char *err, size_t errlen)
{
    if (!pool_name_ok(name)) {
        snprintf(err, errlen,
                 "pool entry '%s': a name is upper-case words of A-Z, 0-9, _ joined by dots, "
                 "at most %d characters",
                 name, POOL_NAME_MAX - 1);
        return -1;
    }
    if (strlen(unit) >= POOL_UNIT_MAX) {
        snprintf(err, errlen, "pool entry '%s': unit '%s' is longer than %d characters", name, unit,
                 POOL_UNIT_MAX - 1);
        return -1;
    }
    pool_id old = pool_find(p, name);
    if (old >= 0) {
        snprintf(err, errlen, "pool entry '%s' is defined twice (by %s and by %s)", name,
                 p->e[old].owner, owner);
        return -1;
    }
    if (p->count >= POOL_CAPACITY) {
        snprintf(err, errlen, "pool entry '%s': the pool is full (%d entries)", name,
                 POOL_CAPACITY);
        return -1;
    }
    struct pool_entry *e = &p->e[p->count];
    memset(e, 0, sizeof(*e));
    snprintf(e->name, sizeof(e->name), "%s", name);
    snprintf(e->unit, sizeof(e->unit), "%s", unit);
    snprintf(e->owner, sizeof(e->owner), "%s", owner);
    return p->count++;
}

pool_id pool_find(const struct pool *p, const char *name)
{
    for (pool_id i = 0; i < p->count; i++)
        if (strcmp(p->e[i].name, name) == 0)
            return i;
    return -1;
}

void pool_force(struct pool *p, pool_id id, double eng)
{
    p->e[id].forced = true;
    p->e[id].forced_eng = eng;
    p->forced_gen++;
}

void pool_release(struct pool *p, pool_id id)
{
    p->e[id].forced = false;
    p->forced_gen++;
}

int32_t pool_forced_count(const struct pool *p)
{
    int32_t n = 0;
    for (pool_id i = 0; i < p->count; i++)
        n += p->e[i].forced;
    return n;
}

int32_t pool_match(const struct pool *p, const char *pattern,
                   void (*fn)(const struct pool_entry *e, void *ctx), void *ctx)
{
    int32_t n = 0;
    bool all = pattern == NULL || pattern[0] == '\0';
    for (pool_id i = 0; i < p->count; i++) {
        if (all || fnmatch(pattern, p->e[i].name, 0) == 0) {
            fn(&p->e[i], ctx);
            n++;
        }
    }
    return n;
}

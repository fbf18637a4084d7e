/* Fleet snapshot files (snap_fleet.h): an index, the spacecraft's snapshots, a checksum. */
#include "ops/snap_fleet.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kernel/sim.h"
#include "ops/ops.h"
#include "ops/snap.h"

#define SNAPF_MAGIC "ARTSSFLT"

struct snapf_header {
    char magic[8];
    uint32_t version;
    uint32_t count;
};

struct snapf_entry {
    char name[CFG_SCNAME_MAX];
    uint64_t bytes;
};

static uint64_t fnv(const unsigned char *p, size_t n)
{
    uint64_t h = 14695981039346656037ULL;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

bool snapf_is_fleet(const unsigned char *buf, size_t len)
{
    return len >= 8 && memcmp(buf, SNAPF_MAGIC, 8) == 0;
}

int snapf_encode(struct sim *s, unsigned char **out, size_t *outlen, char *err, size_t errlen)
{
    int n = sim_fleet_count(s);
    unsigned char **one = calloc((size_t)n, sizeof(*one));
    size_t *lens = calloc((size_t)n, sizeof(*lens));
    struct sim_core *was = s->core;
    int rc = one != NULL && lens != NULL ? 0 : -1;
    if (rc != 0)
        snprintf(err, errlen, "save: out of memory");
    size_t total = sizeof(struct snapf_header) + (size_t)n * sizeof(struct snapf_entry) + 8;
    for (int k = 0; k < n && rc == 0; k++) {
        s->core = sim_sc(s, k);
        rc = snap_encode(s, ops_anom(s), &one[k], &lens[k], err, errlen);
        total += lens[k];
    }
    s->core = was;
    unsigned char *buf = rc == 0 ? calloc(1, total) : NULL;
    if (rc == 0 && buf == NULL) {
        snprintf(err, errlen, "save: out of memory for a fleet snapshot of %zu bytes", total);
        rc = -1;
    }
    if (rc == 0) {
        struct snapf_header h = {.version = SNAPF_VERSION, .count = (uint32_t)n};
        memcpy(h.magic, SNAPF_MAGIC, 8);
        memcpy(buf, &h, sizeof(h));
        size_t off = sizeof(h);
        for (int k = 0; k < n; k++) {
            struct snapf_entry e;
            memset(&e, 0, sizeof(e));
            snprintf(e.name, sizeof(e.name), "%s", sim_sc(s, k)->cfg.sc_name);
            e.bytes = lens[k];
            memcpy(buf + off, &e, sizeof(e));
            off += sizeof(e);
        }
        for (int k = 0; k < n; k++) {
            memcpy(buf + off, one[k], lens[k]);
            off += lens[k];
        }
        uint64_t sum = fnv(buf, off);
        memcpy(buf + off, &sum, 8);
        *out = buf;
        *outlen = total;
    }
    for (int k = 0; k < n && one != NULL; k++)
        free(one[k]);
    free(one);
    free(lens);
    return rc;
}

/* The index: where each spacecraft's snapshot is. -1 with the reason when it does not fit. */
static int read_index(const struct sim *s, const unsigned char *buf, size_t len, const char *name,
                      size_t *offs, size_t *lens, char *err, size_t errlen)
{
    struct snapf_header h;
    int n = sim_fleet_count(s);
    if (len < sizeof(h) + 8) {
        snprintf(err, errlen, "restore: %s is truncated: %zu bytes", name, len);
        return -1;
    }
    memcpy(&h, buf, sizeof(h));
    uint64_t sum;
    memcpy(&sum, buf + len - 8, 8);
    if (h.version != SNAPF_VERSION) {
        snprintf(err, errlen, "restore: %s has fleet snapshot version %u; this build reads %u",
                 name, h.version, SNAPF_VERSION);
        return -1;
    }
    if (fnv(buf, len - 8) != sum) {
        snprintf(err, errlen, "restore: %s is damaged or truncated (checksum mismatch)", name);
        return -1;
    }
    if (h.count != (uint32_t)n) {
        snprintf(err, errlen, "restore: %s holds a fleet of %u, this simulation runs %d", name,
                 h.count, n);
        return -1;
    }
    size_t off = sizeof(h) + (size_t)n * sizeof(struct snapf_entry);
    if (off > len - 8) {
        snprintf(err, errlen, "restore: %s is truncated inside its index", name);
        return -1;
    }
    for (int k = 0; k < n; k++) {
        struct snapf_entry e;
        memcpy(&e, buf + sizeof(h) + (size_t)k * sizeof(e), sizeof(e));
        if (memchr(e.name, '\0', sizeof(e.name)) == NULL ||
            strcmp(e.name, sim_sc(s, k)->cfg.sc_name) != 0) {
            snprintf(err, errlen, "restore: %s: spacecraft #%d is '%.31s', this fleet's is '%s'",
                     name, k + 1, e.name, sim_sc(s, k)->cfg.sc_name);
            return -1;
        }
        if (e.bytes > len - 8 - off) {
            snprintf(err, errlen, "restore: %s: the snapshot of %s runs past the end", name,
                     e.name);
            return -1;
        }
        offs[k] = off;
        lens[k] = (size_t)e.bytes;
        off += (size_t)e.bytes;
    }
    if (off != len - 8) {
        snprintf(err, errlen, "restore: %s has %zu bytes after the last snapshot", name,
                 len - 8 - off);
        return -1;
    }
    return 0;
}

int snapf_apply(struct sim *s, const unsigned char *buf, size_t len, const char *name, char *err,
                size_t errlen)
{
    int n = sim_fleet_count(s);
    size_t *offs = calloc((size_t)n, sizeof(*offs)), *lens = calloc((size_t)n, sizeof(*lens));
    struct sim_core *was = s->core;
    int rc = offs != NULL && lens != NULL ? 0 : -1;
    if (rc != 0)
        snprintf(err, errlen, "restore: out of memory");
    if (rc == 0)
        rc = read_index(s, buf, len, name, offs, lens, err, errlen);
    int64_t t0 = 0;
    /* Every check first, for every spacecraft: a fleet restores whole or not at all. */
    for (int k = 0; k < n && rc == 0; k++) {
        char what[CFG_PATH_MAX + 64];
        snprintf(what, sizeof(what), "%s (spacecraft %s)", name, sim_sc(s, k)->cfg.sc_name);
        int64_t t = 0;
        s->core = sim_sc(s, k);
        rc = snap_check(s, ops_anom(s), buf + offs[k], lens[k], what, err, errlen);
        if (rc == 0 && (snap_time(buf + offs[k], lens[k], &t) != 0 || (k > 0 && t != t0))) {
            snprintf(err, errlen, "restore: %s: its spacecraft were saved at different times",
                     name);
            rc = -1;
        }
        t0 = t;
    }
    for (int k = 0; k < n && rc == 0; k++) {
        s->core = sim_sc(s, k);
        rc = snap_apply(s, ops_anom(s), buf + offs[k], lens[k], name, err, errlen);
    }
    s->core = was;
    free(offs);
    free(lens);
    return rc;
}

/* Snapshot files: a fixed header (magic, version, spacecraft, scenario, layout fingerprint,
 * payload length, checksum) and the state sections as bytes. Writing goes to a temporary file in
 * the same folder that is flushed to disk and renamed over the target, so a crash leaves either
 * the old file or the new one, never half of one. Reading checks everything before it copies. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "kernel/sim.h"
#include "ops/anom.h"
#include "ops/snap.h"
#include "tmtc/tms.h"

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

static uint64_t fnv(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 1099511628211ULL;
    }
    return h;
}

#define FNV0 1469598103934665603ULL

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

/* The payload's sections, in file order; the same table serves writing and reading. */
struct section {
    void *p;
    size_t n;
};

static int sections(struct sim *s, struct anom_set *anom, struct section *sec)
{
    struct sim_core *c = s->core;
    int n = 0;
    sec[n++] = (struct section){&c->tick, sizeof(c->tick)};
    sec[n++] = (struct section){&c->t_ns, sizeof(c->t_ns)};
    for (int i = 0; i < c->nmodels; i++)
        sec[n++] = (struct section){&c->models[i].runs, sizeof(c->models[i].runs)};
    sec[n++] = (struct section){c->state_arena, c->state_bytes};
    sec[n++] = (struct section){c->pool.e, sizeof(c->pool.e[0]) * (size_t)c->pool.count};
    if (c->tms != NULL) {
        /* The outgoing packet ring and its sequence belong to the link's readers, not to the
         * spacecraft: they are not restored, so a connected ground station sees a continuous
         * stream. */
        struct tms *t = c->tms;
        sec[n++] = (struct section){&t->tm, sizeof(t->tm)};
        sec[n++] = (struct section){&t->tc, sizeof(t->tc)};
        sec[n++] = (struct section){&t->nqueue, sizeof(t->nqueue)};
        sec[n++] = (struct section){t->queue, sizeof(t->queue)};
        sec[n++] = (struct section){t->queue_user, sizeof(t->queue_user)};
    }
    sec[n++] = (struct section){anom, sizeof(*anom)};
    return n;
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

int snap_save(struct sim *s, const struct anom_set *anom, const char *path, char *err,
              size_t errlen)
{
    struct section sec[SIM_MAX_MODELS + 16];
    int n = sections(s, (struct anom_set *)anom, sec);
    size_t payload = 0;
    for (int i = 0; i < n; i++)
        payload += sec[i].n;
    struct snap_header h;
    header_for(s, &h, payload);
    uint64_t sum = fnv(FNV0, &h, sizeof(h));
    for (int i = 0; i < n; i++)
        sum = fnv(sum, sec[i].p, sec[i].n);
    h.checksum = sum;

    char tmp[1100];
    snprintf(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid());
    int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        snprintf(err, errlen, "save: cannot create %s: %s", tmp, strerror(errno));
        return -1;
    }
    FILE *f = fdopen(fd, "wb");
    bool ok = f != NULL && fwrite(&h, sizeof(h), 1, f) == 1;
    for (int i = 0; ok && i < n; i++)
        ok = sec[i].n == 0 || fwrite(sec[i].p, sec[i].n, 1, f) == 1;
    ok = ok && fflush(f) == 0 && fsync(fd) == 0;
    int e = errno;
    if (f != NULL)
        ok = (fclose(f) == 0) && ok;
    else
        close(fd);
    if (!ok || rename(tmp, path) != 0) {
        e = ok ? errno : e;
        unlink(tmp);
        snprintf(err, errlen, "save: cannot write %s: %s", path, strerror(e));
        return -1;
    }
    /* The rename itself reaches the disk with the folder. */
    char dir[1100];
    snprintf(dir, sizeof(dir), "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash != NULL)
        *slash = '\0';
    else
        snprintf(dir, sizeof(dir), ".");
    int dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
    return 0;
}

int snap_restore(struct sim *s, struct anom_set *anom, const char *path, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        snprintf(err, errlen, "restore: cannot open %s: %s", path, strerror(errno));
        return -1;
    }
    struct section sec[SIM_MAX_MODELS + 16];
    int n = sections(s, anom, sec);
    size_t payload = 0;
    for (int i = 0; i < n; i++)
        payload += sec[i].n;
    struct snap_header h, want;
    header_for(s, &want, payload);
    unsigned char *buf = NULL;
    int rc = -1;
    if (fread(&h, sizeof(h), 1, f) != 1 || memcmp(h.magic, SNAP_MAGIC, 8) != 0) {
        snprintf(err, errlen, "restore: %s is not an ARTSS snapshot", path);
    } else if (h.version != SNAP_VERSION || h.header_bytes != sizeof(h)) {
        snprintf(err, errlen, "restore: %s has snapshot format version %u; this build reads %u",
                 path, h.version, SNAP_VERSION);
    } else if (strncmp(h.spacecraft, want.spacecraft, sizeof(h.spacecraft)) != 0) {
        snprintf(err, errlen, "restore: %s is of spacecraft '%.64s', this simulation runs '%s'",
                 path, h.spacecraft, want.spacecraft);
    } else if (h.layout != want.layout || h.payload_bytes != payload) {
        snprintf(err, errlen,
                 "restore: %s was saved by a build or configuration with another state layout "
                 "(fingerprint %016llx, this one %016llx)",
                 path, (unsigned long long)h.layout, (unsigned long long)want.layout);
    } else if ((buf = malloc(payload > 0 ? payload : 1)) == NULL) {
        snprintf(err, errlen, "restore: out of memory");
    } else if (fread(buf, 1, payload, f) != payload || fgetc(f) != EOF) {
        snprintf(err, errlen, "restore: %s is truncated or has extra bytes", path);
    } else {
        uint64_t file_sum = h.checksum;
        h.checksum = 0;
        uint64_t sum = fnv(fnv(FNV0, &h, sizeof(h)), buf, payload);
        if (sum != file_sum) {
            snprintf(err, errlen, "restore: %s is damaged (checksum mismatch)", path);
        } else {
            /* Everything checked: only now does the running simulation change. */
            size_t off = 0;
            for (int i = 0; i < n; i++) {
                if (sec[i].n > 0)
                    memcpy(sec[i].p, buf + off, sec[i].n);
                off += sec[i].n;
            }
            rc = 0;
        }
    }
    free(buf);
    fclose(f);
    return rc;
}

/* libFuzzer target: restoring a snapshot (ops/snap.c) into the running default simulation.
 * Input byte 0, bit 0 clear: the rest is taken as a snapshot's payload and given a correct header
 * and checksum, as a crafted file would have, so that every mutation reaches the field checks;
 * set: the rest is the whole file, header included, as it stands. A restore either refuses with
 * the simulation byte for byte untouched, or succeeds and the simulation then runs ticks,
 * telecommands and `status` without fault; either way the good snapshot restores afterwards. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ctl/cl.h"
#include "ctl/ctl_exec.h"
#include "fuzz_sim.h"
#include "ops/ops.h"
#include "ops/snap.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The snapshot format's header (ops/snap.c), for the harness to repair. */
struct hdr {
    char magic[8];
    uint32_t version, header_bytes;
    char spacecraft[64], scenario[64];
    uint64_t layout, payload_bytes, checksum;
    int64_t t_ns;
};

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        h = (h ^ ((const unsigned char *)p)[i]) * 1099511628211ULL;
    return h;
}

static void run_line(struct sim *s, const char *line)
{
    struct cl_cmd cmd;
    struct ctl_out o;
    char err[600];
    ctl_out_init(&o);
    if (cl_parse(line, &cmd, err, sizeof(err)) == 0)
        ctl_exec(s, &cmd, "fuzz", &o, err, sizeof(err));
    ctl_out_free(&o);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static unsigned char *good;
    static size_t good_len;
    struct sim *s = fuzz_sim();
    char err[800];
    if (good == NULL) {
        for (int i = 0; i < 30; i++)
            sim_core_tick(s->core, &s->log);
        if (snap_encode(s, ops_anom(s), &good, &good_len, err, sizeof(err)) != 0)
            abort();
    }
    if (size < 1)
        return 0;
    unsigned char *file;
    size_t len;
    if ((data[0] & 1u) == 0) {
        /* Payload of exactly the right size (cut or padded with the good one's bytes). */
        len = good_len;
        file = malloc(len);
        memcpy(file, good, len);
        size_t n = size - 1 < len - sizeof(struct hdr) ? size - 1 : len - sizeof(struct hdr);
        memcpy(file + sizeof(struct hdr), data + 1, n);
        struct hdr h;
        memcpy(&h, file, sizeof(h));
        /* The payload starts with the tick and the time, which the header repeats. */
        memcpy(&h.t_ns, file + sizeof(h) + 8, sizeof(h.t_ns));
        h.checksum = 0;
        h.checksum =
            fnv(fnv(14695981039346656037ULL, &h, sizeof(h)), file + sizeof(h), len - sizeof(h));
        memcpy(file, &h, sizeof(h));
    } else {
        len = size - 1;
        file = malloc(len > 0 ? len : 1);
        memcpy(file, data + 1, len);
    }
    /* What a refusal must leave exactly as it was. */
    unsigned char *b;
    size_t blen;
    if (snap_encode(s, ops_anom(s), &b, &blen, err, sizeof(err)) != 0)
        abort();
    int rc = snap_apply(s, ops_anom(s), file, len, "fuzz", err, sizeof(err));
    unsigned char *a;
    size_t alen;
    if (snap_encode(s, ops_anom(s), &a, &alen, err, sizeof(err)) != 0)
        abort();
    if (rc != 0 && (alen != blen || memcmp(a, b, blen) != 0))
        abort(); /* a refused restore changed the simulation */
    free(a), free(b);
    if (rc == 0) {
        for (int i = 0; i < 30; i++)
            sim_core_tick(s->core, &s->log);
        run_line(s, "tc TC_NOOP");
        run_line(s, "tc TM_DWELL_ON 3");
        run_line(s, "status");
        run_line(s, "get FDM.*");
        for (int i = 0; i < 30; i++)
            sim_core_tick(s->core, &s->log);
    }
    if (snap_apply(s, ops_anom(s), good, good_len, "good", err, sizeof(err)) != 0) {
        fprintf(stderr, "the good snapshot no longer restores: %s\n", err);
        abort();
    }
    free(file);
    return 0;
}

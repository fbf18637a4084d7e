/* Test helper: writes a file of ARTSS telemetry packets made by the real formatter, optionally
 * leaving one frame packet out (a gap) and flipping a bit in another (a corrupted packet), so the
 * artss-tmdump test knows exactly what the stream holds.
 *   tm_mkstream TM_YAML OUT FRAMES [--gap K] [--corrupt K] [--dwell]
 * Frame packet K (from 0) is the one dropped or damaged. With --dwell, dwell packets of FDM_ROLL
 * follow every frame packet. Pool values: FDM.ROLL = 10 counts (0.054931640625 deg), FDM.SMA =
 * 42164.5 km, everything else 0. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tmtc/tm.h"

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr,
                "usage: tm_mkstream TM_YAML OUT FRAMES [--gap K] [--corrupt K] [--dwell]\n");
        return 2;
    }
    long frames = strtol(argv[3], NULL, 10), gap = -1, corrupt = -1;
    int dwell = 0;
    for (int i = 4; i < argc; i++) {
        if (strcmp(argv[i], "--gap") == 0 && i + 1 < argc)
            gap = strtol(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--corrupt") == 0 && i + 1 < argc)
            corrupt = strtol(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--dwell") == 0)
            dwell = 1;
    }
    struct tmdb *db = calloc(1, sizeof(*db));
    struct pool *pool = calloc(1, sizeof(*pool));
    struct tm_fmt *fmt = calloc(1, sizeof(*fmt));
    struct tm_state *st = calloc(1, sizeof(*st));
    char err[512];
    if (!db || !pool || !fmt || !st || tmdb_load(argv[1], db, err, sizeof(err)) != 0) {
        fprintf(stderr, "tm_mkstream: %s\n", err);
        return 1;
    }
    for (int i = 0; i < db->nparams; i++) {
        pool_id id = pool_find(pool, db->p[i].source);
        if (id < 0)
            id = pool_define(pool, db->p[i].source, "", "test", err, sizeof(err));
        pool_put(pool, id, 0.0, 0);
    }
    pool_put(pool, pool_find(pool, "FDM.ROLL"), 0.054931640625, 0);
    pool_put(pool, pool_find(pool, "FDM.SMA"), 42164.5, 0);
    if (tm_fmt_init(fmt, db, pool, err, sizeof(err)) != 0) {
        fprintf(stderr, "tm_mkstream: %s\n", err);
        return 1;
    }
    tm_state_init(st);
    if (dwell) {
        st->mode = TM_MODE_DWELL;
        tm_dwell_add(st, db, tmdb_find(db, "FDM_ROLL"), err, sizeof(err));
    }
    FILE *out = fopen(argv[2], "wb");
    if (out == NULL) {
        perror(argv[2]);
        return 1;
    }
    uint8_t pkt[TM_PKT_FRAME_LEN];
    for (long k = 0; k < frames; k++) {
        /* 2 s per frame from an arbitrary TAI second. */
        struct ccsds_cuc t = {2100000000u + (uint32_t)(2 * k), 0};
        size_t n = tm_build_frame_packet(fmt, st, pool, t, pkt);
        if (k == corrupt)
            pkt[100] ^= 0x04;
        if (k != gap)
            fwrite(pkt, 1, n, out);
        if (dwell) {
            n = tm_build_dwell(fmt, st, pool, t, pkt);
            fwrite(pkt, 1, n, out);
        }
    }
    fclose(out);
    free(db);
    free(pool);
    free(fmt);
    free(st);
    return 0;
}

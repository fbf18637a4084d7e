/* Benchmark of the TM/TC hot paths with the shipped databases: building and framing one minor
 * frame with its limit check (every 2 s in the simulator), one dwell packet (every 0.25 s), and
 * decoding one telecommand. Prints microseconds per operation. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "tmtc/tc.h"
#include "tmtc/tm.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    const char *data = argc > 1 ? argv[1] : ARTSS_DATA_DIR;
    char p[1024], err[512];
    struct tmdb *db = calloc(1, sizeof(*db));
    struct tcdb *tc = calloc(1, sizeof(*tc));
    struct pool *pool = calloc(1, sizeof(*pool));
    struct tm_fmt *fmt = calloc(1, sizeof(*fmt));
    struct tm_state *st = calloc(1, sizeof(*st));
    if (!db || !tc || !pool || !fmt || !st)
        return 1;
    snprintf(p, sizeof(p), "%s/spacecraft/artss-geo/tm.yaml", data);
    if (tmdb_load(p, db, err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    snprintf(p, sizeof(p), "%s/spacecraft/artss-geo/tc.yaml", data);
    if (tcdb_load(p, tc, err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    for (int i = 0; i < db->nparams; i++) {
        pool_id id = pool_find(pool, db->p[i].source);
        if (id < 0)
            id = pool_define(pool, db->p[i].source, "", "bench", err, sizeof(err));
        pool_put(pool, id, 0.01 * i, 0);
    }
    if (tm_fmt_init(fmt, db, pool, err, sizeof(err)) != 0)
        return 1;
    tm_state_init(st);
    const int n = 200000;
    uint8_t buf[TM_PKT_FRAME_LEN];
    struct ccsds_cuc t = {0, 0};
    struct tm_limit_event ev[16];
    double t0 = now_s();
    for (int i = 0; i < n; i++) {
        tm_build_frame_packet(fmt, st, pool, t, buf);
        tm_limits_check(db, st, ev, 16);
    }
    double t1 = now_s();
    st->mode = TM_MODE_DWELL;
    for (int j = 0; j < TM_DWELL_MAX; j++)
        tm_dwell_add(st, db, 8 + j, err, sizeof(err));
    for (int i = 0; i < n; i++)
        tm_build_dwell(fmt, st, pool, t, buf);
    double t2 = now_s();
    struct tc_state ts;
    tc_state_init(&ts);
    uint8_t pkt[64];
    size_t len = tc_build_packet(tc, "TM_DWELL_ON", "3", 0, pkt, sizeof(pkt), err, sizeof(err));
    struct tc_env env = {.t_ns = 0, .running = true};
    struct tc_cmd cmd;
    for (int i = 0; i < n; i++)
        tc_process(&ts, tc, pkt, len, &env, &cmd);
    double t3 = now_s();
    printf("tmtc: %d parameters; minor frame packet + limit check %.2f us, dwell packet (4 "
           "samples) %.2f us, TC decode %.2f us\n",
           db->nparams, (t1 - t0) / n * 1e6, (t2 - t1) / n * 1e6, (t3 - t2) / n * 1e6);
    free(db);
    free(tc);
    free(pool);
    free(fmt);
    free(st);
    return 0;
}

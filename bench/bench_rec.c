/* Recording benchmark (issue 6): the cost of recording at full rate (every pool entry each time it
 * is written, and every TM packet) to the simulation thread at max speed. Runs the default
 * scenario (FDM and TM/TC service) for a fixed simulated span three times: (a) without the
 * operations hook, (b) recording everything with the interactive policy (the simulation never
 * waits; what the writer cannot take is dropped and counted), (c) recording without loss as
 * `artss run --record` does (the simulation waits for the SQLite writer). Prints simulated
 * seconds per wall second and the slowdown of (b) against (a). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "kernel/rthealth.h"
#include "kernel/sim.h"
#include "ops/ops.h"
#include "ops/rec.h"

static struct sim *make_sim(const char *data)
{
    struct sim *s = calloc(1, sizeof(*s));
    char err[600];
    if (s == NULL || sim_init(s, data, "default", NULL, err, sizeof(err)) != 0) {
        fprintf(stderr, "bench_rec: %s\n", err);
        exit(1);
    }
    s->state = SIM_RUNNING;
    return s;
}

/* Runs TICKS ticks the way the sim thread does (models, TM/TC, then the hook). Returns the CPU
 * seconds of this (the simulation) thread: the writer runs on another core, and on a shared
 * machine the wall time would measure the neighbours' load rather than the recorder's cost. The
 * wall seconds go to *wall. */
static double run(struct sim *s, long ticks, double *wall)
{
    int64_t t0 = rth_now_ns(), c0 = rth_thread_cpu_ns();
    for (long i = 0; i < ticks; i++) {
        sim_core_tick(s->core, &s->log);
        if (s->tick_hook != NULL)
            s->tick_hook(s);
    }
    *wall = (double)(rth_now_ns() - t0) * 1e-9;
    return (double)(rth_thread_cpu_ns() - c0) * 1e-9;
}

static double mode(const char *data, long ticks, int rec, bool lossless, char *desc, size_t len,
                   double *wall_out)
{
    struct sim *s = make_sim(data);
    char err[600], path[] = "/tmp/bench-rec-XXXXXX";
    double wall;
    desc[0] = '\0';
    if (rec) {
        int fd = mkstemp(path);
        close(fd);
        unlink(path);
        ops_attach(s, lossless, err, sizeof(err));
        if (ops_record(s, path, NULL, err, sizeof(err)) != 0) {
            fprintf(stderr, "bench_rec: %s\n", err);
            exit(1);
        }
        wall = run(s, ticks, wall_out);
        rec_describe(s->ops->rec, desc, len); /* before the final drain: what the run kept up */
        ops_detach(s);
        char wal[400];
        unlink(path);
        snprintf(wal, sizeof(wal), "%s-wal", path);
        unlink(wal);
        snprintf(wal, sizeof(wal), "%s-shm", path);
        unlink(wal);
    } else {
        wall = run(s, ticks, wall_out);
    }
    sim_destroy(s);
    free(s);
    return wall;
}

int main(int argc, char **argv)
{
    const char *data = getenv("ARTSS_DATA_DIR") != NULL ? getenv("ARTSS_DATA_DIR") : ARTSS_DATA_DIR;
    double span_s = argc > 1 ? atof(argv[1]) : 3600.0;
    long ticks = (long)(span_s * 100);
    char d[1400];
    /* Alternate the runs and keep the best of three, so that a busy second core does not decide. */
    double base = 1e30, drop = 1e30, base_w = 0, drop_w = 0, w;
    char drop_desc[1400] = "";
    for (int k = 0; k < 5; k++) {
        double c = mode(data, ticks, 0, false, d, sizeof(d), &w);
        if (c < base) {
            base = c;
            base_w = w;
        }
        c = mode(data, ticks, 1, false, d, sizeof(d), &w);
        if (c < drop) {
            drop = c;
            drop_w = w;
            snprintf(drop_desc, sizeof(drop_desc), "%s", d);
        }
    }
    double lossless_w;
    mode(data, ticks, 1, true, d, sizeof(d), &lossless_w);
    printf("simulated span %.0f s (%ld ticks), default scenario; best of 5\n", span_s, ticks);
    printf("(a) no recording:           %9.0f sim s per CPU s of the sim thread (wall: %.0f)\n",
           span_s / base, span_s / base_w);
    printf("(b) recording, never waits: %9.0f sim s per CPU s of the sim thread (wall: %.0f); "
           "slowdown %.1f %%\n",
           span_s / drop, span_s / drop_w, 100.0 * (drop - base) / base);
    printf("    %s\n", drop_desc);
    printf("(c) recording without loss: %9.0f sim s per wall s (the SQLite writer's pace)\n",
           span_s / lossless_w);
    printf("    %s\n", d);
    return 0;
}

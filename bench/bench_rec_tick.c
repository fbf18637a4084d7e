/* The recorder's cost to the simulation thread (issue 14): the default scenario ticked as the sim
 * thread does for a simulated span, (a) without recording, (b) recording with the default profile,
 * (c) with the full profile (every entry at every write), alternated five times in one run. The
 * figure is the CPU time of this (the simulation) thread: the writer runs on the other core, and
 * on a shared machine the wall time measures the neighbours more than the recorder. Also prints
 * how often the tick waited for the writer (0 means the writer kept up: nothing in the recording
 * came at the simulation's expense) and the wall speed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "kernel/rthealth.h"
#include "kernel/sim.h"
#include "ops/ops.h"
#include "ops/rec.h"

struct figure {
    double cpu, wall;
    char desc[1400];
};

static void run(const char *data, long ticks, const char *profile, struct figure *f)
{
    struct sim *s = calloc(1, sizeof(*s));
    char err[1400], path[] = "/tmp/bench-rec-XXXXXX";
    if (s == NULL || sim_init(s, data, "default", NULL, err, sizeof(err)) != 0) {
        fprintf(stderr, "bench_rec_tick: %s\n", err);
        exit(1);
    }
    s->state = SIM_RUNNING;
    ops_attach(s, true, err, sizeof(err));
    f->desc[0] = '\0';
    if (profile != NULL) {
        int fd = mkstemp(path);
        close(fd);
        unlink(path);
        if (ops_record(s, path, profile, err, sizeof(err)) != 0) {
            fprintf(stderr, "bench_rec_tick: %s\n", err);
            exit(1);
        }
    }
    int64_t t0 = rth_now_ns(), c0 = rth_thread_cpu_ns();
    for (long i = 0; i < ticks; i++) {
        sim_core_tick(s->core, &s->log);
        s->tick_hook(s);
    }
    f->cpu = (double)(rth_thread_cpu_ns() - c0) * 1e-9;
    f->wall = (double)(rth_now_ns() - t0) * 1e-9;
    if (s->ops->rec != NULL)
        rec_describe(s->ops->rec, f->desc, sizeof(f->desc));
    ops_detach(s);
    if (profile != NULL) {
        static const char *const ext[] = {"", "-wal", "-shm"};
        for (int k = 0; k < 3; k++) {
            char p[64];
            snprintf(p, sizeof(p), "%s%s", path, ext[k]);
            unlink(p);
        }
    }
    sim_destroy(s);
    free(s);
}

int main(int argc, char **argv)
{
    const char *data = getenv("ARTSS_DATA_DIR") != NULL ? getenv("ARTSS_DATA_DIR") : ARTSS_DATA_DIR;
    double span_s = argc > 1 ? atof(argv[1]) : 3600.0;
    long ticks = (long)(span_s * 100);
    static const char *const profiles[3] = {NULL, "default", "full"};
    struct figure best[3], f;
    for (int m = 0; m < 3; m++)
        best[m].cpu = 1e30;
    for (int k = 0; k < 5; k++)
        for (int m = 0; m < 3; m++) {
            run(data, ticks, profiles[m], &f);
            if (f.cpu < best[m].cpu)
                best[m] = f;
        }
    double load[3] = {0, 0, 0};
    getloadavg(load, 3);
    printf("simulated span %.0f s (%ld ticks), default scenario; best of 5 alternated; load "
           "average %.2f %.2f %.2f\n",
           span_s, ticks, load[0], load[1], load[2]);
    for (int m = 0; m < 3; m++) {
        printf("(%c) %-14s %8.0f sim s per CPU s of the sim thread (wall %8.0f)", 'a' + m,
               profiles[m] != NULL ? profiles[m] : "no recording", span_s / best[m].cpu,
               span_s / best[m].wall);
        if (m > 0)
            printf("; CPU %+.1f %%\n    %s", 100.0 * (best[m].cpu - best[0].cpu) / best[0].cpu,
                   best[m].desc);
        printf("\n");
    }
    return 0;
}

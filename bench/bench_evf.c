/* Event-file check benchmark (issue 14): the cost per tick of a pending `expect ... within`.
 * The default scenario is ticked as the sim thread does, with 64 expectations pending that never
 * hold (the worst case: each stays pending), alternated with the same ticks without them; the
 * difference in CPU time of this thread, divided by 64 and by the ticks, is the cost of one
 * pending check per tick. Three kinds: on an entry written every tick (FDM.ROLL, 100 Hz), at
 * the subsystem period (ACE.ESA_ROLL_AVG, 4 Hz), and on a counter written only by telecommands
 * (TC.ACC_COUNT). Target: under 50 ns. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "kernel/rthealth.h"
#include "kernel/sim.h"
#include "ops/evf.h"

#define TICKS  200000L
#define ROUNDS 5

static double ticks(struct sim *s, struct evf_run *r, long n)
{
    int64_t c0 = rth_thread_cpu_ns();
    for (long i = 0; i < n; i++) {
        sim_core_tick(s->core, &s->log);
        if (r != NULL)
            evf_tick(r, s);
    }
    return (double)(rth_thread_cpu_ns() - c0);
}

static struct evf_prog *program(struct sim *s, const char *entry)
{
    char path[] = "/tmp/bench-evf-XXXXXX";
    int fd = mkstemp(path);
    FILE *f = fdopen(fd, "w");
    for (int i = 0; i < EVF_PENDING; i++)
        fprintf(f, "expect %s > 1e30 within 100000\n", entry);
    fclose(f);
    char err[600];
    struct evf_prog *p = evf_load_for("/", path, s, err, sizeof(err));
    unlink(path);
    if (p == NULL) {
        fprintf(stderr, "bench_evf: %s\n", err);
        exit(1);
    }
    return p;
}

int main(int argc, char **argv)
{
    const char *data = argc > 1 ? argv[1] : ARTSS_DATA_DIR;
    static const char *const entries[] = {"FDM.ROLL", "ACE.ESA_ROLL_AVG", "TC.ACC_COUNT"};
    double load[3];
    for (int e = 0; e < 3; e++) {
        struct sim *s = calloc(1, sizeof(*s));
        char err[600];
        if (s == NULL || sim_init(s, data, "default", NULL, err, sizeof(err)) != 0) {
            fprintf(stderr, "bench_evf: %s\n", err);
            return 1;
        }
        s->state = SIM_RUNNING;
        struct evf_run *r = calloc(1, sizeof(*r));
        evf_start(r, program(s, entries[e]), s);
        ticks(s, r, 1000); /* warm up */
        double a = 1e30, b = 1e30;
        for (int k = 0; k < ROUNDS; k++) { /* A/B alternated, best of each */
            double ta = ticks(s, NULL, TICKS), tb = ticks(s, r, TICKS);
            a = ta < a ? ta : a;
            b = tb < b ? tb : b;
        }
        printf("%-18s %d pending: %.1f ns per tick without, %.1f with: %.2f ns per pending "
               "check per tick (%d still pending)\n",
               entries[e], EVF_PENDING, a / TICKS, b / TICKS, (b - a) / TICKS / EVF_PENDING,
               r->npending);
        evf_run_free(r);
        free(r);
        sim_destroy(s);
        free(s);
    }
    if (getloadavg(load, 3) == 3)
        printf("load average %.2f %.2f %.2f (A/B alternated in one run, best of %d)\n", load[0],
               load[1], load[2], ROUNDS);
    return 0;
}

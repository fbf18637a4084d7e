/* Fleet benchmark (issue 17). For fleets of N copies of the default scenario's spacecraft (each
 * its own seed): (a) as fast as possible, the fleet tick on the worker pool: CPU per spacecraft
 * per tick and simulated spacecraft-seconds per wall second; (b) at 1x for SECONDS, one
 * spacecraft and the fleet paced at 100 Hz at the same time, each on its own simulation thread:
 * late ticks, lateness p99 and max of each, and the CPU load (the fleet's: the process's CPU less
 * the single spacecraft's simulation thread).
 *
 * usage: bench_fleet [SECONDS] [N...]   (default 20 s, N = 10 100 1000)
 * BENCH_WORKERS=W sets the worker threads (default: one per further processor); BENCH_ALIGNED=1
 * gives every spacecraft schedule phase 0 (all 2 s work in one tick) instead of the default
 * spread (docs/fleet.md), for an A/B of the two. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "kernel/sim.h"

static int64_t cpu_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

/* The default scenario with a `fleet:` of N members, in a temporary file. */
static int write_scenario(int n, char *path, size_t len)
{
    snprintf(path, len, "/tmp/bench_fleet_XXXXXX.yaml");
    int fd = mkstemps(path, 5);
    if (fd < 0)
        return -1;
    FILE *out = fdopen(fd, "w");
    char src[600];
    snprintf(src, sizeof(src), "%s/scenarios/default.yaml", ARTSS_DATA_DIR);
    FILE *in = fopen(src, "r");
    if (out == NULL || in == NULL)
        return -1;
    char line[512];
    while (fgets(line, sizeof(line), in) != NULL)
        fputs(strncmp(line, "autostart:", 10) == 0 ? "autostart: false\n" : line, out);
    fclose(in);
    if (n > 1) {
        fputs("fleet:\n", out);
        for (int i = 0; i < n; i++)
            fprintf(out, "  - name: S%d\n    seed: %d\n%s", i, i + 1,
                    getenv("BENCH_ALIGNED") != NULL ? "    phase_ms: 0\n" : "");
    }
    fclose(out);
    return 0;
}

static struct sim *build(int n)
{
    char path[64], err[1024];
    if (write_scenario(n, path, sizeof(path)) != 0) {
        perror("bench_fleet: scenario");
        return NULL;
    }
    struct sim *s = calloc(1, sizeof(*s));
    int rc = s != NULL ? sim_init(s, ARTSS_DATA_DIR, path, NULL, err, sizeof(err)) : -1;
    unlink(path);
    if (rc == 0 && getenv("BENCH_WORKERS") != NULL) {
        s->nworkers_asked = atoi(getenv("BENCH_WORKERS"));
        rc = sim_workers_setup(s, err, sizeof(err));
    }
    if (rc != 0) {
        fprintf(stderr, "bench_fleet: %s\n", s != NULL ? err : "out of memory");
        free(s);
        return NULL;
    }
    return s;
}

static int cmp_i64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* As fast as possible. Besides the rate, the spread of the fleet tick's wall time: at 1x a tick
 * must end within its 10 ms period, and the ticks on which every spacecraft runs its 250 ms and
 * 2 s models at once are the long ones. */
static void fast(struct sim *s, int n)
{
    int ticks = n >= 1000 ? 1000 : n >= 100 ? 3000 : 6000;
    int64_t *dt = malloc((size_t)ticks * sizeof(*dt));
    double slow_sum[2] = {0, 0}; /* ticks with the 250 ms models, with the 2 s ones */
    int slow_n[2] = {0, 0};
    int64_t w0 = rth_now_ns(), c0 = cpu_ns();
    for (int t = 0; t < ticks; t++) {
        int64_t a = rth_now_ns();
        sim_fleet_tick(s);
        dt[t] = rth_now_ns() - a;
        int64_t k = sim_sc(s, 0)->tick;
        int kind = k % 200 == 0 ? 1 : k % 25 == 0 ? 0 : -1;
        if (kind >= 0) {
            slow_sum[kind] += (double)dt[t];
            slow_n[kind]++;
        }
    }
    double wall = (double)(rth_now_ns() - w0) * 1e-9, cpu = (double)(cpu_ns() - c0) * 1e-9;
    double sc_ticks = (double)ticks * n;
    printf("  max speed: %d spacecraft, %d workers: %.0f spacecraft-s per wall s, "
           "%.2f us CPU per spacecraft per tick (%.0f us CPU per spacecraft-second)\n",
           n, sim_workers_count(s), sc_ticks * 0.01 / wall, cpu / sc_ticks * 1e6,
           cpu / (sc_ticks * 0.01) * 1e6);
    qsort(dt, (size_t)ticks, sizeof(*dt), cmp_i64);
    printf("  fleet tick wall time: p50 %.0f us, p99 %.0f us, max %.0f us; mean of the ticks "
           "with the 250 ms models %.0f us, with the 2 s models %.0f us\n",
           (double)dt[ticks / 2] / 1e3, (double)dt[ticks * 99 / 100] / 1e3,
           (double)dt[ticks - 1] / 1e3, slow_n[0] ? slow_sum[0] / slow_n[0] / 1e3 : 0.0,
           slow_n[1] ? slow_sum[1] / slow_n[1] / 1e3 : 0.0);
    free(dt);
}

struct paced {
    struct rthealth h;
    double cpu_pct;
};

/* Both simulations paced at 1x at the same time, each on its own simulation thread, so that
 * every stall of the machine (this VM stops for up to ~100 ms now and then, and other programs
 * share its two cores) falls on both: the single spacecraft is the baseline the fleet is judged
 * against. */
static void paced_both(struct sim *one, struct sim *fleet, int seconds, struct paced *ra,
                       struct paced *rb)
{
    char err[300];
    struct sim *s2[2] = {one, fleet};
    pthread_t th[2];
    for (int i = 0; i < 2; i++) {
        s2[i]->speed = 1.0;
        s2[i]->rt_priority = getenv("ARTSS_NO_RT") != NULL ? 0 : 20;
        pthread_create(&th[i], NULL, sim_thread_main, s2[i]);
    }
    for (int i = 0; i < 2; i++) {
        sim_lock(s2[i]);
        sim_start(s2[i], NULL, err, sizeof(err));
        sim_unlock(s2[i]);
    }
    int64_t w0 = rth_now_ns(), c0 = cpu_ns();
    struct timespec ts = {.tv_sec = seconds, .tv_nsec = 0};
    nanosleep(&ts, NULL);
    struct paced *r[2] = {ra, rb};
    double wall = (double)(rth_now_ns() - w0);
    double all = (double)(cpu_ns() - c0);
    for (int i = 0; i < 2; i++) {
        sim_lock(s2[i]);
        atomic_store(&s2[i]->stop, true);
        pthread_cond_signal(&s2[i]->wake);
        r[i]->h = s2[i]->health;
        sim_unlock(s2[i]);
        pthread_join(th[i], NULL);
    }
    /* The process's CPU is both simulations; the single spacecraft's own thread is its share. */
    ra->cpu_pct = ra->h.load_pct; /* its sim thread's share of its period, last second */
    rb->cpu_pct = 100.0 * all / wall - ra->h.load_pct;
}

static void report(const char *what, int n, const struct paced *p)
{
    printf("  1x, %s (%d): late %llu of %llu, slips %llu, lateness p50 %.0f us p99 %.0f us "
           "max %.1f ms, CPU %.2f %% of one core\n",
           what, n, (unsigned long long)p->h.late, (unsigned long long)p->h.paced,
           (unsigned long long)p->h.slips, (double)rth_percentile_ns(&p->h, 50) / 1e3,
           (double)rth_percentile_ns(&p->h, 99) / 1e3, (double)p->h.max_late_ns / 1e6, p->cpu_pct);
}

int main(int argc, char **argv)
{
    int seconds = argc > 1 ? atoi(argv[1]) : 20;
    int sizes[16] = {10, 100, 1000}, nsizes = 3;
    if (argc > 2) {
        nsizes = 0;
        for (int i = 2; i < argc && nsizes < 16; i++)
            sizes[nsizes++] = atoi(argv[i]);
    }
    long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    printf("bench_fleet: %ld processors, %d s per paced run\n", cpus, seconds);
    struct sim *one = build(1);
    if (one == NULL)
        return 1;
    fast(one, 1);
    sim_destroy(one);
    free(one);
    for (int i = 0; i < nsizes; i++) {
        int n = sizes[i];
        int64_t b0 = rth_now_ns();
        struct sim *s = build(n);
        if (s == NULL)
            return 1;
        printf("fleet of %d (built in %.1f s):\n", n, (double)(rth_now_ns() - b0) * 1e-9);
        fast(s, n);
        sim_destroy(s);
        free(s);
        if (seconds <= 0)
            continue;
        /* The baseline and the fleet at the same time, both from the epoch. */
        one = build(1);
        s = build(n);
        struct paced a, b;
        paced_both(one, s, seconds, &a, &b);
        sim_destroy(one);
        free(one);
        report("one spacecraft", 1, &a);
        report("fleet", n, &b);
        /* 100 ticks a second at 1x: the process's CPU share, per spacecraft and tick. */
        printf("  1x cost: %.2f us CPU per spacecraft per tick (one spacecraft alone: %.2f us, "
               "which includes the tick's fixed costs)\n",
               b.cpu_pct / 100.0 * 1e6 / (100.0 * n), a.cpu_pct / 100.0 * 1e6 / 100.0);
        printf("  1x verdict for %d: %s late ticks than one spacecraft, p99 %s 1 ms\n", n,
               b.h.late <= a.h.late ? "no more" : "MORE",
               rth_percentile_ns(&b.h, 99) < 1000000 ? "under" : "OVER");
        sim_destroy(s);
        free(s);
    }
    return 0;
}

/* Kernel benchmarks. (a) overhead: the cost of one 10 ms tick with a set of models that do almost
 * nothing, as simulated seconds per wall second; (b) real-time jitter: the real sim thread at 1x
 * for a given time (default 60 s), reporting lateness p50/p99/max, late ticks and CPU load. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kernel/sim.h"
#include "kernel/sim_bind.h"

struct empty_io {
    pool_id out;
};
struct empty_state {
    double n;
};

static const char *const names[] = {"m00", "m01", "m02", "m03", "m04", "m05", "m06", "m07",
                                    "m08", "m09", "m10", "m11", "m12", "m13", "m14", "m15"};
static const char *const entries[] = {"B.M00", "B.M01", "B.M02", "B.M03", "B.M04", "B.M05",
                                      "B.M06", "B.M07", "B.M08", "B.M09", "B.M10", "B.M11",
                                      "B.M12", "B.M13", "B.M14", "B.M15"};

static int empty_setup(void *io, const void *params, struct model_setup *s)
{
    (void)params;
    int k = 0;
    while (strcmp(names[k], s->model) != 0)
        k++;
    return model_out(s, &((struct empty_io *)io)->out, entries[k], "");
}

static void empty_step(void *state, const void *params, const void *io, const struct model_ctx *ctx)
{
    (void)params;
    struct empty_state *st = state;
    st->n += 1.0;
    pool_put(ctx->pool, ((const struct empty_io *)io)->out, st->n, ctx->t_ns);
}

#define NMODELS 16

/* Eight models at 10 ms, six at 250 ms, two at 2 s: the paper's rate mix. */
static void make_defs(struct model_def *defs, const struct model_def **ptrs)
{
    for (int i = 0; i < NMODELS; i++) {
        memset(&defs[i], 0, sizeof(defs[i]));
        defs[i].name = names[i];
        defs[i].title = "empty benchmark model";
        defs[i].period_ns = i < 8 ? MS_TO_NS(10) : i < 14 ? MS_TO_NS(250) : MS_TO_NS(2000);
        defs[i].state_size = sizeof(struct empty_state);
        defs[i].io_size = sizeof(struct empty_io);
        defs[i].setup = empty_setup;
        defs[i].step = empty_step;
        ptrs[i] = &defs[i];
    }
}

static int overhead(const struct model_def *const *ptrs)
{
    char err[400];
    struct sim_core *c =
        sim_core_from_defs(ptrs, NMODELS, "2027-03-15T00:00:00Z", 1, NULL, err, sizeof(err));
    if (c == NULL) {
        fprintf(stderr, "bench: %s\n", err);
        return 1;
    }
    const int64_t ticks = 20000000; /* 200000 simulated seconds */
    int64_t w0 = rth_now_ns(), c0 = rth_thread_cpu_ns();
    for (int64_t i = 0; i < ticks; i++)
        sim_core_tick(c, NULL);
    int64_t w1 = rth_now_ns(), c1 = rth_thread_cpu_ns();
    double per_tick_ns = (double)(c1 - c0) / (double)ticks;
    printf("kernel overhead: %d empty models (8 x 10 ms, 6 x 250 ms, 2 x 2 s)\n", NMODELS);
    printf("  %.1f ns CPU per 10 ms tick, %.0f simulated s per wall s\n", per_tick_ns,
           NS_TO_S(c->t_ns) / NS_TO_S(w1 - w0));
    printf("  share of the 10 ms period budget: %.5f %%\n", per_tick_ns / 1e7 * 100.0);
    sim_core_free(c);
    return 0;
}

static int jitter(const struct model_def *const *ptrs, int seconds)
{
    struct sim *s = calloc(1, sizeof(*s));
    char err[400];
    if (s == NULL || evlog_init(&s->log, NULL, err, sizeof(err)) != 0)
        return 1;
    s->core =
        sim_core_from_defs(ptrs, NMODELS, "2027-03-15T00:00:00Z", 1, &s->log, err, sizeof(err));
    if (s->core == NULL) {
        fprintf(stderr, "bench: %s\n", err);
        return 1;
    }
    sim_sync_init(s);
    s->speed = 1.0;
    s->rt_priority = getenv("ARTSS_NO_RT") != NULL ? 0 : 20;
    pthread_t th;
    pthread_create(&th, NULL, sim_thread_main, s);
    sim_lock(s);
    sim_start(s, NULL, err, sizeof(err));
    sim_unlock(s);
    struct timespec ts = {.tv_sec = seconds, .tv_nsec = 0};
    nanosleep(&ts, NULL);
    sim_lock(s);
    atomic_store(&s->stop, true);
    pthread_cond_signal(&s->wake);
    struct rthealth h = s->health;
    int64_t sim_ns = s->core->t_ns;
    sim_unlock(s);
    pthread_join(th, NULL);
    printf("real-time jitter at 100 Hz over %d s (%llu ticks paced, %s scheduling):\n", seconds,
           (unsigned long long)h.paced, s->rt_active ? "SCHED_FIFO" : "normal");
    printf("  lateness p50 %.1f us, p99 %.1f us, max %.1f us\n",
           (double)rth_percentile_ns(&h, 50) / 1e3, (double)rth_percentile_ns(&h, 99) / 1e3,
           (double)h.max_late_ns / 1e3);
    printf("  late ticks %llu, slips %llu, simulated %.2f s\n", (unsigned long long)h.late,
           (unsigned long long)h.slips, NS_TO_S(sim_ns));
    printf("  CPU load of the simulation thread: %.3f %% (peak 1 s window %.3f %%)\n", h.load_pct,
           h.peak_load_pct);
    printf("  targets: p99 < 1000 us %s, CPU load < 1 %% %s\n",
           rth_percentile_ns(&h, 99) < 1000000 ? "met" : "MISSED",
           h.peak_load_pct < 1.0 ? "met" : "MISSED");
    sim_destroy(s);
    free(s);
    return 0;
}

int main(int argc, char **argv)
{
    int seconds = argc > 1 ? atoi(argv[1]) : 60;
    struct model_def defs[NMODELS];
    const struct model_def *ptrs[NMODELS];
    make_defs(defs, ptrs);
    if (overhead(ptrs) != 0)
        return 1;
    return seconds > 0 ? jitter(ptrs, seconds) : 0;
}

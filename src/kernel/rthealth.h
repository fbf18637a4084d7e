/* Real-time health of the simulation thread: lateness of each tick against its absolute deadline
 * (histogram for p50/p99/max), late ticks, slips, CPU load as a share of the period budget, and
 * the speed achieved. Always on; `status` shows it. Fixed-size, no allocation. */
#ifndef ARTSS_RTHEALTH_H
#define ARTSS_RTHEALTH_H

#include <stdint.h>

/* Lateness histogram: 1 us bins up to 2 ms, then 100 us bins up to 100 ms, then one overflow. */
#define RTH_FINE_BINS   2000
#define RTH_COARSE_BINS 980
#define RTH_BINS        (RTH_FINE_BINS + RTH_COARSE_BINS + 1)

struct rthealth {
    uint64_t ticks;      /* ticks run since the counters were reset */
    uint64_t paced;      /* ticks that waited for a deadline (real-time or scaled speed) */
    uint64_t late;       /* paced ticks whose work ended after the next tick's deadline */
    uint64_t slips;      /* times the pacer gave up catching up and re-anchored */
    int64_t max_late_ns; /* worst wake-up lateness */
    uint32_t hist[RTH_BINS];

    /* One-second windows for load and achieved speed. */
    int64_t win_wall0_ns, win_sim0_ns, win_cpu0_ns;
    double load_pct; /* simulation-thread CPU time over wall time, last full window */
    double speed;    /* simulation seconds per wall second, last full window */
    double peak_load_pct;
};

void rth_reset(struct rthealth *h, int64_t wall_ns, int64_t sim_ns, int64_t cpu_ns);
void rth_lateness(struct rthealth *h, int64_t late_ns);
/* Called after each tick's work, on the simulation thread; closes a window every second of wall
 * time, reading that thread's CPU clock then. */
void rth_after_tick(struct rthealth *h, int64_t wall_ns, int64_t sim_ns);
/* Lateness percentile (0..100) in nanoseconds, from the histogram. */
int64_t rth_percentile_ns(const struct rthealth *h, double pct);

int64_t rth_now_ns(void);        /* CLOCK_MONOTONIC */
int64_t rth_thread_cpu_ns(void); /* CLOCK_THREAD_CPUTIME_ID of the caller */

#endif

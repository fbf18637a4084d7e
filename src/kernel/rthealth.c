/* Lateness histogram, load and achieved-speed windows of the real-time loop. */
#include "kernel/rthealth.h"

#include <string.h>
#include <time.h>

#define WINDOW_NS 1000000000LL

int64_t rth_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

int64_t rth_thread_cpu_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

void rth_reset(struct rthealth *h, int64_t wall_ns, int64_t sim_ns, int64_t cpu_ns)
{
    memset(h, 0, sizeof(*h));
    h->win_wall0_ns = wall_ns;
    h->win_sim0_ns = sim_ns;
    h->win_cpu0_ns = cpu_ns;
}

static int bin_of(int64_t late_ns)
{
    int64_t us = late_ns / 1000;
    if (us < 0)
        us = 0;
    if (us < RTH_FINE_BINS)
        return (int)us;
    int64_t c = (us - RTH_FINE_BINS) / 100;
    if (c < RTH_COARSE_BINS)
        return RTH_FINE_BINS + (int)c;
    return RTH_BINS - 1;
}

/* Upper edge of a bin, in ns: percentiles are reported conservatively. */
static int64_t bin_top_ns(int b)
{
    if (b < RTH_FINE_BINS)
        return ((int64_t)b + 1) * 1000;
    if (b < RTH_BINS - 1)
        return (RTH_FINE_BINS + ((int64_t)(b - RTH_FINE_BINS) + 1) * 100) * 1000;
    return INT64_MAX;
}

void rth_lateness(struct rthealth *h, int64_t late_ns)
{
    h->paced++;
    h->hist[bin_of(late_ns)]++;
    if (late_ns > h->max_late_ns)
        h->max_late_ns = late_ns;
}

void rth_after_tick(struct rthealth *h, int64_t wall_ns, int64_t sim_ns)
{
    h->ticks++;
    int64_t dw = wall_ns - h->win_wall0_ns;
    if (dw < WINDOW_NS)
        return;
    /* The thread's CPU clock is a system call, not a vDSO read: once a window, not per tick. */
    int64_t cpu_ns = rth_thread_cpu_ns();
    h->load_pct = 100.0 * (double)(cpu_ns - h->win_cpu0_ns) / (double)dw;
    h->speed = (double)(sim_ns - h->win_sim0_ns) / (double)dw;
    if (h->load_pct > h->peak_load_pct)
        h->peak_load_pct = h->load_pct;
    h->win_wall0_ns = wall_ns;
    h->win_sim0_ns = sim_ns;
    h->win_cpu0_ns = cpu_ns;
}

int64_t rth_percentile_ns(const struct rthealth *h, double pct)
{
    if (h->paced == 0)
        return 0;
    uint64_t want = (uint64_t)((double)h->paced * pct / 100.0);
    if (want >= h->paced)
        want = h->paced - 1;
    uint64_t seen = 0;
    for (int b = 0; b < RTH_BINS; b++) {
        seen += h->hist[b];
        if (seen > want) {
            int64_t top = bin_top_ns(b);
            return top < h->max_late_ns ? top : h->max_late_ns;
        }
    }
    return h->max_late_ns;
}

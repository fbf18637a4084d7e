/* A fleet: every spacecraft a scenario names, built one core each, stepped on one clock. A tick
 * of the fleet is one tick of every core; with more than one spacecraft the cores are shared out
 * to a pool of worker threads (the sim thread works too) and the tick ends when all are done.
 * Cores share nothing but the event log (which has its own lock), so the order in which workers
 * take them cannot change any spacecraft's run: each is bit-identical to the same spacecraft
 * simulated alone. */
#include "kernel/sim.h"

#include <sched.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define WORKERS_MAX 64
/* Spacecraft per thread below which another thread costs more (its wake-up, some 10 to 50 us on
 * a loaded machine) than it saves: one spacecraft's tick is about half a microsecond. */
#define PER_THREAD_MIN 32

struct sim_workers {
    struct sim *s;
    pthread_mutex_t mu;
    pthread_cond_t go, done;
    uint64_t job;    /* incremented for every tick handed out */
    int busy;        /* workers still on this tick */
    int next_slot;   /* hands each worker its fixed share once */
    int rt_priority; /* the policy the sim thread has now: workers follow it */
    bool quit;
    int n;
    pthread_t th[WORKERS_MAX];
};

struct sim_core **sim_fleet_build(const char *data_dir, const char *scenario,
                                  const struct cfg_overrides *ov, struct evlog *log, int *n,
                                  char *err, size_t errlen)
{
    int count = cfg_fleet_size(data_dir, scenario, err, errlen);
    if (count < 1)
        return NULL;
    struct sim_core **f = calloc((size_t)count, sizeof(*f));
    if (f == NULL) {
        snprintf(err, errlen, "out of memory for a fleet of %d", count);
        return NULL;
    }
    for (int i = 0; i < count; i++) {
        f[i] = sim_core_build_at(data_dir, scenario, i, ov, log, err, errlen);
        if (f[i] == NULL) {
            sim_fleet_free(f, i);
            return NULL;
        }
        /* Every spacecraft runs on the clock of the first: one epoch for the fleet. */
        if (f[i]->epoch.tai1 != f[0]->epoch.tai1 || f[i]->epoch.tai2 != f[0]->epoch.tai2) {
            snprintf(err, errlen, "fleet: spacecraft %s has another epoch than %s",
                     f[i]->cfg.sc_name, f[0]->cfg.sc_name);
            sim_fleet_free(f, i + 1);
            return NULL;
        }
    }
    if (sim_share_check(f, count, err, errlen) != 0) {
        sim_fleet_free(f, count);
        return NULL;
    }
    *n = count;
    return f;
}

void sim_fleet_free(struct sim_core **fleet, int n)
{
    if (fleet == NULL)
        return;
    for (int i = 0; i < n; i++)
        sim_core_free(fleet[i]);
    free(fleet);
}

int sim_fleet_find(const struct sim *s, const char *name)
{
    for (int i = 0; i < sim_fleet_count(s); i++)
        if (strcmp(sim_sc(s, i)->cfg.sc_name, name) == 0)
            return i;
    return -1;
}

/* One spacecraft's tick: its models, its TM/TC, and the kernel's entries in its pool. */
static void tick_one(struct sim *s, struct sim_core *c)
{
    sim_core_tick(c, &s->log);
    if (c->tick % 25 == 0) {
        pool_put(&c->pool, c->kio.speed, s->health.speed, c->t_ns);
        pool_put(&c->pool, c->kio.load, s->health.load_pct, c->t_ns);
    }
}

/* Thread SLOT of the sim thread (slot 0) and the workers always steps the same contiguous share
 * of the fleet: a spacecraft's state then stays in one processor's cache from tick to tick. */
static void take_cores(struct sim_workers *w, int slot)
{
    struct sim *s = w->s;
    int threads = w->n + 1;
    int from = (int)((int64_t)s->nfleet * slot / threads);
    int to = (int)((int64_t)s->nfleet * (slot + 1) / threads);
    for (int i = from; i < to; i++)
        tick_one(s, s->fleet[i]);
}

static void follow_policy(int want, int *have)
{
    if (want == *have)
        return;
    /* Refused or not, do not retry each tick: the sim thread has asked first and logged a refusal
     * (and then dropped its own priority, which the workers follow). */
    struct sched_param sp = {.sched_priority = want};
    pthread_setschedparam(pthread_self(), want > 0 ? SCHED_FIFO : SCHED_OTHER, &sp);
    *have = want;
}

static void *worker_main(void *arg)
{
    struct sim_workers *w = arg;
    /* A worker takes no signal: sim_init starts the workers before artss blocks SIGINT and
     * SIGTERM for its signalfd, and a SIGTERM the kernel gave a worker with it unblocked ended
     * the process (killed by the signal, not the orderly exit 0). */
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, NULL);
    uint64_t seen = 0;
    int prio = 0;
    pthread_mutex_lock(&w->mu);
    int slot = ++w->next_slot;
    for (;;) {
        while (w->job == seen && !w->quit)
            pthread_cond_wait(&w->go, &w->mu);
        if (w->quit)
            break;
        seen = w->job;
        int want = w->rt_priority;
        pthread_mutex_unlock(&w->mu);
        follow_policy(want, &prio);
        take_cores(w, slot);
        pthread_mutex_lock(&w->mu);
        if (--w->busy == 0)
            pthread_cond_signal(&w->done);
    }
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

void sim_fleet_tick(struct sim *s)
{
    struct sim_workers *w = s->workers;
    if (w == NULL) {
        for (int i = 0; i < sim_fleet_count(s); i++)
            tick_one(s, sim_sc(s, i));
        return;
    }
    pthread_mutex_lock(&w->mu);
    w->busy = w->n;
    w->rt_priority = s->rt_active ? s->rt_priority : 0;
    w->job++;
    pthread_cond_broadcast(&w->go);
    pthread_mutex_unlock(&w->mu);
    take_cores(w, 0);
    pthread_mutex_lock(&w->mu);
    while (w->busy > 0)
        pthread_cond_wait(&w->done, &w->mu);
    pthread_mutex_unlock(&w->mu);
}

static int workers_wanted(const struct sim *s)
{
    if (s->nfleet <= 1)
        return 0;
    int n = s->nworkers_asked;
    if (n < 0) { /* as many as further processors, when each would have enough to do */
        long cpus = sysconf(_SC_NPROCESSORS_ONLN);
        n = cpus > 1 ? (int)cpus - 1 : 0;
        int useful = s->nfleet / PER_THREAD_MIN - 1;
        if (n > useful)
            n = useful > 0 ? useful : 0;
    }
    if (n > s->nfleet - 1) /* asked for: at least one spacecraft each */
        n = s->nfleet - 1;
    return n > WORKERS_MAX ? WORKERS_MAX : n;
}

int sim_workers_count(const struct sim *s)
{
    return s->workers != NULL ? s->workers->n : 0;
}

void sim_workers_stop(struct sim *s)
{
    struct sim_workers *w = s->workers;
    if (w == NULL)
        return;
    pthread_mutex_lock(&w->mu);
    w->quit = true;
    pthread_cond_broadcast(&w->go);
    pthread_mutex_unlock(&w->mu);
    for (int i = 0; i < w->n; i++)
        pthread_join(w->th[i], NULL);
    pthread_cond_destroy(&w->go);
    pthread_cond_destroy(&w->done);
    pthread_mutex_destroy(&w->mu);
    free(w);
    s->workers = NULL;
}

int sim_workers_setup(struct sim *s, char *err, size_t errlen)
{
    int want = workers_wanted(s);
    if (sim_workers_count(s) == want)
        return 0;
    sim_workers_stop(s);
    if (want == 0)
        return 0;
    struct sim_workers *w = calloc(1, sizeof(*w));
    if (w == NULL) {
        snprintf(err, errlen, "out of memory for the worker threads");
        return -1;
    }
    w->s = s;
    pthread_mutex_init(&w->mu, NULL);
    pthread_cond_init(&w->go, NULL);
    pthread_cond_init(&w->done, NULL);
    for (; w->n < want; w->n++) {
        if (pthread_create(&w->th[w->n], NULL, worker_main, w) != 0) {
            snprintf(err, errlen, "cannot start worker thread %d of %d", w->n + 1, want);
            s->workers = w;
            sim_workers_stop(s);
            return -1;
        }
    }
    s->workers = w;
    return 0;
}

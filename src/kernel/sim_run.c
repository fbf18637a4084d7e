/* Run control and the real-time loop: pacing with absolute deadlines on CLOCK_MONOTONIC, pause and
 * continue, speed changes, handing the lock to command threads between ticks, and health. */
#include "kernel/sim.h"
#include "util/fconf.h"

#include <errno.h>
#include <sched.h>
#include <stdio.h>
#include <string.h>
#include <sys/prctl.h>

/* Further behind than this and the pacer stops trying to catch up: it re-anchors and counts a
 * slip, so that a stall (a debugger, a suspended VM) never turns into a burst of ticks. */
#define SLIP_NS 200000000LL

const char *sim_state_name(enum sim_state st)
{
    switch (st) {
    case SIM_READY:
        return "ready";
    case SIM_RUNNING:
        return "running";
    case SIM_PAUSED:
        return "paused";
    }
    return "?";
}

int sim_init(struct sim *s, const char *data_dir, const char *scenario, const char *log_path,
             char *err, size_t errlen)
{
    return sim_init_over(s, data_dir, scenario, NULL, log_path, err, errlen);
}

int sim_init_over(struct sim *s, const char *data_dir, const char *scenario,
                  const struct cfg_overrides *ov, const char *log_path, char *err, size_t errlen)
{
    memset(s, 0, sizeof(*s));
    snprintf(s->data_dir, sizeof(s->data_dir), "%s", data_dir);
    if (ov != NULL)
        s->start_ov = *ov;
    if (fconf_root(".", s->files_dir, sizeof(s->files_dir), err, errlen) != 0)
        return -1;
    if (evlog_init(&s->log, log_path, err, errlen) != 0)
        return -1;
    s->nworkers_asked = -1;
    s->fleet = sim_fleet_build(data_dir, scenario, ov, &s->log, &s->nfleet, err, errlen);
    if (s->fleet == NULL) {
        evlog_close(&s->log);
        return -1;
    }
    s->core = s->fleet[0];
    snprintf(s->start_scenario, sizeof(s->start_scenario), "%s", s->core->cfg.scenario_path);
    s->log.epoch = &s->core->epoch;
    sim_sync_init(s);
    s->speed = s->core->cfg.speed;
    s->state = SIM_READY;
    rth_reset(&s->health, rth_now_ns(), 0, 0);
    if (sim_workers_setup(s, err, errlen) != 0) {
        sim_destroy(s);
        return -1;
    }
    return 0;
}

void sim_destroy(struct sim *s)
{
    sim_workers_stop(s);
    evlog_close(&s->log);
    if (s->fleet != NULL)
        sim_fleet_free(s->fleet, s->nfleet);
    else /* a core a test set by hand */
        sim_core_free(s->core);
    s->fleet = NULL;
    s->nfleet = 0;
    s->core = NULL;
    pthread_cond_destroy(&s->wake);
    pthread_mutex_destroy(&s->mu);
}

void sim_sync_init(struct sim *s)
{
    /* Priority inheritance: a normal-priority thread (the I/O thread running a command, the
     * console) that holds the lock when the real-time sim thread wants it runs at the sim
     * thread's priority until it lets go. Without it, any other program on the machine could
     * preempt that thread in the middle of a command and hold the sim thread, and its tick,
     * for as long as the scheduler pleases. */
    pthread_mutexattr_t ma;
    pthread_mutexattr_init(&ma);
    pthread_mutexattr_setprotocol(&ma, PTHREAD_PRIO_INHERIT);
    pthread_mutex_init(&s->mu, &ma);
    pthread_mutexattr_destroy(&ma);
    pthread_condattr_t ca;
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_cond_init(&s->wake, &ca);
    pthread_condattr_destroy(&ca);
}

void sim_lock(struct sim *s)
{
    atomic_fetch_add(&s->waiters, 1);
    pthread_mutex_lock(&s->mu);
    atomic_fetch_sub(&s->waiters, 1);
}

void sim_unlock(struct sim *s)
{
    pthread_mutex_unlock(&s->mu);
}

static void anchor(struct sim *s)
{
    s->anchor_wall_ns = rth_now_ns();
    s->anchor_sim_ns = s->core->t_ns;
}

static void reset_health(struct sim *s)
{
    rth_reset(&s->health, rth_now_ns(), s->core->t_ns, rth_thread_cpu_ns());
}

int sim_start(struct sim *s, const char *user, char *err, size_t errlen)
{
    if (s->state != SIM_READY) {
        snprintf(err, errlen, "start: the simulation is already %s (use 'init' to start over%s)",
                 sim_state_name(s->state), s->state == SIM_PAUSED ? ", 'continue' to resume" : "");
        return -1;
    }
    s->state = SIM_RUNNING;
    anchor(s);
    s->health.win_wall0_ns = s->anchor_wall_ns;
    s->health.win_sim0_ns = s->core->t_ns;
    if (s->speed == 0)
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", user,
                  "simulation started (speed max)");
    else
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", user, "simulation started (speed %g)",
                  s->speed);
    pthread_cond_signal(&s->wake);
    return 0;
}

int sim_pause(struct sim *s, const char *user, char *err, size_t errlen)
{
    if (s->state != SIM_RUNNING) {
        snprintf(err, errlen, "pause: the simulation is %s, not running", sim_state_name(s->state));
        return -1;
    }
    s->state = SIM_PAUSED;
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", user, "simulation paused");
    pthread_cond_signal(&s->wake);
    return 0;
}

int sim_continue(struct sim *s, const char *user, char *err, size_t errlen)
{
    if (s->state != SIM_PAUSED) {
        snprintf(err, errlen, "continue: the simulation is %s, not paused%s",
                 sim_state_name(s->state), s->state == SIM_READY ? " (use 'start')" : "");
        return -1;
    }
    s->state = SIM_RUNNING;
    anchor(s);
    /* The paused interval belongs to no window. */
    s->health.win_wall0_ns = s->anchor_wall_ns;
    s->health.win_sim0_ns = s->core->t_ns;
    s->health.win_cpu0_ns = -1; /* re-read by the sim thread at its next tick */
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", user, "simulation continued");
    pthread_cond_signal(&s->wake);
    return 0;
}

int sim_set_speed(struct sim *s, double speed, const char *user)
{
    s->speed = speed;
    anchor(s);
    if (speed == 0)
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", user,
                  "speed set to max (as fast as possible)");
    else
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", user, "speed set to %gx", speed);
    pthread_cond_signal(&s->wake);
    return 0;
}

static void adopt(struct sim *s, struct sim_core *fresh, const char *user)
{
    s->core = fresh;
    s->generation++;
    s->log.epoch = &fresh->epoch;
    s->state = SIM_READY;
    s->speed = fresh->cfg.speed;
    reset_health(s);
    s->health.win_cpu0_ns = -1;
    if (s->nfleet > 1)
        evlog_add(&s->log, 0, EV_INFO, "kernel", user, "initialised: scenario %s, fleet of %d",
                  fresh->cfg.scen->name, s->nfleet);
    else
        evlog_add(&s->log, 0, EV_INFO, "kernel", user, "initialised: scenario %s, spacecraft %s",
                  fresh->cfg.scen->name, fresh->cfg.sc->name);
    pthread_cond_signal(&s->wake);
}

struct sim_core *sim_replace_core(struct sim *s, struct sim_core *fresh, const char *user)
{
    /* The old fleet's other spacecraft go with it: a single core replaces the whole fleet. */
    if (s->fleet == NULL) { /* a core a test set by hand */
        struct sim_core *was = s->core;
        adopt(s, fresh, user);
        return was;
    }
    struct sim_core *old = s->fleet[0];
    for (int i = 1; i < s->nfleet; i++)
        sim_core_free(s->fleet[i]);
    s->fleet[0] = fresh;
    s->nfleet = 1;
    char err[200];
    sim_workers_setup(s, err, sizeof(err)); /* stops them: one core needs none */
    adopt(s, fresh, user);
    return old;
}

void sim_replace_fleet(struct sim *s, struct sim_core **fresh, int n, const char *user,
                       struct sim_core ***old, int *oldn)
{
    *old = s->fleet;
    *oldn = s->nfleet;
    s->fleet = fresh;
    s->nfleet = n;
    char err[200];
    if (sim_workers_setup(s, err, sizeof(err)) != 0)
        evlog_add(&s->log, 0, EV_WARNING, "kernel", user, "%s: stepping the fleet on one thread",
                  err);
    adopt(s, fresh[0], user);
}

/* One tick's work, with health bookkeeping. Lock held. */
static void run_tick(struct sim *s)
{
    if (s->health.win_cpu0_ns < 0)
        s->health.win_cpu0_ns = rth_thread_cpu_ns();
    sim_fleet_tick(s);
    if (s->tick_hook != NULL)
        s->tick_hook(s);
    rth_after_tick(&s->health, rth_now_ns(), s->core->t_ns);
}

/* Lets a waiting command thread take the lock between two ticks. */
static void hand_over(struct sim *s)
{
    if (atomic_load(&s->waiters) == 0)
        return;
    pthread_mutex_unlock(&s->mu);
    while (atomic_load(&s->waiters) > 0)
        sched_yield();
    pthread_mutex_lock(&s->mu);
}

static struct timespec to_ts(int64_t ns)
{
    struct timespec ts = {.tv_sec = (time_t)(ns / 1000000000LL),
                          .tv_nsec = (long)(ns % 1000000000LL)};
    return ts;
}

/* Waits for the next tick's deadline (or a signal). Returns true when the tick is due now. */
static bool wait_deadline(struct sim *s)
{
    int64_t next_sim = s->core->t_ns + MODEL_TICK_NS;
    int64_t deadline =
        s->anchor_wall_ns + (int64_t)((double)(next_sim - s->anchor_sim_ns) / s->speed);
    int64_t now = rth_now_ns();
    if (now < deadline) {
        struct timespec ts = to_ts(deadline);
        pthread_cond_timedwait(&s->wake, &s->mu, &ts);
        if (s->state != SIM_RUNNING || atomic_load(&s->stop) || s->speed == 0)
            return false;
        /* Woken early by a signal (a command changed something): recompute. */
        next_sim = s->core->t_ns + MODEL_TICK_NS;
        deadline = s->anchor_wall_ns + (int64_t)((double)(next_sim - s->anchor_sim_ns) / s->speed);
        now = rth_now_ns();
        if (now < deadline)
            return false;
    }
    int64_t late = now - deadline;
    if (late > SLIP_NS) {
        s->health.slips++;
        anchor(s);
        s->anchor_wall_ns -= (int64_t)((double)MODEL_TICK_NS / s->speed);
        late = 0;
    }
    rth_lateness(&s->health, late);
    /* Late tick: this tick's work will end after the next deadline. */
    s->health.late += late > (int64_t)((double)MODEL_TICK_NS / s->speed);
    return true;
}

/* While paced, the sim thread asks for a real-time (SCHED_FIFO) priority so that other programs
 * on the machine cannot delay its wake-ups; as fast as possible it drops back to the normal
 * policy, because a real-time thread that never sleeps would starve the I/O thread. */
static void set_policy(struct sim *s)
{
    bool want = s->rt_priority > 0 && s->speed > 0;
    if (want == s->rt_active)
        return;
    struct sched_param sp = {.sched_priority = want ? s->rt_priority : 0};
    int rc = pthread_setschedparam(pthread_self(), want ? SCHED_FIFO : SCHED_OTHER, &sp);
    if (rc == 0) {
        s->rt_active = want;
    } else if (want) {
        evlog_add(&s->log, s->core->t_ns, EV_WARNING, "kernel", NULL,
                  "real-time priority %d refused (%s): running with normal priority",
                  s->rt_priority, strerror(rc));
        s->rt_priority = 0;
    }
}

void *sim_thread_main(void *arg)
{
    struct sim *s = arg;
    /* Ask the kernel for exact wake-ups instead of its default 50 us timer slack. */
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    pthread_mutex_lock(&s->mu);
    s->health.win_cpu0_ns = rth_thread_cpu_ns();
    while (!atomic_load(&s->stop)) {
        set_policy(s);
        if (s->state != SIM_RUNNING) {
            pthread_cond_wait(&s->wake, &s->mu);
            continue;
        }
        if (s->speed > 0 && !wait_deadline(s))
            continue;
        run_tick(s);
        hand_over(s);
    }
    pthread_mutex_unlock(&s->mu);
    return NULL;
}

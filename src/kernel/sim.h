/* The simulator context: the one object that holds everything (no globals). A sim owns a core
 * (one spacecraft instance built from a scenario: its models, their state, the pool, the clock)
 * plus the run control (state, speed, pacing, real-time health) and the event log. `init`
 * builds a new core beside the old one and swaps it in only when it is complete. */
#ifndef ARTSS_SIM_H
#define ARTSS_SIM_H

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>

#include "config/cfg.h"
#include "kernel/evlog.h"
#include "kernel/model.h"
#include "kernel/pool.h"
#include "kernel/rthealth.h"
#include "kernel/simtime.h"

#define SIM_MAX_MODELS CFG_MAX_MODELS

struct sim_model {
    const struct model_def *def;
    void *params; /* owned by cfg (libcyaml) or by the core when the model has no section */
    bool params_owned;
    void *init;
    bool init_owned;
    void *state; /* inside core->state_arena */
    void *io;
    int64_t period_ticks;
    uint64_t seed;
    bool prepared;
    uint64_t runs;
    int64_t cpu_ns; /* measured only when profiling is on (bench) */
};

/* Pool entries the kernel itself writes, every 250 ms of simulation time. */
struct sim_kernel_io {
    pool_id time_s, speed, load, ticks;
};

struct tms;
struct ops;
struct sim_workers;

struct sim_core {
    struct cfg cfg;
    struct tms *tms; /* the TM/TC service; NULL for a spacecraft without databases */
    struct simtime_epoch epoch;
    struct pool pool;
    int nmodels;
    struct sim_model models[SIM_MAX_MODELS];
    unsigned char *state_arena;
    size_t state_bytes;
    struct sim_kernel_io kio;
    int64_t tick;  /* ticks run since the epoch */
    int64_t t_ns;  /* = tick * MODEL_TICK_NS */
    int64_t phase; /* schedule phase in ticks, from cfg.phase_ms */
    /* A model's state failed its check (sim_core_tick): the spacecraft's models and TM/TC no
     * longer run, its clock keeps the fleet's time. A restore of a good state clears it. */
    bool halted;
    int halt_model; /* the model whose state failed, when halted */
};

/* Every model's state is checked (model_def.state_ok) once per this many ticks (1 s). */
#define SIM_HEALTH_TICKS 100

/* Whether work of period PERIOD ticks (a model's step, a TM frame) falls on this tick. A fleet
 * member's phase shifts its whole schedule, so its models keep their order and their periods
 * relative to each other: it runs as it would alone with the same configuration. */
static inline bool sim_core_due(const struct sim_core *c, int64_t period)
{
    return (c->tick + c->phase) % period == 0;
}

enum sim_state { SIM_READY, SIM_RUNNING, SIM_PAUSED };

struct sim {
    pthread_mutex_t mu;  /* guards everything below; held by the sim thread while it ticks */
    pthread_cond_t wake; /* CLOCK_MONOTONIC; signalled on state or speed changes */
    atomic_int waiters;  /* other threads waiting for mu: the sim thread yields to them */
    atomic_bool stop;

    /* The spacecraft: fleet[0..nfleet-1], all on one clock (one tick steps them all). `core` is
     * fleet[0] except while a command runs for another spacecraft: ctl points it at that one for
     * the command's duration, with the lock held, so every command addresses one spacecraft. */
    struct sim_core *core;
    struct sim_core **fleet;
    int nfleet;
    struct sim_workers *workers; /* NULL: one spacecraft, stepped on the sim thread alone */
    int fleet_min;               /* spacecraft that links serve: init keeps at least this many */
    int nworkers_asked;          /* threads besides the sim thread; -1 = one per further core */
    uint64_t generation;         /* incremented each time init replaces the core */
    char data_dir[CFG_PATH_MAX];
    /* The command line's scenario and its --set overrides: `init` of that scenario applies them
     * again, so a reset gives the configuration the simulator was started with. */
    char start_scenario[CFG_PATH_MAX + 32]; /* as cfg.scenario_path */
    struct cfg_overrides start_ov;
    /* The file directory: what save, restore, event load and record may name (util/fconf.h).
     * The working directory at start unless --files says otherwise. */
    char files_dir[CFG_PATH_MAX];
    enum sim_state state;
    double speed; /* asked: 0 = as fast as possible */

    /* Pacing: tick deadlines are anchor_wall + (t - anchor_sim) / speed on CLOCK_MONOTONIC. */
    int64_t anchor_wall_ns, anchor_sim_ns;
    struct rthealth health;
    int rt_priority; /* SCHED_FIFO priority while paced; 0 = normal scheduling */
    bool rt_active;

    struct evlog log;

    /* Operations features (src/ops): called on the sim thread after every tick, lock held. */
    void (*tick_hook)(struct sim *s);
    struct ops *ops;
};

/* Builds a core from SCENARIO (path or name). Returns NULL with the reason in err. */
struct sim_core *sim_core_build(const char *data_dir, const char *scenario, struct evlog *log,
                                char *err, size_t errlen);
/* The same for the MEMBER-th spacecraft of a fleet scenario (sim_core_build is member 0), with
 * the configuration overrides OV (campaign runs, artss --set: config/cfg.h; NULL for none). */
struct sim_core *sim_core_build_at(const char *data_dir, const char *scenario, int member,
                                   const struct cfg_overrides *ov, struct evlog *log, char *err,
                                   size_t errlen);
void sim_core_free(struct sim_core *c);

/* Every spacecraft SCENARIO names, in a new array of *n cores (sim_fleet_free), each with the
 * overrides OV (may be NULL). NULL with the reason in err: one spacecraft that does not load
 * loads none. */
struct sim_core **sim_fleet_build(const char *data_dir, const char *scenario,
                                  const struct cfg_overrides *ov, struct evlog *log, int *n,
                                  char *err, size_t errlen);
void sim_fleet_free(struct sim_core **fleet, int n);
/* The spacecraft sharing a TTC port (cfg.shared_port) can be told apart on it and speak one link
 * (sim_share.c). 0, or -1 with "file:line: field: reason". */
int sim_share_check(struct sim_core **fleet, int n, char *err, size_t errlen);
/* The name C's log lines carry: its fleet name in a fleet, NULL for a spacecraft alone (whose
 * lines are as they always were). */
static inline const char *sim_core_log_name(const struct sim_core *c)
{
    return c->cfg.scen != NULL && c->cfg.scen->fleet != NULL ? c->cfg.sc_name : NULL;
}
/* Spacecraft K of the fleet. A sim whose core a test set by hand (no fleet) is a fleet of one. */
static inline struct sim_core *sim_sc(const struct sim *s, int k)
{
    return s->fleet != NULL ? s->fleet[k] : s->core;
}
static inline int sim_fleet_count(const struct sim *s)
{
    return s->fleet != NULL ? s->nfleet : 1;
}
/* The spacecraft called NAME (its fleet name), or -1. */
int sim_fleet_find(const struct sim *s, const char *name);
/* Swaps in a fleet from sim_fleet_build (lock held); the old one comes back in *old, *oldn. */
void sim_replace_fleet(struct sim *s, struct sim_core **fresh, int n, const char *user,
                       struct sim_core ***old, int *oldn);
/* Runs one tick of every spacecraft: on the sim thread alone, or spread over the workers. */
void sim_fleet_tick(struct sim *s);
/* Starts or stops the worker threads to suit the fleet (lock held, sim thread not ticking). */
int sim_workers_setup(struct sim *s, char *err, size_t errlen);
void sim_workers_stop(struct sim *s);
int sim_workers_count(const struct sim *s);
/* A core of the given models with zeroed parameters and initial conditions and no files behind
 * it: for unit tests and benchmarks of the kernel itself. */
struct sim_core *sim_core_from_defs(const struct model_def *const *defs, int n, const char *epoch,
                                    uint64_t seed, struct evlog *log, char *err, size_t errlen);

/* Advances the core by one base tick and runs every model that is due, in registry order. Once a
 * simulated second it checks every model's state: one that is no longer a state the model can run
 * from (a number gone NaN or infinite, a mode out of range) halts this spacecraft only, with an
 * error in the log; a halted core only advances its clock. */
void sim_core_tick(struct sim_core *c, struct evlog *log);

int sim_init(struct sim *s, const char *data_dir, const char *scenario, const char *log_path,
             char *err, size_t errlen);
int sim_init_over(struct sim *s, const char *data_dir, const char *scenario,
                  const struct cfg_overrides *ov, const char *log_path, char *err, size_t errlen);
void sim_destroy(struct sim *s);

/* Sets up the lock (with priority inheritance) and the wake-up condition (CLOCK_MONOTONIC) of a
 * sim that sim_init did not build. */
void sim_sync_init(struct sim *s);
/* Lock for threads other than the sim thread: the sim thread hands over between ticks. */
void sim_lock(struct sim *s);
void sim_unlock(struct sim *s);

/* Run control, called with the lock held. They return 0, or -1 with a reason in err. */
int sim_start(struct sim *s, const char *user, char *err, size_t errlen);
int sim_pause(struct sim *s, const char *user, char *err, size_t errlen);
int sim_continue(struct sim *s, const char *user, char *err, size_t errlen);
int sim_set_speed(struct sim *s, double speed, const char *user);
/* Swaps in a core built (without the lock) by sim_core_build; the old core is returned to free. */
struct sim_core *sim_replace_core(struct sim *s, struct sim_core *fresh, const char *user);

/* The real-time loop of the sim thread; returns when stop is set. */
void *sim_thread_main(void *arg);

const char *sim_state_name(enum sim_state st);

#endif

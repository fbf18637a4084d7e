/* The model interface (DESIGN.md section 4). A model is a plain-data state struct plus functions of
 * (state, parameters, bound pool entries, time). The kernel owns all memory; a model never
 * allocates, never touches sockets, and exchanges data only through the pool and commands.
 *
 * Life of a model instance:
 *   1. its parameters are loaded from spacecraft.yaml section <name> (libcyaml schema below),
 *      checked by check_params(), and completed by prepare() (auxiliary data files);
 *   2. setup() declares the pool entries it writes and binds those it reads, by name;
 *   3. reset() sets its initial state from its parameters and the scenario's initial conditions;
 *   4. step() runs every period_ns of simulation time, in registry order within a tick;
 *   5. command() and anomaly() are called between ticks when a telecommand or an instructor asks.
 */
#ifndef ARTSS_MODEL_H
#define ARTSS_MODEL_H

#include <cyaml/cyaml.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "kernel/pool.h"
#include "kernel/simtime.h"

struct evlog;
struct model_setup;

/* What a model sees while it runs. */
struct model_ctx {
    int64_t t_ns;                     /* simulation time at the end of this step */
    int64_t dt_ns;                    /* the model's period (the step length) */
    struct pool *pool;                /* read inputs, write outputs */
    const struct simtime_epoch *time; /* the scenario epoch, for UTC/TAI/TT/UT1 conversions */
    struct evlog *log;                /* for events a real operator would see (evlog.h) */
    const char *sc; /* a fleet member's name (its lines start "NAME: "), or NULL */
    uint64_t seed;  /* scenario seed mixed with the model's index (reset only) */
};

/* A telecommand routed to the model. handler is the index into model_def.commands that the
 * telecommand database named; value is the calibrated data word, raw the data word as sent. */
struct model_cmd {
    int handler;
    double value;
    uint32_t raw;
    const char *mnemonic;
};

struct model_anomaly_param {
    const char *name;
    const char *unit;
    double def, min, max;
};

struct model_anomaly {
    const char *name; /* e.g. "wheel_failure" */
    const char *description;
    const struct model_anomaly_param *params;
    int nparams;
};

struct model_def {
    const char *name;  /* lower case; the spacecraft.yaml section and the log source */
    const char *title; /* one line for `help` and docs */
    int64_t period_ns; /* a multiple of the 10 ms base tick */

    /* Parameters: a mapping in spacecraft.yaml under `name`. */
    size_t params_size;
    const cyaml_schema_field_t *params_fields; /* NULL: the model takes no parameters */
    /* Semantic checks beyond the schema. On error fill field (dotted path inside the section, e.g.
     * "inertia.xx") and why, and return -1; the loader adds file and line. */
    int (*check_params)(const void *params, char *field, size_t fieldlen, char *why, size_t whylen);
    /* Optional, start-up only: loads auxiliary data the parameters name (coefficient tables ...)
     * into the model's own memory. data_dir is the data/ directory; paths in parameters are
     * relative to it. May allocate; what it allocates is freed by release(). */
    int (*prepare)(void *params, const char *data_dir, char *err, size_t errlen);
    void (*release)(void *params);

    /* Initial conditions: a mapping in the scenario under `initial.<name>`, optional there. */
    size_t init_size;
    const cyaml_schema_field_t *init_fields;

    size_t state_size; /* plain data, no pointers: saved and restored as bytes */
    /* Optional: whether STATE (from a snapshot file, not yet in use) is one the model can run from:
     * numbers finite, modes and indices in range. 0, or -1 with the reason in why. */
    int (*state_ok)(const void *state, const void *params, char *why, size_t whylen);
    /* Optional: the simulation time [s] STATE was last stepped to. A snapshot's must match its
     * time: a state far behind it would be caught up in one step, which stalls the clock. */
    double (*state_time_s)(const void *state);
    size_t io_size; /* the model's bound pool ids; filled by setup(), constant afterwards */

    int (*setup)(void *io, const void *params, struct model_setup *s);
    /* init may be NULL when the scenario gives none (then it points to zeroed memory). */
    int (*reset)(void *state, const void *params, const void *init, const void *io,
                 const struct model_ctx *ctx, char *err, size_t errlen);
    void (*step)(void *state, const void *params, const void *io, const struct model_ctx *ctx);

    /* Telecommand handlers this model owns, by name (the TC database refers to them). */
    const char *const *commands;
    int ncommands;
    int (*command)(void *state, const void *params, const void *io, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen);

    const struct model_anomaly *anomalies;
    int nanomalies;
    int (*anomaly)(void *state, const void *params, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen);
};

/* Used inside setup(): declare an output (creates the pool entry) or bind an input (resolved after
 * every model has declared its outputs; a missing name stops start-up with an error naming the
 * model and the entry). Both return 0, or -1 after recording the reason. */
int model_out(struct model_setup *s, pool_id *id, const char *name, const char *unit);
int model_in(struct model_setup *s, pool_id *id, const char *name);

/* The kernel's base tick. */
#define MODEL_TICK_NS 10000000LL
#define MS_TO_NS(ms)  ((int64_t)(ms)*1000000LL)
#define NS_TO_S(ns)   ((double)(ns)*1e-9)

#endif

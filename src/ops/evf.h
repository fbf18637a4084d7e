/* Event files: a line-based script of control-language commands with time tags, waits on
 * conditions and expectations (docs/event-files.md is the user's reference). evf_load() reads and
 * checks the whole file (and its includes) before anything runs; evf_tick() runs the due lines on
 * the simulation thread at a tick boundary, with the simulator lock held, through cl_parse and
 * ctl_exec like the control port. */
#ifndef ARTSS_EVF_H
#define ARTSS_EVF_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "kernel/pool.h"

struct sim;
struct sim_core;
struct simtime_epoch;
struct cl_cmd;

#define EVF_COND_NODES 24
#define EVF_MAX_FILES  32
#define EVF_MAX_DEPTH  8
#define EVF_MAX_LINES  20000
#define EVF_PENDING    64         /* expectations with 'within' checked at the same time */
#define EVF_MAX_BYTES  (4u << 20) /* one event file: 20,000 lines of 200 bytes */

enum evf_cmp { EVF_LT, EVF_LE, EVF_GT, EVF_GE, EVF_EQ, EVF_NE };
enum evf_node_kind { EVF_N_CMP, EVF_N_AND, EVF_N_OR, EVF_N_NOT };

#define EVF_SC_FIRST   (-1) /* an entry without a prefix: the first spacecraft's pool */
#define EVF_SC_UNBOUND (-2) /* NAME:ENTRY not yet looked up in the fleet (evf_bind_fleet) */

struct evf_operand {
    pool_id id; /* >= 0: a pool entry (its reported engineering value); < 0: the number */
    int sc;     /* whose pool id is in: EVF_SC_FIRST, or a fleet index (NAME:ENTRY) */
    double num;
};

struct evf_node {
    enum evf_node_kind kind;
    enum evf_cmp cmp;
    struct evf_operand lhs, rhs;
    int a, b; /* operand nodes of AND / OR (a, b) and NOT (a) */
};

/* A condition over pool entries, resolved to pool ids when the file is loaded. */
struct evf_cond {
    int n;
    struct evf_node node[EVF_COND_NODES]; /* the root is node[n - 1] */
};

/* Parses TEXT against POOL (the first spacecraft's) and, for entries a spacecraft prefix names
 * (NAME:ENTRY), the fleet of S; with S NULL those stay EVF_SC_UNBOUND (*prefixed says whether
 * there are any; may be NULL). Returns 0, or -1 with the reason in why. */
int evf_cond_parse(const char *text, const struct pool *pool, const struct sim *s,
                   struct evf_cond *c, bool *prefixed, char *why, size_t whylen);
/* Conditions read POOL for entries without a prefix, the fleet of S for NAME:ENTRY (S may be
 * NULL when C has none). An unbound entry satisfies no comparison. */
bool evf_cond_eval(const struct evf_cond *c, const struct pool *pool, const struct sim *s);
/* The names and values of the entries C reads ("FDM.ROLL=0.012 C3:TC.ACC_COUNT=2"), for reports.
 * evf_cond_values_max() is the longest that text can be for C: a buffer of that size never
 * cuts it. */
void evf_cond_values(const struct evf_cond *c, const struct pool *pool, const struct sim *s,
                     char *buf, size_t len);
size_t evf_cond_values_max(const struct evf_cond *c, const struct pool *pool);
/* True when an entry C reads was written at or after T_NS (so the condition may have changed). */
bool evf_cond_touched(const struct evf_cond *c, const struct pool *pool, const struct sim *s,
                      int64_t t_ns);

enum evf_kind { EVF_CMD, EVF_WAIT, EVF_EXPECT };
enum evf_tag { EVF_NEXT, EVF_AFTER_PREV, EVF_FROM_START, EVF_ABS };
enum evf_result { EVF_NOT_RUN, EVF_RUNNING, EVF_PASS, EVF_FAIL };

struct evf_line {
    int file; /* index into evf_prog.files */
    int lineno;
    enum evf_tag tag;
    int64_t tag_ns; /* the offset (AFTER_PREV, FROM_START) or the simulation time (ABS) */
    enum evf_kind kind;
    char *text;         /* the command, or the condition of a wait/expect */
    char *cond_text;    /* a condition with spacecraft prefixes, for evf_bind_fleet; or NULL */
    int64_t timeout_ns; /* wait 'timeout' / expect 'within'; -1: none */
    struct evf_cond cond;
    /* Outcome. msg is allocated when the file is loaded for checks (as long as their report
     * can be, so that it is never cut), when the line runs for commands. */
    enum evf_result result;
    int64_t t_done_ns;
    char *msg;
    size_t msg_cap;
};

struct evf_prog {
    char files[EVF_MAX_FILES][256];
    int nfiles;
    struct evf_line *line;
    int n, cap;
};

/* Reads PATH and its includes (inside the file directory ROOT, util/fconf.h) and checks every line:
 * syntax, time tags, that every command parses and may run from an event file, that every condition
 * names existing pool entries. Returns a program to free with evf_free, or NULL with "file:line:
 * reason" in err. */
struct evf_prog *evf_load(const char *root, const char *path, const struct pool *pool,
                          const struct simtime_epoch *epoch, char *err, size_t errlen);
/* Checks every command of P against CORE: the pool entries, telecommands (with their values),
 * anomalies (with their parameters), dwell parameters and recording profiles it names must
 * exist (evf_check_command). 0, or -1 with "file:line: reason" in err. Only name look-ups: cheap
 * enough to run under the simulator lock after evf_load has read the files outside it. */
int evf_check_prog(const struct evf_prog *p, const struct sim_core *core, char *err, size_t errlen);
/* Looks up the spacecraft prefixes of P's conditions (NAME:ENTRY) in the fleet of S: each NAME
 * must be a spacecraft of it and ENTRY an entry of its pool. Lock held. 0, or -1 with
 * "file:line: reason" in err. */
int evf_bind_fleet(struct evf_prog *p, const struct sim *s, char *err, size_t errlen);
/* evf_load against the first spacecraft's pool and epoch of S, then evf_check_prog and
 * evf_bind_fleet. */
struct evf_prog *evf_load_for(const char *root, const char *path, const struct sim *s, char *err,
                              size_t errlen);
int evf_check_command(const struct sim_core *c, const struct cl_cmd *cmd, char *why, size_t len);
void evf_free(struct evf_prog *p);

/* A program being run. */
struct evf_run {
    struct evf_prog *prog; /* NULL: no event file */
    int next;              /* the next line to start */
    int64_t start_ns, last_ns;
    bool waiting; /* line[next] is a wait in progress */
    int64_t wait_deadline;
    int npending;
    int pending[EVF_PENDING];
    int64_t pending_deadline[EVF_PENDING];
    int64_t pending_seen[EVF_PENDING]; /* last evaluated at this time; INT64_MIN: never */
    bool done, aborted;
    int passed, failed, cmd_errors;
    int64_t last_tick_ns; /* the time of the previous evf_tick */
    /* Until this time a telecommand a line sent may still execute or be refused by its target
     * (tms_tag_last): the file is not done before, and refusals fail the line that sent it. */
    int64_t tc_until_ns;
    uint64_t forced_gen; /* pool.forced_gen then */
    char *scratch;       /* the values of a condition, as long as the longest can be */
    size_t scratch_cap;
};

/* Starts P (taking ownership) at the current simulation time; a program already running is
 * aborted first. */
void evf_start(struct evf_run *r, struct evf_prog *p, struct sim *s);
/* Runs the lines that are due at the current simulation time. Lock held. */
void evf_tick(struct evf_run *r, struct sim *s);
/* Stops the program: what has not run stays NOT_RUN, waits and pending expectations fail. */
void evf_abort(struct evf_run *r, struct sim *s, const char *why);
/* Marks what is still waiting as failed ("not met by the end of the run"). */
void evf_finish(struct evf_run *r, struct sim *s);
void evf_run_free(struct evf_run *r);

/* "file:line" of line L. */
void evf_where(const struct evf_prog *p, const struct evf_line *l, char *buf, size_t len);

/* Parses a duration: seconds ("600", "0.5") or [HH:]MM:SS[.sss]. Returns 0 or -1. */
int evf_parse_duration(const char *text, int64_t *ns);

#endif

/* Executes parsed control-language commands against the simulator. The same function serves the
 * control port, and later the web console and event files, so a command means the same thing
 * wherever it comes from. Called with the simulator lock held. */
#ifndef ARTSS_CTL_EXEC_H
#define ARTSS_CTL_EXEC_H

#include <stddef.h>

#include "ctl/cl.h"
#include "kernel/sim.h"
#include "util/strbuf.h"

/* A reply: data lines (each ending in '\n') and their count. */
struct ctl_out {
    struct strbuf sb;
    int n;
};

void ctl_out_init(struct ctl_out *o);
void ctl_out_free(struct ctl_out *o);
void ctl_out_line(struct ctl_out *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Runs cmd for USER. Returns 0 with data lines in out, or -1 with an error message in err.
 * init, shutdown, watch and unwatch belong to the caller (they act outside the lock or on the
 * connection); given one of them this returns -1. */
int ctl_exec(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
             char *err, size_t errlen);

/* ctl_exec for a client (control port, console), called WITHOUT the lock: takes it itself, and
 * does the file work of save, restore and event load outside it. */
int ctl_run(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
            char *err, size_t errlen);

/* `init [SCENARIO]`, called WITHOUT the lock: builds the new instance while the old one runs
 * (loading files takes milliseconds the simulation should not lose), then swaps it in between two
 * ticks. A scenario that fails to load changes nothing. */
int ctl_init(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
             char *err, size_t errlen);

/* Lock held: the fleet index of the spacecraft CMD addresses (0 for none named), or -1 with the
 * reason in err when it names one the fleet does not have. */
int ctl_target(struct sim *s, const struct cl_cmd *cmd, char *err, size_t errlen);

/* Formats one pool entry as a `get` data line. */
void ctl_format_entry(const struct pool_entry *e, char *buf, size_t len);

#endif

/* Running campaign runs as child processes: each run is `artss campaign FILE --only ID --out
 * DIR`, so a run that crashes or hangs takes only itself down; it is killed when it exceeds the
 * campaign's time budget and recorded as a crash or a timeout. The local pool keeps up to N
 * children going and hands the next run to whichever slot frees first (dynamic assignment). */
#ifndef ARTSS_CAMP_POOL_H
#define ARTSS_CAMP_POOL_H

#include <signal.h>
#include <stdbool.h>
#include <sys/types.h>

#include "camp/camp.h"

struct camp_exec {
    const struct camp *c;
    const char *file;     /* the campaign file as the user named it */
    const char *data_dir; /* resolved */
    const char *out_dir;
    char self[CFG_PATH_MAX]; /* this program */
    int sigfd;               /* SIGINT and SIGTERM as a signalfd (blocked in this process), or -1 */
    int *interrupted;        /* the signal that interrupted the campaign, 0 while none */
    /* Local pool: a child is a fork() of this (single-threaded) process that runs the run and
     * exits, which saves the program's start-up per run. Under MPI, where forking a process
     * that has MPI open is not safe, the child executes this program afresh instead. */
    bool fork_only;
};

/* Notes a pending SIGINT or SIGTERM in *e->interrupted. */
void camp_poll_signal(const struct camp_exec *e);

/* Starts run INDEX as a child process (`artss campaign FILE --only ID --out DIR --quiet`, or its
 * fork_only equivalent). Returns its pid or -1 (with err). */
pid_t camp_spawn(const struct camp_exec *e, long index, char *err, size_t errlen);
/* After child PID of run INDEX ended with wait STATUS (or was killed for its budget when
 * timed_out): makes sure the run has a result file, writing the crash or timeout result when the
 * child left none. Returns the run's status (enum camp_status). */
int camp_settle(const struct camp_exec *e, long index, int status, bool timed_out);

/* Progress of a campaign, shown as runs end. */
struct camp_progress {
    long total, done, failed, skipped;
    double t0;
    bool tty;
};
void camp_progress_run(struct camp_progress *p, const char *id, int status);
void camp_progress_end(struct camp_progress *p);
double camp_now_s(void);

/* Runs the N runs TODO[] on JOBS local workers. 0, or 130/143 when a signal interrupted it (the
 * runs not finished then have no result and will run again on restart). */
int camp_pool_run(const struct camp_exec *e, const long *todo, long n, int jobs,
                  struct camp_progress *pg);

#endif

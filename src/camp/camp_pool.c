/* The local worker pool and the child process of one run (camp_pool.h). */
#include "camp/camp_pool.h"

#include <errno.h>
#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "camp/camp_result.h"
#include "camp/camp_run.h"

extern char **environ;

double camp_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

void camp_poll_signal(const struct camp_exec *e)
{
    struct signalfd_siginfo si;
    if (e->sigfd >= 0 && read(e->sigfd, &si, sizeof(si)) == (ssize_t)sizeof(si))
        *e->interrupted = (int)si.ssi_signo;
}

/* The child of a fork_only spawn: the same as `artss campaign FILE --only ID --out DIR --quiet`
 * without starting the program again (camp_run_one from the campaign already loaded). */
static void forked_child(const struct camp_exec *e, const struct camp_run *r, const char *out)
{
    sigset_t none;
    sigemptyset(&none);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    sigprocmask(SIG_SETMASK, &none, NULL);
    if (e->sigfd >= 0)
        close(e->sigfd);
    int fd = open(out, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (fd < 0 || in < 0 || dup2(fd, 1) < 0 || dup2(fd, 2) < 0 || dup2(in, 0) < 0)
        _exit(CAMP_ERROR);
    int st = camp_run_one(e->c, r, e->data_dir, e->out_dir, true);
    fflush(stdout);
    fflush(stderr);
    _exit(st);
}

pid_t camp_spawn(const struct camp_exec *e, long index, char *err, size_t errlen)
{
    struct camp_run r;
    camp_run_at(e->c, index, &r);
    char out[CFG_PATH_MAX + CAMP_ID_MAX + 16];
    camp_run_file(e->out_dir, r.id, "out", out, sizeof(out));
    if (e->fork_only) {
        fflush(stdout); /* nothing buffered here is written twice */
        fflush(stderr);
        pid_t pid = fork();
        if (pid == 0)
            forked_child(e, &r, out);
        if (pid < 0)
            snprintf(err, errlen, "cannot fork a run: %s", strerror(errno));
        return pid;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    char *argv[] = {"artss",
                    "campaign",
                    (char *)e->file,
                    "--only",
                    r.id,
                    "--out",
                    (char *)e->out_dir,
                    "--data-dir",
                    (char *)e->data_dir,
                    "--quiet",
                    NULL};
    /* The child gets the signals this process blocks for its signalfd back. */
    posix_spawnattr_t at;
    posix_spawnattr_init(&at);
    sigset_t none, dfl;
    sigemptyset(&none);
    sigemptyset(&dfl);
    sigaddset(&dfl, SIGINT);
    sigaddset(&dfl, SIGTERM);
    posix_spawnattr_setsigmask(&at, &none);
    posix_spawnattr_setsigdefault(&at, &dfl);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    pid_t pid;
    int rc = posix_spawn(&pid, e->self, &fa, &at, argv, environ);
    posix_spawnattr_destroy(&at);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        snprintf(err, errlen, "cannot start %s: %s", e->self, strerror(rc));
        return -1;
    }
    return pid;
}

int camp_settle(const struct camp_exec *e, long index, int status, bool timed_out)
{
    struct camp_run r;
    camp_run_at(e->c, index, &r);
    struct camp_result res;
    if (!timed_out && camp_result_read(e->out_dir, r.id, &res) == 0) {
        int st = (int)res.status;
        camp_result_free(&res);
        return st;
    }
    memset(&res, 0, sizeof(res));
    snprintf(res.id, sizeof(res.id), "%s", r.id);
    if (timed_out) {
        res.status = CAMP_TIMEOUT;
        snprintf(res.error, sizeof(res.error),
                 "killed after its time budget of %.0f s of wall-clock time", e->c->timeout_s);
    } else {
        res.status = CAMP_CRASH;
        if (WIFSIGNALED(status))
            snprintf(res.error, sizeof(res.error), "the run died of signal %d (%s)",
                     WTERMSIG(status), strsignal(WTERMSIG(status)));
        else
            snprintf(res.error, sizeof(res.error),
                     "the run exited with status %d and left no result", WEXITSTATUS(status));
    }
    res.wall_s = timed_out ? e->c->timeout_s : 0;
    char err[600];
    if (camp_result_write(e->out_dir, &res, err, sizeof(err)) != 0)
        fprintf(stderr, "artss campaign: %s\n", err);
    return (int)res.status;
}

void camp_progress_run(struct camp_progress *p, const char *id, int status)
{
    p->done++;
    p->failed += status != CAMP_PASS;
    double el = camp_now_s() - p->t0, rate = el > 0 ? (double)(p->done - p->skipped) / el : 0;
    long left = p->total - p->done;
    double eta = rate > 0 ? (double)left / rate : 0;
    if (p->tty) {
        fprintf(stderr, "\r\033[K%ld/%ld runs done, %ld failed, %.1f runs/s, %d:%02d left", p->done,
                p->total, p->failed, rate, (int)(eta / 60), (int)eta % 60);
    } else {
        fprintf(stderr, "run %s: %s (%ld/%ld done, %ld failed, %.1f runs/s, %.0f s left)\n", id,
                camp_status_name((enum camp_status)status), p->done, p->total, p->failed, rate,
                eta);
    }
    fflush(stderr);
}

void camp_progress_end(struct camp_progress *p)
{
    if (p->tty)
        fputs("\r\033[K", stderr);
}

struct slot {
    pid_t pid;
    long index;
    double t0;
    bool killed;
};

int camp_pool_run(const struct camp_exec *e, const long *todo, long n, int jobs,
                  struct camp_progress *pg)
{
    struct slot *sl = calloc((size_t)jobs, sizeof(*sl));
    if (sl == NULL)
        return 2;
    long next = 0;
    int running = 0, rc = 0;
    for (;;) {
        camp_poll_signal(e);
        while (*e->interrupted == 0 && running < jobs && next < n) {
            int k = 0;
            while (sl[k].pid != 0)
                k++;
            char err[600];
            pid_t pid = camp_spawn(e, todo[next], err, sizeof(err));
            if (pid < 0) {
                fprintf(stderr, "artss campaign: %s\n", err);
                rc = 2;
                next = n;
                break;
            }
            sl[k] = (struct slot){pid, todo[next++], camp_now_s(), false};
            running++;
        }
        if (running == 0)
            break;
        int status;
        pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid > 0) {
            for (int k = 0; k < jobs; k++) {
                if (sl[k].pid != pid)
                    continue;
                if (*e->interrupted == 0) {
                    int st = camp_settle(e, sl[k].index, status, sl[k].killed);
                    struct camp_run r;
                    camp_run_at(e->c, sl[k].index, &r);
                    camp_progress_run(pg, r.id, st);
                }
                sl[k].pid = 0;
                running--;
            }
            continue;
        }
        if (pid < 0 && errno != EINTR && errno != ECHILD)
            break;
        double now = camp_now_s();
        for (int k = 0; k < jobs; k++) {
            if (sl[k].pid == 0 || sl[k].killed)
                continue;
            /* A signal to the campaign ends the runs under way: they run again on restart. */
            if (*e->interrupted != 0 || now - sl[k].t0 > e->c->timeout_s) {
                kill(sl[k].pid, SIGKILL);
                sl[k].killed = true;
            }
        }
        struct timespec ts = {0, 2000000};
        nanosleep(&ts, NULL);
    }
    free(sl);
    camp_progress_end(pg);
    if (*e->interrupted != 0)
        return 128 + (int)*e->interrupted;
    return rc;
}

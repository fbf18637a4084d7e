/* The batch runner behind `artss run`. */
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/signalfd.h>
#include <time.h>
#include <unistd.h>

#include "kernel/rthealth.h"
#include "kernel/sim.h"
#include "ops/batch.h"
#include "ops/ops.h"
#include "util/xmlesc.h"

/* Is line L a test case of the report: every wait and expectation, and a command that failed. */
static bool is_case(const struct evf_line *l)
{
    return l->kind != EVF_CMD || l->result == EVF_FAIL;
}

static bool passed(const struct evf_line *l)
{
    return l->result == EVF_PASS;
}

static const char *detail(const struct evf_line *l)
{
    return l->result == EVF_NOT_RUN ? "not reached by the end of the run" : l->msg;
}

/* "FILE:LINE: [wait until |expect ]TEXT", allocated (a line can be 4096 bytes: never cut). */
static char *case_name(const struct evf_prog *p, const struct evf_line *l)
{
    char where[300];
    evf_where(p, l, where, sizeof(where));
    const char *what = l->kind == EVF_WAIT ? "wait until " : l->kind == EVF_EXPECT ? "expect " : "";
    size_t n = strlen(where) + strlen(what) + strlen(l->text) + 3;
    char *name = malloc(n);
    if (name != NULL)
        snprintf(name, n, "%s: %s%s", where, what, l->text);
    return name;
}

static int write_junit(const char *path, const struct evf_prog *p, int cases, int failures,
                       double wall_s, const char *interrupted)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        fprintf(stderr, "artss run: cannot write %s\n", path);
        return -1;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n");
    fprintf(f, "  <testsuite name=\"");
    xml_escape(f, p->files[0]);
    fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"%d\" time=\"%.3f\">\n",
            cases + (interrupted != NULL), failures, interrupted != NULL, wall_s);
    if (interrupted != NULL) {
        /* CI servers show an error case; the property says it to a script. */
        fprintf(f, "    <properties><property name=\"interrupted\" value=\"");
        xml_escape(f, interrupted);
        fprintf(f, "\"/></properties>\n    <testcase classname=\"artss run\" name=\"run "
                   "interrupted\" time=\"0\">\n      <error message=\"");
        xml_escape(f, interrupted);
        fprintf(f, "\">the run was interrupted before it ended: the results are those so "
                   "far</error>\n    </testcase>\n");
    }
    for (int i = 0; i < p->n; i++) {
        const struct evf_line *l = &p->line[i];
        if (!is_case(l))
            continue;
        char *name = case_name(p, l);
        fprintf(f, "    <testcase classname=\"");
        xml_escape(f, p->files[l->file]);
        fprintf(f, "\" name=\"");
        xml_escape(f, name != NULL ? name : l->text);
        free(name);
        fprintf(f, "\" time=\"0\"");
        if (passed(l)) {
            fprintf(f, "/>\n");
            continue;
        }
        fprintf(f, ">\n      <failure message=\"");
        xml_escape(f, detail(l));
        fprintf(f, "\">at simulation time %.3f s: ", NS_TO_S(l->t_done_ns));
        xml_escape(f, detail(l));
        fprintf(f, "</failure>\n    </testcase>\n");
    }
    fprintf(f, "  </testsuite>\n</testsuites>\n");
    return fclose(f) == 0 ? 0 : -1;
}

static void print_case(const struct evf_prog *p, const struct evf_line *l)
{
    char *name = case_name(p, l);
    if (name == NULL) {
        printf("FAIL  %s  (out of memory)\n", l->text);
        return;
    }
    if (passed(l))
        printf("PASS  %s  (t=%.3f s: %s)\n", name, NS_TO_S(l->t_done_ns), l->msg);
    else if (l->result == EVF_NOT_RUN)
        printf("FAIL  %s  (%s)\n", name, detail(l));
    else
        printf("FAIL  %s  (t=%.3f s: %s)\n", name, NS_TO_S(l->t_done_ns), detail(l));
    free(name);
}

/* What the batch loop shows while the run goes on. */
struct live {
    bool *printed; /* per line: its result has been printed */
    bool tty;      /* standard error is a terminal: a progress line there */
    bool progress_shown;
    int64_t wall0;
};

static void clear_progress(struct live *lv)
{
    if (lv->progress_shown)
        fputs("\r\033[K", stderr);
    lv->progress_shown = false;
}

/* Prints every check decided since the last call, in the order they were decided. Lock held. */
static void print_decided(struct live *lv, const struct evf_prog *p, bool all)
{
    for (;;) {
        int best = -1;
        for (int i = 0; p != NULL && i < p->n; i++) {
            const struct evf_line *l = &p->line[i];
            if (lv->printed[i] || !is_case(l) ||
                (!all && l->result != EVF_PASS && l->result != EVF_FAIL))
                continue;
            if (best < 0 || l->t_done_ns < p->line[best].t_done_ns)
                best = i;
        }
        if (best < 0)
            break;
        clear_progress(lv);
        print_case(p, &p->line[best]);
        lv->printed[best] = true;
    }
    fflush(stdout);
}

static void show_progress(struct live *lv, const struct batch_opts *o, int64_t t_ns)
{
    double wall = (double)(rth_now_ns() - lv->wall0) * 1e-9, t = NS_TO_S(t_ns);
    double speed = wall > 0 ? t / wall : 0;
    char buf[200];
    int n = snprintf(buf, sizeof(buf), "t=%.1f s", t);
    if (o->until_ns > 0) {
        double until = NS_TO_S(o->until_ns), left = speed > 0 ? (until - t) / speed : 0;
        n += snprintf(buf + n, sizeof(buf) - (size_t)n, " (%.1f %% of %.0f s)", 100 * t / until,
                      until);
        snprintf(buf + n, sizeof(buf) - (size_t)n, ", %.0fx, %d:%02d left", speed, (int)(left / 60),
                 (int)left % 60);
    } else {
        snprintf(buf + n, sizeof(buf) - (size_t)n, ", %.0fx", speed);
    }
    fprintf(stderr, "\r\033[K%s", buf);
    lv->progress_shown = true;
}

static int report(const struct batch_opts *o, struct live *lv, const struct evf_prog *p,
                  double sim_s, double wall_s, const char *stop_reason, const char *interrupted)
{
    int cases = 0, failures = 0, cmd_errors = 0;
    print_decided(lv, p, true);
    for (int i = 0; p != NULL && i < p->n; i++) {
        const struct evf_line *l = &p->line[i];
        if (!is_case(l))
            continue;
        cases++;
        if (!passed(l)) {
            failures++;
            cmd_errors += l->kind == EVF_CMD;
        }
    }
    const char *why = interrupted != NULL ? interrupted : stop_reason;
    printf("artss run: %d checks, %d passed, %d failed (%d of them rejected commands); "
           "simulated %.3f s in %.2f s of wall time (%.0fx)%s%s\n",
           cases, cases - failures, failures, cmd_errors, sim_s, wall_s,
           wall_s > 0 ? sim_s / wall_s : 0.0, why != NULL ? "; " : "", why != NULL ? why : "");
    fflush(stdout);
    if (o->junit != NULL && p != NULL &&
        write_junit(o->junit, p, cases, failures, wall_s, interrupted) != 0)
        return 2;
    return failures == 0 && stop_reason == NULL ? 0 : 1;
}

/* SIGINT and SIGTERM as a readable fd, blocked in every thread started after this. */
static int signals_fd(void)
{
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &mask, NULL);
    return signalfd(-1, &mask, SFD_NONBLOCK | SFD_CLOEXEC);
}

int batch_run(const struct batch_opts *o)
{
    int sfd = signals_fd(); /* before any thread (the recorder's writer too) inherits the mask */
    struct sim *s = calloc(1, sizeof(*s));
    char err[1200];
    if (s == NULL || sim_init(s, o->data_dir, o->scenario, o->log_path, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss run: %s\n", s != NULL ? err : "out of memory");
        free(s);
        if (sfd >= 0)
            close(sfd);
        return 2;
    }
    s->speed = o->speed;
    s->rt_priority = 0;
    /* A batch run has no clients: the files its event file names are the user's own, wherever. */
    snprintf(s->files_dir, sizeof(s->files_dir), "/");
    int rc = 2;
    struct evf_prog *prog = NULL;
    struct live lv = {.tty = isatty(2) != 0};
    if (ops_attach(s, true, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss run: %s\n", err);
        goto out;
    }
    s->ops->until_ns = o->until_ns;
    if (o->events != NULL && (prog = evf_load_for("/", o->events, s, err, sizeof(err))) == NULL) {
        fprintf(stderr, "artss run: %s\n", err);
        goto out;
    }
    if (o->record != NULL && ops_record(s, o->record, o->profile, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss run: %s\n", err);
        goto out;
    }
    if (prog != NULL && (lv.printed = calloc((size_t)prog->n + 1, sizeof(bool))) == NULL) {
        fprintf(stderr, "artss run: out of memory\n");
        goto out;
    }
    pthread_t th;
    if (pthread_create(&th, NULL, sim_thread_main, s) != 0) {
        fprintf(stderr, "artss run: cannot start the simulation thread\n");
        goto out;
    }
    int64_t wall0 = rth_now_ns(), last_progress = 0;
    lv.wall0 = wall0;
    const char *stop_reason = NULL;
    char why[200], interrupted[160] = "";
    sim_lock(s);
    sim_start(s, "run", why, sizeof(why));
    if (prog != NULL)
        evf_start(&s->ops->evf, prog, s); /* the program belongs to the runner now */
    sim_unlock(s);
    double paused_at = -1;
    for (;;) {
        struct signalfd_siginfo si;
        bool sig = sfd >= 0 && read(sfd, &si, sizeof(si)) == (ssize_t)sizeof(si);
        sim_lock(s);
        bool done = atomic_load(&s->ops->finished);
        if (sig && !done) {
            snprintf(interrupted, sizeof(interrupted), "interrupted by %s at t=%.3f s",
                     si.ssi_signo == SIGINT ? "SIGINT" : "SIGTERM", NS_TO_S(s->core->t_ns));
            evf_abort(&s->ops->evf, s, interrupted);
            done = true;
        } else if (!done && s->state != SIM_RUNNING) {
            /* A `pause` in the event file: nothing would ever resume a headless run. */
            paused_at = NS_TO_S(s->core->t_ns);
            evf_finish(&s->ops->evf, s);
            done = true;
        }
        if (done && s->state == SIM_RUNNING)
            sim_pause(s, "run", why, sizeof(why));
        print_decided(&lv, s->ops->evf.prog, false);
        int64_t now = rth_now_ns();
        if (lv.tty && !done && now - last_progress > 250000000LL) {
            show_progress(&lv, o, s->core->t_ns);
            last_progress = now;
        }
        sim_unlock(s);
        evlog_flush_file(&s->log);
        if (done)
            break;
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
    }
    clear_progress(&lv);
    sim_lock(s);
    atomic_store(&s->stop, true);
    pthread_cond_signal(&s->wake);
    sim_unlock(s);
    pthread_join(th, NULL);
    double wall_s = (double)(rth_now_ns() - wall0) * 1e-9;
    double sim_s = NS_TO_S(s->core->t_ns);
    char reason[160];
    if (paused_at >= 0) {
        snprintf(reason, sizeof(reason),
                 "the run stopped early: the simulation was paused at t=%.3f s", paused_at);
        stop_reason = reason;
    } else if (interrupted[0] != '\0') {
        stop_reason = interrupted;
    } else if (s->ops->evf.aborted) {
        stop_reason = "the event file was aborted";
    }
    rc = report(o, &lv, s->ops->evf.prog, sim_s, wall_s, stop_reason,
                interrupted[0] != '\0' ? interrupted : NULL);
    if (interrupted[0] != '\0')
        rc = 128 + (strstr(interrupted, "SIGINT") != NULL ? SIGINT : SIGTERM);
    prog = NULL;
out:
    if (sfd >= 0)
        close(sfd);
    free(lv.printed);
    evf_free(prog);
    ops_detach(s);
    evlog_flush_file(&s->log);
    sim_destroy(s);
    free(s);
    return rc;
}

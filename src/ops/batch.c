/* The batch runner behind `artss run`. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kernel/rthealth.h"
#include "kernel/sim.h"
#include "ops/batch.h"
#include "ops/ops.h"

static void xml_escape(FILE *f, const char *s)
{
    for (; *s != '\0'; s++) {
        switch (*s) {
        case '<':
            fputs("&lt;", f);
            break;
        case '>':
            fputs("&gt;", f);
            break;
        case '&':
            fputs("&amp;", f);
            break;
        case '"':
            fputs("&quot;", f);
            break;
        default:
            if ((unsigned char)*s >= 0x20 || *s == '\t')
                fputc(*s, f);
        }
    }
}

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

static void case_name(const struct evf_prog *p, const struct evf_line *l, char *buf, size_t len)
{
    char where[300];
    evf_where(p, l, where, sizeof(where));
    snprintf(buf, len, "%s: %s%s", where,
             l->kind == EVF_WAIT     ? "wait until "
             : l->kind == EVF_EXPECT ? "expect "
                                     : "",
             l->text);
}

static int write_junit(const char *path, const struct evf_prog *p, int cases, int failures,
                       double wall_s)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        fprintf(stderr, "artss run: cannot write %s\n", path);
        return -1;
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n");
    fprintf(f, "  <testsuite name=\"");
    xml_escape(f, p->files[0]);
    fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"0\" time=\"%.3f\">\n", cases, failures,
            wall_s);
    for (int i = 0; i < p->n; i++) {
        const struct evf_line *l = &p->line[i];
        if (!is_case(l))
            continue;
        char name[600];
        case_name(p, l, name, sizeof(name));
        fprintf(f, "    <testcase classname=\"");
        xml_escape(f, p->files[l->file]);
        fprintf(f, "\" name=\"");
        xml_escape(f, name);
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

static int report(const struct batch_opts *o, const struct evf_prog *p, double sim_s, double wall_s,
                  const char *stop_reason)
{
    int cases = 0, failures = 0, cmd_errors = 0;
    for (int i = 0; p != NULL && i < p->n; i++) {
        const struct evf_line *l = &p->line[i];
        if (!is_case(l))
            continue;
        cases++;
        char name[600];
        case_name(p, l, name, sizeof(name));
        if (passed(l)) {
            printf("PASS  %s  (t=%.3f s: %s)\n", name, NS_TO_S(l->t_done_ns), l->msg);
        } else {
            failures++;
            cmd_errors += l->kind == EVF_CMD;
            if (l->result == EVF_NOT_RUN)
                printf("FAIL  %s  (%s)\n", name, detail(l));
            else
                printf("FAIL  %s  (t=%.3f s: %s)\n", name, NS_TO_S(l->t_done_ns), detail(l));
        }
    }
    printf("artss run: %d checks, %d passed, %d failed (%d of them rejected commands); "
           "simulated %.3f s in %.2f s of wall time (%.0fx)%s%s\n",
           cases, cases - failures, failures, cmd_errors, sim_s, wall_s,
           wall_s > 0 ? sim_s / wall_s : 0.0, stop_reason != NULL ? "; " : "",
           stop_reason != NULL ? stop_reason : "");
    if (o->junit != NULL && p != NULL && write_junit(o->junit, p, cases, failures, wall_s) != 0)
        return 2;
    return failures == 0 && stop_reason == NULL ? 0 : 1;
}

int batch_run(const struct batch_opts *o)
{
    struct sim *s = calloc(1, sizeof(*s));
    char err[1200];
    if (s == NULL || sim_init(s, o->data_dir, o->scenario, o->log_path, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss run: %s\n", s != NULL ? err : "out of memory");
        free(s);
        return 2;
    }
    s->speed = o->speed;
    s->rt_priority = 0;
    /* A batch run has no clients: the files its event file names are the user's own, wherever. */
    snprintf(s->files_dir, sizeof(s->files_dir), "/");
    int rc = 2;
    struct evf_prog *prog = NULL;
    if (ops_attach(s, true, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss run: %s\n", err);
        goto out;
    }
    s->ops->until_ns = o->until_ns;
    if (o->events != NULL && (prog = evf_load("/", o->events, &s->core->pool, &s->core->epoch, err,
                                              sizeof(err))) == NULL) {
        fprintf(stderr, "artss run: %s\n", err);
        goto out;
    }
    if (o->record != NULL && ops_record(s, o->record, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss run: %s\n", err);
        goto out;
    }
    pthread_t th;
    if (pthread_create(&th, NULL, sim_thread_main, s) != 0) {
        fprintf(stderr, "artss run: cannot start the simulation thread\n");
        goto out;
    }
    int64_t wall0 = rth_now_ns();
    const char *stop_reason = NULL;
    char why[200];
    sim_lock(s);
    sim_start(s, "run", why, sizeof(why));
    if (prog != NULL)
        evf_start(&s->ops->evf, prog, s); /* the program belongs to the runner now */
    sim_unlock(s);
    double paused_at = -1;
    for (;;) {
        sim_lock(s);
        bool done = atomic_load(&s->ops->finished);
        if (!done && s->state != SIM_RUNNING) {
            /* A `pause` in the event file: nothing would ever resume a headless run. */
            paused_at = NS_TO_S(s->core->t_ns);
            evf_finish(&s->ops->evf, s);
            done = true;
        }
        sim_unlock(s);
        evlog_flush_file(&s->log);
        if (done)
            break;
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
    }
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
    } else if (s->ops->evf.aborted) {
        stop_reason = "the event file was aborted";
    }
    rc = report(o, s->ops->evf.prog, sim_s, wall_s, stop_reason);
    prog = NULL;
out:
    evf_free(prog);
    ops_detach(s);
    evlog_flush_file(&s->log);
    sim_destroy(s);
    free(s);
    return rc;
}

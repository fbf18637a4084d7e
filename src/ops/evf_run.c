/* Running an event file on the simulation thread: at each tick boundary, the lines whose time
 * has come run in order through cl_parse and ctl_exec (as from the control port), waits hold the
 * following lines until their condition holds or times out, and expectations are checked now or
 * within their window. Every line's result goes to the event log. Lock held throughout. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ctl/ctl_exec.h"
#include "kernel/sim.h"
#include "ops/evf.h"
#include "tmtc/tms.h"

#define EVF_USER "event"

static int64_t round_up_tick(int64_t t)
{
    return (t + MODEL_TICK_NS - 1) / MODEL_TICK_NS * MODEL_TICK_NS;
}

/* Records the outcome of L. A check's message buffer was sized at load for the longest report
 * its condition can give; a command's is allocated here (the command path allocates anyway). */
static void result(struct evf_run *r, struct sim *s, struct evf_line *l, enum evf_result res,
                   const char *fmt, const char *detail)
{
    char where[300];
    evf_where(r->prog, l, where, sizeof(where));
    l->result = res;
    l->t_done_ns = s->core->t_ns;
    size_t need = strlen(fmt) + strlen(detail) + 1;
    if (need > l->msg_cap) {
        char *m = realloc(l->msg, need);
        if (m != NULL) {
            l->msg = m;
            l->msg_cap = need;
        }
    }
    if (l->msg != NULL)
        snprintf(l->msg, l->msg_cap, fmt, detail);
    if (l->kind != EVF_CMD) {
        if (res == EVF_PASS)
            r->passed++;
        else
            r->failed++;
    } else if (res == EVF_FAIL) {
        r->cmd_errors++;
    }
    const char *what = l->kind == EVF_WAIT ? "wait until " : l->kind == EVF_EXPECT ? "expect " : "";
    evlog_add(&s->log, s->core->t_ns, res == EVF_PASS ? EV_INFO : EV_ERROR, "event", EVF_USER,
              "%s: %s%s: %s%s", where, what, l->text,
              l->kind == EVF_CMD ? (res == EVF_PASS ? "" : "error: ")
                                 : (res == EVF_PASS ? "passed: " : "FAILED: "),
              l->msg != NULL ? l->msg : "(out of memory)");
}

/* The values a check's condition reads, in the run's scratch buffer (sized at the start for the
 * longest any condition of the file can give: never cut). */
static const char *values(struct evf_run *r, const struct sim *s, const struct evf_line *l,
                          const struct pool *pool)
{
    evf_cond_values(&l->cond, pool, s, r->scratch, r->scratch_cap);
    return r->scratch;
}

static void run_command(struct evf_run *r, struct sim *s, struct evf_line *l)
{
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    char err[1200] = "";
    struct ctl_out out;
    ctl_out_init(&out);
    int rc = cmd != NULL ? cl_parse(l->text, cmd, err, sizeof(err)) : -1;
    /* "NAME: command" and NAME:ENTRY address another spacecraft of a fleet, for this command. */
    int k = rc == 0 ? ctl_target(s, cmd, err, sizeof(err)) : 0;
    if (k < 0)
        rc = -1;
    if (rc == 0) {
        struct sim_core *was = s->core, *sc = sim_sc(s, k);
        uint64_t gen = s->generation;
        int queued = sc->tms != NULL ? sc->tms->nqueue : 0;
        struct evf_prog *prog = r->prog; /* the command may end or replace the program */
        uint32_t tag = (uint32_t)(l - prog->line) + 1;
        s->core = sc;
        rc = ctl_exec(s, cmd, EVF_USER, &out, err, sizeof(err));
        s->core = was;
        /* A telecommand queued: its target's verdict comes on the next subsystem tick. */
        if (rc == 0 && r->prog == prog && s->generation == gen && sc->tms != NULL &&
            sc->tms->nqueue == queued + 1) {
            tms_tag_last(sc->tms, tag);
            r->tc_until_ns = s->core->t_ns + TMS_EXEC_NS + MODEL_TICK_NS;
        }
    }
    if (rc == 0) {
        /* The first data line is the useful part of a reply (one line in the log per line). */
        char *first = NULL;
        if (out.n > 0 && out.sb.p != NULL) {
            size_t n = strcspn(out.sb.p, "\n");
            if ((first = malloc(n + 5)) != NULL)
                snprintf(first, n + 5, "%.*s%s", (int)n, out.sb.p, out.n > 1 ? " ..." : "");
        }
        result(r, s, l, EVF_PASS, "%s", first != NULL ? first : "ok");
        free(first);
    } else {
        result(r, s, l, EVF_FAIL, "%s", cmd == NULL ? "out of memory" : err);
    }
    ctl_out_free(&out);
    free(cmd);
}

static int64_t due_time(const struct evf_run *r, const struct evf_line *l)
{
    switch (l->tag) {
    case EVF_AFTER_PREV:
        return round_up_tick(r->last_ns + l->tag_ns);
    case EVF_FROM_START:
        return round_up_tick(r->start_ns + l->tag_ns);
    case EVF_ABS:
        return round_up_tick(l->tag_ns);
    case EVF_NEXT:
        break;
    }
    return r->last_ns;
}

/* The expectations pending with 'within'. One is evaluated only when an entry it reads was
 * written since its last evaluation, a forced value changed, or time did not just advance by a
 * tick (a restore): otherwise its outcome cannot have changed. */
static void check_pending(struct evf_run *r, struct sim *s)
{
    const struct pool *pool = &s->core->pool;
    int64_t t = s->core->t_ns;
    bool all = t != r->last_tick_ns + MODEL_TICK_NS || pool->forced_gen != r->forced_gen;
    int k = 0;
    for (int i = 0; i < r->npending; i++) {
        struct evf_line *l = &r->prog->line[r->pending[i]];
        bool expired = t >= r->pending_deadline[i];
        bool look = all || expired || evf_cond_touched(&l->cond, pool, s, r->pending_seen[i]);
        if (look && evf_cond_eval(&l->cond, pool, s)) {
            result(r, s, l, EVF_PASS, "%s", values(r, s, l, pool));
        } else if (expired) {
            result(r, s, l, EVF_FAIL, "not met within the window: %s", values(r, s, l, pool));
        } else {
            r->pending[k] = r->pending[i];
            r->pending_deadline[k] = r->pending_deadline[i];
            r->pending_seen[k++] = look ? t + 1 : r->pending_seen[i];
        }
    }
    r->npending = k;
}

/* A command line whose telecommand its target refused fails, when the refusal comes. */
static void check_refusals(struct evf_run *r, struct sim *s)
{
    struct tms_refusal f[TMS_QUEUE];
    char why[256];
    for (int k = 0; k < sim_fleet_count(s); k++) {
        struct tms *t = sim_sc(s, k)->tms;
        int n = t != NULL && t->nrefused > 0 ? tms_take_refusals(t, f) : 0;
        for (int i = 0; i < n; i++) {
            if (f[i].tag == 0 || f[i].tag > (uint32_t)r->prog->n ||
                r->prog->line[f[i].tag - 1].kind != EVF_CMD)
                continue;
            snprintf(why, sizeof(why), "accepted but not executed: %s", f[i].why);
            result(r, s, &r->prog->line[f[i].tag - 1], EVF_FAIL, "%s", why);
        }
    }
}

static void evf_run_lines(struct evf_run *r, struct sim *s)
{
    struct sim_core *c = s->core;
    int64_t t = c->t_ns;
    if (t <= r->tc_until_ns)
        check_refusals(r, s);
    check_pending(r, s);
    while (r->next < r->prog->n) {
        struct evf_line *l = &r->prog->line[r->next];
        if (r->waiting) {
            if (evf_cond_eval(&l->cond, &c->pool, s))
                result(r, s, l, EVF_PASS, "%s", values(r, s, l, &c->pool));
            else if (t >= r->wait_deadline)
                result(r, s, l, EVF_FAIL, "timed out: %s", values(r, s, l, &c->pool));
            else
                return;
            r->waiting = false;
            r->last_ns = t;
            r->next++;
            continue;
        }
        if (due_time(r, l) > t)
            return;
        r->last_ns = t;
        if (l->kind == EVF_CMD) {
            r->next++; /* first: the command may abort or restart this very program */
            run_command(r, s, l);
            if (r->prog == NULL || r->done)
                return;
            t = c->t_ns; /* a restore may have moved simulation time */
            continue;
        }
        bool now = evf_cond_eval(&l->cond, &c->pool, s);
        if (now) {
            result(r, s, l, EVF_PASS, "%s", values(r, s, l, &c->pool));
        } else if (l->kind == EVF_WAIT) {
            l->result = EVF_RUNNING;
            r->waiting = true;
            r->wait_deadline = l->timeout_ns >= 0 ? t + l->timeout_ns : INT64_MAX;
            return;
        } else if (l->timeout_ns <= 0) {
            result(r, s, l, EVF_FAIL, "%s", values(r, s, l, &c->pool));
        } else if (r->npending == EVF_PENDING) {
            result(r, s, l, EVF_FAIL, "more than 64 expectations pending at once%s", "");
        } else {
            l->result = EVF_RUNNING;
            r->pending[r->npending] = r->next;
            r->pending_seen[r->npending] = t + 1;
            r->pending_deadline[r->npending++] = t + l->timeout_ns;
        }
        r->next++;
    }
    if (r->npending == 0 && !r->waiting && !r->done && t > r->tc_until_ns) {
        r->done = true;
        evlog_add(&s->log, t, r->failed + r->cmd_errors > 0 ? EV_WARNING : EV_INFO, "event",
                  EVF_USER, "event file %s done: %d checks passed, %d failed, %d command errors",
                  r->prog->files[0], r->passed, r->failed, r->cmd_errors);
    }
}

static void end_tick(struct evf_run *r, const struct sim *s)
{
    r->last_tick_ns = s->core->t_ns;
    r->forced_gen = s->core->pool.forced_gen;
}

void evf_tick(struct evf_run *r, struct sim *s)
{
    if (r->prog == NULL || r->done)
        return;
    evf_run_lines(r, s);
    if (r->prog != NULL)
        end_tick(r, s);
}

void evf_start(struct evf_run *r, struct evf_prog *p, struct sim *s)
{
    if (r->prog != NULL && !r->done)
        evf_abort(r, s, "replaced by a new event file");
    evf_run_free(r);
    memset(r, 0, sizeof(*r));
    r->prog = p;
    for (int i = 0; i < p->n; i++)
        if (p->line[i].msg_cap > r->scratch_cap)
            r->scratch_cap = p->line[i].msg_cap;
    r->scratch = malloc(r->scratch_cap + 1);
    r->scratch_cap = r->scratch != NULL ? r->scratch_cap + 1 : 0;
    r->start_ns = r->last_ns = s->core->t_ns;
    r->tc_until_ns = INT64_MIN;
    for (int k = 0; k < sim_fleet_count(s); k++) /* tags of an earlier program are not ours */
        if (sim_sc(s, k)->tms != NULL)
            tms_forget_tags(sim_sc(s, k)->tms);
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "event", EVF_USER,
              "event file %s loaded: %d lines from %d files", p->files[0], p->n, p->nfiles);
    evf_tick(r, s); /* what is due now runs now, not one tick later */
}

static void fail_open(struct evf_run *r, struct sim *s, const char *why)
{
    for (int i = 0; i < r->npending; i++)
        result(r, s, &r->prog->line[r->pending[i]], EVF_FAIL, "%s", why);
    r->npending = 0;
    if (r->waiting)
        result(r, s, &r->prog->line[r->next], EVF_FAIL, "%s", why);
    r->waiting = false;
}

void evf_abort(struct evf_run *r, struct sim *s, const char *why)
{
    if (r->prog == NULL || r->done)
        return;
    fail_open(r, s, why);
    r->done = r->aborted = true;
    evlog_add(&s->log, s->core->t_ns, EV_WARNING, "event", EVF_USER,
              "event file %s aborted at line %d of %d: %s", r->prog->files[0], r->next, r->prog->n,
              why);
}

void evf_finish(struct evf_run *r, struct sim *s)
{
    if (r->prog == NULL || r->done)
        return;
    fail_open(r, s, "not met by the end of the run");
    r->done = true;
}

void evf_run_free(struct evf_run *r)
{
    evf_free(r->prog);
    r->prog = NULL;
    free(r->scratch);
    r->scratch = NULL;
    r->scratch_cap = 0;
}

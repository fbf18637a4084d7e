/* One campaign run (camp_run.h). */
#include "camp/camp_run.h"

#include <inttypes.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "camp/camp_result.h"
#include "ctl/ctl_exec.h"
#include "kernel/sim.h"
#include "ops/ops.h"
#include "ops/snap.h"

/* The run's simulator with what the tick hook needs: the sim comes first, so the hook, given the
 * struct sim, reaches the rest (the context is the simulator's, not a global). */
struct camp_sim {
    struct sim s;
    const struct camp *c;
    const struct camp_anomset *anom;
    int next_inj;
    char inj_err[512]; /* the size of camp_result.error, which it is copied to */
    pool_id id[CAMP_MAX_LIST];
    const struct pool *pool[CAMP_MAX_LIST]; /* whose pool id[i] is in: a NAME: prefix's */
    double val[CAMP_MAX_LIST];
    bool have[CAMP_MAX_LIST];
};

/* The fleet member a "NAME:what" names (REST: what follows the prefix), or the first spacecraft
 * for a name without one; -1 for a NAME the fleet does not have. */
static int camp_target(const struct sim *s, const char *name, const char **rest)
{
    const char *colon = strchr(name, ':');
    *rest = colon != NULL ? colon + 1 : name;
    if (colon == NULL)
        return 0;
    char sc[CFG_SCNAME_MAX];
    snprintf(sc, sizeof(sc), "%.*s", (int)(colon - name), name);
    return sim_fleet_find(s, sc);
}

static void collect_tick(struct camp_sim *x)
{
    int64_t t = x->s.core->t_ns;
    for (int i = 0; i < x->c->ncoll; i++) {
        const struct camp_collect *k = &x->c->coll[i];
        const struct pool *p = x->pool[i];
        if (k->kind == CAMP_END || !p->e[x->id[i]].valid)
            continue;
        double v = pool_reported(p, x->id[i]);
        switch (k->kind) {
        case CAMP_AT:
            if (!x->have[i] && t >= k->at_ns) {
                x->val[i] = v;
                x->have[i] = true;
            }
            break;
        case CAMP_MAXIMUM:
            if (!x->have[i] || v > x->val[i])
                x->val[i] = v;
            x->have[i] = true;
            break;
        case CAMP_MINIMUM:
            if (!x->have[i] || v < x->val[i])
                x->val[i] = v;
            x->have[i] = true;
            break;
        case CAMP_END:
            break;
        }
    }
}

/* The tick hook: due injections, then the operations features, then the collectors. */
static void camp_tick(struct sim *s)
{
    struct camp_sim *x = (struct camp_sim *)s;
    while (x->next_inj < x->anom->n && s->core->t_ns >= x->anom->inj[x->next_inj].at_ns) {
        const struct camp_inject *in = &x->anom->inj[x->next_inj++];
        struct ctl_out o;
        ctl_out_init(&o);
        char err[256];
        const char *what;
        int k = camp_target(s, in->name, &what); /* bind() has checked the name */
        /* The injection addresses member k: core points at it for that call only, as for a
         * command with a NAME: prefix (ctl_run). */
        s->core = sim_sc(s, k);
        int rc =
            anom_inject(ops_anom(s), s, what, in->kv, in->nkv, "campaign", &o, err, sizeof(err));
        s->core = sim_sc(s, 0);
        if (rc != 0 && x->inj_err[0] == '\0')
            snprintf(x->inj_err, sizeof(x->inj_err),
                     "anomaly set %s: inject %s at t=%" PRId64 " s: %s", x->anom->name, in->name,
                     s->core->t_ns / 1000000000, err);
        ctl_out_free(&o);
    }
    ops_tick(s);
    collect_tick(x);
}

static void check_name(const struct evf_prog *p, const struct evf_line *l, char *buf, size_t len)
{
    char where[300];
    evf_where(p, l, where, sizeof(where));
    const char *what = l->kind == EVF_WAIT ? "wait until " : l->kind == EVF_EXPECT ? "expect " : "";
    snprintf(buf, len, "%s: %s%s", where, what, l->text);
}

/* Every wait and expectation, and every command that failed, becomes a check of the result. */
static void gather_checks(const struct evf_prog *p, struct camp_result *res)
{
    for (int i = 0; p != NULL && i < p->n; i++) {
        const struct evf_line *l = &p->line[i];
        if (l->kind == EVF_CMD && l->result != EVF_FAIL)
            continue;
        char name[4600], detail[600];
        check_name(p, l, name, sizeof(name));
        if (l->result == EVF_NOT_RUN)
            snprintf(detail, sizeof(detail), "not reached by the end of the run");
        else
            snprintf(detail, sizeof(detail), "t=%.3f s: %s", NS_TO_S(l->t_done_ns),
                     l->msg != NULL ? l->msg : "");
        camp_result_add(res, l->result == EVF_PASS, name, detail);
    }
}

/* Resolves the collected entries and checks the injections against the built core. */
static int bind(struct camp_sim *x, char *err, size_t errlen)
{
    for (int i = 0; i < x->c->ncoll; i++) {
        const char *entry;
        int k = camp_target(&x->s, x->c->coll[i].pool, &entry);
        x->pool[i] = k >= 0 ? &sim_sc(&x->s, k)->pool : NULL;
        x->id[i] = k >= 0 ? pool_find(x->pool[i], entry) : -1;
        if (x->id[i] < 0) {
            snprintf(err, errlen, "%s: collect %s: no pool entry '%s'", x->c->path,
                     x->c->coll[i].name, x->c->coll[i].pool);
            return -1;
        }
    }
    for (int k = 0; k < x->anom->n; k++) {
        const struct camp_inject *in = &x->anom->inj[k];
        int m, idx;
        double args[ANOM_MAX_PARAMS];
        char why[300];
        const char *what;
        int sc = camp_target(&x->s, in->name, &what);
        if (sc < 0) {
            snprintf(err, errlen, "%s: anomaly set %s: %s: no such spacecraft in the fleet",
                     x->c->path, x->anom->name, in->name);
            return -1;
        }
        if (anom_parse(sim_sc(&x->s, sc), what, in->kv, in->nkv, &m, &idx, args, why,
                       sizeof(why)) != 0) {
            snprintf(err, errlen, "%s: anomaly set %s: %s", x->c->path, x->anom->name, why);
            return -1;
        }
    }
    return 0;
}

static void print_result(const struct camp_result *res)
{
    for (int i = 0; i < res->nchecks; i++)
        printf("%s  %s  (%s)\n", res->checks[i].pass ? "PASS" : "FAIL", res->checks[i].name,
               res->checks[i].detail);
    for (int i = 0; i < res->nval; i++)
        printf("value %s = %.17g\n", res->val_name[i], res->val[i]);
    if (res->error[0] != '\0')
        printf("error: %s\n", res->error);
    printf("run %s: %s, simulated %.3f s in %.3f s\n", res->id, camp_status_name(res->status),
           res->sim_s, res->wall_s);
}

static int64_t now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static int finish(struct camp_result *res, const char *out_dir, bool quiet)
{
    int st = (int)res->status;
    char err[600];
    if (out_dir != NULL && camp_result_write(out_dir, res, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss campaign: %s\n", err);
        st = CAMP_ERROR;
    }
    if (!quiet)
        print_result(res);
    fflush(stdout);
    camp_result_free(res);
    return st;
}

int camp_run_one(const struct camp *c, const struct camp_run *r, const char *data_dir,
                 const char *out_dir, bool quiet)
{
    struct camp_result res;
    memset(&res, 0, sizeof(res));
    snprintf(res.id, sizeof(res.id), "%s", r->id);
    res.status = CAMP_ERROR;
    int64_t wall0 = now_ns();
    char log_path[CFG_PATH_MAX + CAMP_ID_MAX + 16];
    if (out_dir != NULL)
        camp_run_file(out_dir, r->id, "log", log_path, sizeof(log_path));
    struct camp_sim *x = calloc(1, sizeof(*x));
    if (x == NULL) {
        snprintf(res.error, sizeof(res.error), "out of memory");
        return finish(&res, out_dir, quiet);
    }
    x->c = c;
    x->anom = &c->anom[r->anom];
    struct sim *s = &x->s;
    if (out_dir != NULL)
        remove(log_path); /* a rerun's log is its own */
    if (sim_init_over(s, data_dir, c->scen[r->scen], &r->ov, out_dir != NULL ? log_path : NULL,
                      res.error, sizeof(res.error)) != 0) {
        free(x);
        return finish(&res, out_dir, quiet);
    }
    s->speed = 0; /* as fast as possible */
    s->rt_priority = 0;
    snprintf(s->files_dir, sizeof(s->files_dir), "/");
    struct evf_prog *prog = NULL;
    bool attached = false;
    if (ops_attach(s, true, res.error, sizeof(res.error)) != 0)
        goto out;
    attached = true;
    s->ops->until_ns = c->until_ns;
    s->tick_hook = camp_tick;
    if ((prog = evf_load_for("/", c->proc[r->proc].path, s, res.error, sizeof(res.error))) ==
            NULL ||
        bind(x, res.error, sizeof(res.error)) != 0)
        goto out;
    pthread_t th;
    if (pthread_create(&th, NULL, sim_thread_main, s) != 0) {
        snprintf(res.error, sizeof(res.error), "cannot start the simulation thread");
        goto out;
    }
    char why[200];
    bool paused = false;
    sim_lock(s);
    sim_start(s, "campaign", why, sizeof(why));
    evf_start(&s->ops->evf, prog, s); /* the runner owns the program now */
    prog = NULL;
    sim_unlock(s);
    for (;;) {
        sim_lock(s);
        bool done = atomic_load(&s->ops->finished);
        if (!done && s->state != SIM_RUNNING) {
            /* A `pause` in the event file: nothing resumes a headless run. */
            paused = true;
            evf_finish(&s->ops->evf, s);
            done = true;
        }
        if (done && s->state == SIM_RUNNING)
            sim_pause(s, "campaign", why, sizeof(why));
        sim_unlock(s);
        if (done)
            break;
        struct timespec ts = {0, 1000000}; /* 1 ms: a short run's end is noticed at once */
        nanosleep(&ts, NULL);
    }
    sim_lock(s);
    atomic_store(&s->stop, true);
    pthread_cond_signal(&s->wake);
    sim_unlock(s);
    pthread_join(th, NULL);
    res.sim_s = NS_TO_S(s->core->t_ns);
    gather_checks(s->ops->evf.prog, &res);
    for (int i = 0; i < c->ncoll; i++) {
        const struct pool *p = x->pool[i];
        if (c->coll[i].kind == CAMP_END && p->e[x->id[i]].valid) {
            x->val[i] = pool_reported(p, x->id[i]);
            x->have[i] = true;
        }
        snprintf(res.val_name[i], CAMP_NAME_MAX, "%s", c->coll[i].name);
        res.val[i] = x->have[i] ? x->val[i] : NAN;
    }
    res.nval = c->ncoll;
    bool failed = false;
    for (int i = 0; i < res.nchecks; i++)
        failed |= !res.checks[i].pass;
    if (x->inj_err[0] != '\0') {
        snprintf(res.error, sizeof(res.error), "%s", x->inj_err);
        failed = true;
    } else if (paused) {
        snprintf(res.error, sizeof(res.error), "the run stopped early: paused at t=%.3f s",
                 res.sim_s);
        failed = true;
    } else if (s->ops->evf.aborted) {
        snprintf(res.error, sizeof(res.error), "the event file was aborted");
        failed = true;
    }
    res.status = failed ? CAMP_FAIL : CAMP_PASS;
    if (failed && out_dir != NULL) {
        /* The final state of a failed run, to restore and look at (`restore FILE`). */
        char runs[CFG_PATH_MAX + 8], name[CAMP_ID_MAX + 8], err[300];
        snprintf(runs, sizeof(runs), "%s/runs", out_dir);
        snprintf(name, sizeof(name), "%s.snap", r->id);
        sim_lock(s);
        if (snap_save(s, ops_anom(s), runs, name, err, sizeof(err)) != 0)
            fprintf(stderr, "artss campaign: %s: snapshot: %s\n", r->id, err);
        sim_unlock(s);
    }
out:
    evf_free(prog);
    if (attached)
        ops_detach(s);
    evlog_flush_file(&s->log);
    sim_destroy(s);
    free(x);
    res.wall_s = (double)(now_ns() - wall0) * 1e-9;
    return finish(&res, out_dir, quiet);
}

int camp_check(const struct camp *c, const char *data_dir, char *err, size_t errlen)
{
    struct camp_sim *x = calloc(1, sizeof(*x));
    if (x == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    x->c = c;
    int rc = 0;
    for (int sc = 0; sc < c->nscen && rc == 0; sc++) {
        /* The first run of the scenario: its overrides show every dispersion path is there. */
        struct camp_run r;
        camp_run_at(c, (long)sc * c->nproc * c->nanom * (long)c->seed_count, &r);
        char why[1200];
        if (sim_init_over(&x->s, data_dir, c->scen[sc], &r.ov, NULL, why, sizeof(why)) != 0) {
            snprintf(err, errlen, "%s: scenario %s: %s", c->path, c->scen_name[sc], why);
            rc = -1;
            break;
        }
        for (int p = 0; p < c->nproc && rc == 0; p++) {
            struct evf_prog *prog = evf_load_for("/", c->proc[p].path, &x->s, why, sizeof(why));
            if (prog == NULL) {
                snprintf(err, errlen, "%s: procedure %s: %s", c->path, c->proc[p].name, why);
                rc = -1;
            }
            evf_free(prog);
        }
        for (int a = 0; a < c->nanom && rc == 0; a++) {
            x->anom = &c->anom[a];
            rc = bind(x, err, errlen);
        }
        sim_destroy(&x->s);
    }
    free(x);
    return rc;
}

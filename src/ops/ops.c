/* The operations commands and the per-tick hook that drives event files, recording and the end
 * of batch runs. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ctl/cl.h"
#include "ctl/ctl_exec.h"
#include "kernel/rthealth.h"
#include "kernel/sim.h"
#include "ops/ops.h"
#include "ops/rec.h"
#include "ops/rec_profile.h"
#include "ops/snap.h"
#include "ops/snap_fleet.h"
#include "util/fconf.h"

/* `init` builds a new core: what belonged to the old one (its event file, anomalies and
 * recording, whose pool ids no longer mean anything) ends here. */
/* Stops the further recordings of a whole-fleet recording. */
static void stop_more(struct ops *o)
{
    for (int i = 0; i < o->nmore; i++)
        rec_stop(o->more[i]);
    free(o->more);
    o->more = NULL;
    o->nmore = 0;
}

static void sync_generation(struct sim *s)
{
    struct ops *o = s->ops;
    if (o->generation == s->generation)
        return;
    o->generation = s->generation;
    if (o->evf.prog != NULL && !o->evf.done)
        evf_abort(&o->evf, s, "the simulation was initialised");
    for (int i = 0; i < CFG_FLEET_MAX; i++)
        if (o->anom[i].n != 0) /* reading an untouched entry keeps it an untouched page */
            o->anom[i].n = 0;
    if (o->rec != NULL) {
        evlog_add(&s->log, s->core->t_ns, EV_WARNING, "rec", NULL,
                  "recording to %s stopped: the simulation was initialised", rec_path(o->rec));
        stop_more(o);
        rec_stop(o->rec);
        o->rec = NULL;
    }
}

static void finish_batch(struct sim *s)
{
    struct ops *o = s->ops;
    evf_finish(&o->evf, s);
    char err[200];
    if (s->state == SIM_RUNNING)
        sim_pause(s, "run", err, sizeof(err));
    atomic_store(&o->finished, true);
}

void ops_tick(struct sim *s)
{
    struct ops *o = s->ops;
    sync_generation(s);
    evf_tick(&o->evf, s);
    if (o->rec != NULL)
        rec_tick(o->rec, sim_sc(s, o->rec_sc));
    for (int i = 0; i < o->nmore; i++) /* a whole fleet: spacecraft 1, 2 ... */
        rec_tick(o->more[i], sim_sc(s, i + 1));
    if (o->batch && !atomic_load(&o->finished)) {
        bool evf_done = o->evf.prog == NULL || o->evf.done;
        if (o->until_ns >= 0 ? s->core->t_ns >= o->until_ns : evf_done)
            finish_batch(s);
    }
}

int ops_attach(struct sim *s, bool batch, char *err, size_t errlen)
{
    struct ops *o = calloc(1, sizeof(*o));
    if (o != NULL)
        o->anom = calloc(CFG_FLEET_MAX, sizeof(*o->anom));
    if (o == NULL || o->anom == NULL) {
        free(o);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    o->generation = s->generation;
    o->batch = batch;
    o->until_ns = -1;
    s->ops = o;
    s->tick_hook = ops_tick;
    return 0;
}

void ops_detach(struct sim *s)
{
    struct ops *o = s->ops;
    if (o == NULL)
        return;
    if (o->rec != NULL) {
        /* The simulation thread has ended: the counts (its waits for the writer) are final. */
        char d[1400];
        rec_describe(o->rec, d, sizeof(d));
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "rec", NULL, "recording ends: %s", d);
    }
    stop_more(o);
    rec_stop(o->rec);
    evf_run_free(&o->evf);
    free(o->anom);
    free(o);
    s->ops = NULL;
    s->tick_hook = NULL;
}

static int event_cmd(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
                     char *err, size_t errlen)
{
    struct ops *o = s->ops;
    const char *sub = cmd->args[0];
    if (strcmp(sub, "load") == 0) {
        if (cmd->nargs < 2) {
            snprintf(err, errlen, "event load: expected the event FILE");
            return -1;
        }
        char why[800];
        struct evf_prog *p = evf_load_for(s->files_dir, cmd->args[1], s, why, sizeof(why));
        if (p == NULL) {
            snprintf(err, errlen, "event load: %s", why);
            evlog_add(&s->log, s->core->t_ns, EV_ERROR, "event", user, "event file refused: %s",
                      why);
            return -1;
        }
        ctl_out_line(out, "loaded %s: %d lines from %d files", cmd->args[1], p->n, p->nfiles);
        evf_start(&o->evf, p, s);
        return 0;
    }
    if (cmd->nargs > 1) {
        snprintf(err, errlen, "event %s: takes no FILE", sub);
        return -1;
    }
    if (strcmp(sub, "abort") == 0) {
        if (o->evf.prog == NULL || o->evf.done) {
            snprintf(err, errlen, "event abort: no event file is running");
            return -1;
        }
        evf_abort(&o->evf, s, "aborted by 'event abort'");
        ctl_out_line(out, "aborted %s at line %d of %d", o->evf.prog->files[0], o->evf.next,
                     o->evf.prog->n);
        return 0;
    }
    if (strcmp(sub, "list") == 0) {
        const struct evf_prog *p = o->evf.prog;
        if (p == NULL)
            return 0;
        static const char *const res[] = {"-", "running", "pass", "FAIL"};
        static const char *const kinds[] = {"", "wait until ", "expect "};
        for (int i = 0; i < p->n; i++) {
            const struct evf_line *l = &p->line[i];
            char where[300];
            evf_where(p, l, where, sizeof(where));
            ctl_out_line(out, "%s %s%s %s%s", where, i == o->evf.next && !o->evf.done ? "> " : "",
                         res[l->result], kinds[l->kind], l->text);
        }
        return 0;
    }
    snprintf(err, errlen, "event: expected load, list or abort, got '%s'", sub);
    return -1;
}

static int anomaly_cmd(struct sim *s, const struct cl_cmd *cmd, const char *user,
                       struct ctl_out *out, char *err, size_t errlen)
{
    const char *sub = cmd->args[0];
    if (strcmp(sub, "list") == 0) {
        if (cmd->nargs > 1) {
            snprintf(err, errlen, "anomaly list: takes no arguments");
            return -1;
        }
        anom_list(s->core, out);
        return 0;
    }
    if (cmd->nargs < 2) {
        snprintf(err, errlen, "anomaly %s: expected the anomaly NAME (see 'anomaly list')", sub);
        return -1;
    }
    if (strcmp(sub, "inject") == 0)
        return anom_inject(ops_anom(s), s, cmd->args[1], cmd->args + 2, cmd->nargs - 2, user, out,
                           err, errlen);
    if (strcmp(sub, "clear") == 0) {
        if (cmd->nargs > 2) {
            snprintf(err, errlen, "anomaly clear: takes only the NAME");
            return -1;
        }
        return anom_clear(ops_anom(s), s, cmd->args[1], user, out, err, errlen);
    }
    snprintf(err, errlen, "anomaly: expected list, inject or clear, got '%s'", sub);
    return -1;
}

/* PATTERNS: each entry matching one at its model's rate; else the profile (NULL: default). */
static int start_recording(struct sim *s, const char *path, const char *profile,
                           const char (*patterns)[256], int npatterns, char *err, size_t errlen)
{
    struct rec_profile *p = malloc(sizeof(*p));
    char why[800];
    int rc = p == NULL ? -1
             : npatterns > 0
                 ? rec_profile_patterns(patterns, npatterns, p, why, sizeof(why))
                 : rec_profile_load(s->core->cfg.spacecraft_dir,
                                    profile != NULL ? profile : "default", p, why, sizeof(why));
    if (rc != 0) {
        snprintf(err, errlen, "record: %s", p == NULL ? "out of memory" : why);
    } else {
        s->ops->rec = rec_start(s, path, p, err, errlen);
        s->ops->rec_sc = s->core->cfg.member; /* in a fleet: the spacecraft the command addresses */
        rc = s->ops->rec == NULL ? -1 : 0;
    }
    free(p);
    return rc;
}

/* NAME with "-SC" before its extension: run.db -> run-C2.db (run -> run-C2). */
static void sc_file(const char *name, const char *sc, char *out, size_t len)
{
    const char *dot = strrchr(name, '.'), *slash = strrchr(name, '/');
    if (dot == NULL || (slash != NULL && dot < slash) || dot == name || dot[-1] == '/')
        dot = name + strlen(name);
    snprintf(out, len, "%.*s-%s%s", (int)(dot - name), name, sc, dot);
}

/* `record start` without a spacecraft in a fleet: every spacecraft into its own file, NAME with
 * the spacecraft's name added, all started at this tick (and stopped together). Any that cannot
 * start stops those already started and removes their files: nothing half-done. */
static int record_fleet(struct sim *s, const struct cl_cmd *cmd, const char *name,
                        const char *profile, const char *user, struct ctl_out *out, char *err,
                        size_t errlen)
{
    struct ops *o = s->ops;
    int n = sim_fleet_count(s);
    if (n > OPS_REC_FLEET_MAX) {
        snprintf(err, errlen,
                 "record start: a fleet of %d: a whole-fleet recording takes at most %d "
                 "spacecraft (one writer thread and file each); record spacecraft by name "
                 "(NAME: record start ...)",
                 n, OPS_REC_FLEET_MAX);
        return -1;
    }
    char(*paths)[FCONF_PATH_MAX] = calloc((size_t)n, sizeof(*paths));
    struct rec **recs = calloc((size_t)n, sizeof(*recs));
    struct sim_core *was = s->core;
    int rc = paths == NULL || recs == NULL ? -1 : 0;
    if (rc != 0)
        snprintf(err, errlen, "record start: out of memory");
    for (int k = 0; k < n && rc == 0; k++) {
        char file[CL_TOKEN_MAX + 80], why[600];
        sc_file(name, sim_sc(s, k)->cfg.sc_name, file, sizeof(file));
        if (fconf_path(s->files_dir, file, true, paths[k], sizeof(paths[k]), why, sizeof(why)) !=
            0) {
            snprintf(err, errlen, "record start: %s", why);
            rc = -1;
            break;
        }
        s->core = sim_sc(s, k); /* the profile and the pool of spacecraft k */
        rc = start_recording(s, paths[k], profile, cmd->args + 1, cmd->nargs - 1, err, errlen);
        if (rc == 0)
            recs[k] = o->rec;
        o->rec = NULL;
        if (rc != 0 && k > 0) { /* name the spacecraft whose recording failed */
            char e2[900];
            snprintf(e2, sizeof(e2), "%s", err);
            snprintf(err, errlen, "%s: %s", sim_sc(s, k)->cfg.sc_name, e2);
        }
    }
    s->core = was;
    if (rc != 0) {
        for (int k = 0; recs != NULL && k < n; k++)
            if (recs[k] != NULL) {
                rec_stop(recs[k]);
                unlink(paths[k]);
            }
        free(recs);
        free(paths);
        return -1;
    }
    o->rec = recs[0];
    o->rec_sc = 0;
    o->nmore = n - 1;
    o->more = n > 1 ? recs : NULL;
    if (n > 1)
        memmove(recs, recs + 1, (size_t)(n - 1) * sizeof(*recs));
    else
        free(recs);
    for (int k = 0; k < n; k++) {
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "rec", user, "recording started: %s (%s)",
                  paths[k], sim_sc(s, k)->cfg.sc_name);
        ctl_out_line(out, "recording %s %s", sim_sc(s, k)->cfg.sc_name, paths[k]);
    }
    free(paths);
    return 0;
}

static int record_cmd(struct sim *s, const struct cl_cmd *cmd, const char *user,
                      struct ctl_out *out, char *err, size_t errlen)
{
    struct ops *o = s->ops;
    const char *sub = cmd->args[0];
    const struct cl_opt *file = cl_get_opt(cmd, "file");
    if (strcmp(sub, "stop") == 0) {
        if (cmd->nargs > 1 || file != NULL) {
            snprintf(err, errlen, "record stop: takes no patterns and no --file");
            return -1;
        }
        if (o->rec == NULL) {
            snprintf(err, errlen, "record stop: not recording");
            return -1;
        }
        char d[1400];
        /* Every spacecraft of a whole-fleet recording at the same tick. */
        for (int i = 0; i < o->nmore; i++) {
            rec_describe(o->more[i], d, sizeof(d));
            rec_stop(o->more[i]);
            o->more[i] = NULL;
            evlog_add(&s->log, s->core->t_ns, EV_INFO, "rec", user, "recording stopped: %s", d);
            ctl_out_line(out, "stopped %s", d);
        }
        stop_more(o);
        rec_describe(o->rec, d, sizeof(d));
        rec_stop(o->rec);
        o->rec = NULL;
        /* The writer has drained everything: the counts are final. */
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "rec", user, "recording stopped: %s", d);
        ctl_out_line(out, "stopped %s", d);
        return 0;
    }
    if (strcmp(sub, "start") != 0) {
        snprintf(err, errlen, "record: expected start or stop, got '%s'", sub);
        return -1;
    }
    if (o->rec != NULL) {
        snprintf(err, errlen, "record start: already recording to %s ('record stop' first)",
                 rec_path(o->rec));
        return -1;
    }
    char name[CL_TOKEN_MAX + 40], path[FCONF_PATH_MAX], why[600];
    if (file != NULL) {
        snprintf(name, sizeof(name), "%s", file->value);
    } else {
        time_t now = time(NULL);
        struct tm tm;
        gmtime_r(&now, &tm);
        strftime(name, sizeof(name), "artss-%Y%m%dT%H%M%SZ.db", &tm);
    }
    if (fconf_path(s->files_dir, name, true, path, sizeof(path), why, sizeof(why)) != 0) {
        snprintf(err, errlen, "record start: %s", why);
        return -1;
    }
    const struct cl_opt *prof = cl_get_opt(cmd, "profile");
    if (prof != NULL && cmd->nargs > 1) {
        snprintf(err, errlen, "record start: give PATTERNs or --profile, not both");
        return -1;
    }
    if (cmd->sc[0] == '\0' && sim_fleet_count(s) > 1)
        return record_fleet(s, cmd, name, prof != NULL ? prof->value : NULL, user, out, err,
                            errlen);
    if (start_recording(s, path, prof != NULL ? prof->value : NULL, cmd->args + 1, cmd->nargs - 1,
                        err, errlen) != 0)
        return -1;
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "rec", user, "recording started: %s", path);
    ctl_out_line(out, "recording %s", path);
    return 0;
}

int ops_record(struct sim *s, const char *path, const char *profile, char *err, size_t errlen)
{
    if (sim_fleet_count(s) > 1) { /* a fleet: as `record start FILE` without a spacecraft */
        struct cl_cmd *cmd = calloc(1, sizeof(*cmd));
        struct ctl_out out;
        ctl_out_init(&out);
        int rc = cmd == NULL ? -1 : 0;
        if (rc != 0)
            snprintf(err, errlen, "record: out of memory");
        else {
            cmd->nargs = 1; /* "start", no patterns: the profile decides */
            rc = record_fleet(s, cmd, path, profile, "run", &out, err, errlen);
        }
        ctl_out_free(&out);
        free(cmd);
        return rc;
    }
    if (start_recording(s, path, profile, NULL, 0, err, errlen) != 0)
        return -1;
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "rec", "run", "recording started: %s", path);
    return 0;
}

static void saved(struct sim *s, const char *name, int64_t t_ns, const char *user,
                  struct ctl_out *out)
{
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", user, "state saved to %s at t=%.3f s",
              name, NS_TO_S(t_ns));
    ctl_out_line(out, "saved %s t=%.3f layout %016llx", name, NS_TO_S(t_ns),
                 (unsigned long long)snap_layout(s));
}

static void restored(struct sim *s, const char *name, const char *user, struct ctl_out *out)
{
    /* Simulation time jumped: pacing starts again from here. */
    s->anchor_wall_ns = rth_now_ns();
    s->anchor_sim_ns = s->core->t_ns;
    evlog_add(&s->log, s->core->t_ns, EV_WARNING, "kernel", user,
              "state restored from %s: t=%.3f s, %d anomalies active", name, NS_TO_S(s->core->t_ns),
              ops_anom(s)->n);
    ctl_out_line(out, "restored %s t=%.3f", name, NS_TO_S(s->core->t_ns));
}

/* Lock held: applies a snapshot file's bytes, one spacecraft's or a whole fleet's (checked
 * completely first either way). */
static int restore_bytes(struct sim *s, const struct cl_cmd *cmd, const unsigned char *ub,
                         size_t len, char *err, size_t errlen)
{
    bool fleet = snapf_is_fleet(ub, len);
    int rc = 0;
    int64_t t_file = 0;
    /* A fleet file restores the whole fleet, whichever spacecraft the command addresses. */
    if (!fleet && sim_fleet_count(s) > 1 && snap_time(ub, len, &t_file) == 0 &&
        t_file != s->core->t_ns) {
        /* One clock for the fleet: one spacecraft cannot jump in time alone. */
        snprintf(err, errlen,
                 "restore: %s is at t=%.3f s, the fleet at t=%.3f s: one spacecraft of a fleet "
                 "restores only at the fleet's time (save and restore the fleet with --fleet)",
                 cmd->args[0], NS_TO_S(t_file), NS_TO_S(s->core->t_ns));
        rc = -1;
    }
    if (rc == 0)
        rc = fleet ? snapf_apply(s, ub, len, cmd->args[0], err, errlen)
                   : snap_apply(s, ops_anom(s), ub, len, cmd->args[0], err, errlen);
    return rc;
}

/* `save --fleet` (lock held): every spacecraft in one file. */
static int save_fleet_locked(struct sim *s, const char *name, char *err, size_t errlen)
{
    unsigned char *buf;
    size_t len;
    char why[600];
    if (snapf_encode(s, &buf, &len, err, errlen) != 0)
        return -1;
    int rc = fconf_write(s->files_dir, name, buf, len, NULL, 0, why, sizeof(why));
    if (rc != 0)
        snprintf(err, errlen, "save: %s", why);
    free(buf);
    return rc;
}

/* The client functions below take the lock more than once: each time, the core is pointed at the
 * spacecraft the command addresses (ctl_run has checked the name) and put back before unlocking. */
static void lock_sc(struct sim *s, const struct cl_cmd *cmd)
{
    sim_lock(s);
    int k = cmd->sc[0] != '\0' ? sim_fleet_find(s, cmd->sc) : 0;
    s->core = sim_sc(s, k > 0 ? k : 0);
}

static void unlock_sc(struct sim *s)
{
    s->core = sim_sc(s, 0);
    sim_unlock(s);
}

/* `save`: the state is copied under the lock, the file written after it. */
static int save_unlocked(struct sim *s, const struct cl_cmd *cmd, const char *user,
                         struct ctl_out *out, char *err, size_t errlen)
{
    unsigned char *buf;
    size_t len;
    char why[600];
    lock_sc(s, cmd);
    uint64_t gen = s->generation;
    bool fleet = cl_get_opt(cmd, "fleet") != NULL;
    int rc = fleet ? snapf_encode(s, &buf, &len, err, errlen)
                   : snap_encode(s, ops_anom(s), &buf, &len, err, errlen);
    int64_t t_ns = s->core->t_ns;
    unlock_sc(s);
    if (rc != 0)
        return -1;
    rc = fconf_write(s->files_dir, cmd->args[0], buf, len, NULL, 0, why, sizeof(why));
    free(buf);
    lock_sc(s, cmd);
    if (rc != 0) {
        snprintf(err, errlen, "save: %s", why);
        evlog_add(&s->log, s->core->t_ns, EV_ERROR, "kernel", user, "%s", err);
    } else if (gen == s->generation) {
        saved(s, cmd->args[0], t_ns, user, out);
    }
    unlock_sc(s);
    return rc == 0 ? 0 : -1;
}

/* `restore`: the file is read before the lock, checked and applied under it. */
static int restore_unlocked(struct sim *s, const struct cl_cmd *cmd, const char *user,
                            struct ctl_out *out, char *err, size_t errlen)
{
    char *buf, why[600];
    size_t len;
    int rc = fconf_read(s->files_dir, cmd->args[0], SNAPF_MAX_BYTES, &buf, &len, NULL, 0, why,
                        sizeof(why));
    if (rc != 0)
        snprintf(err, errlen, "restore: %s", why);
    const unsigned char *ub = (const unsigned char *)buf;
    if (rc == 0 && !snapf_is_fleet(ub, len) && len > SNAP_MAX_BYTES) {
        snprintf(err, errlen, "restore: %s: %zu bytes is more than a snapshot can be", cmd->args[0],
                 len);
        rc = -1;
    }
    lock_sc(s, cmd);
    sync_generation(s);
    if (rc == 0)
        rc = restore_bytes(s, cmd, ub, len, err, errlen);
    if (rc != 0)
        evlog_add(&s->log, s->core->t_ns, EV_ERROR, "kernel", user, "%s", err);
    else
        restored(s, cmd->args[0], user, out);
    unlock_sc(s);
    free(buf);
    return rc;
}

/* `event load`: the files are read and parsed against a copy of the pool taken under the lock;
 * the program starts under the lock if no init replaced the core in between. */
static int event_load_unlocked(struct sim *s, const struct cl_cmd *cmd, const char *user,
                               struct ctl_out *out, char *err, size_t errlen)
{
    struct pool *pool = malloc(sizeof(*pool));
    if (pool == NULL) {
        snprintf(err, errlen, "event load: out of memory");
        return -1;
    }
    lock_sc(s, cmd);
    uint64_t gen = s->generation;
    memcpy(pool, &s->core->pool, sizeof(*pool));
    struct simtime_epoch epoch = s->core->epoch;
    unlock_sc(s);
    char why[800];
    struct evf_prog *p = cmd->nargs < 2
                             ? NULL
                             : evf_load(s->files_dir, cmd->args[1], pool, &epoch, why, sizeof(why));
    free(pool);
    lock_sc(s, cmd);
    int rc = 0;
    if (cmd->nargs < 2) {
        snprintf(err, errlen, "event load: expected the event FILE");
        rc = -1;
    } else if (p == NULL || gen != s->generation ||
               evf_check_prog(p, s->core, why, sizeof(why)) != 0 ||
               evf_bind_fleet(p, s, why, sizeof(why)) != 0) {
        if (p != NULL && gen != s->generation)
            snprintf(why, sizeof(why), "the simulation was initialised while it loaded");
        snprintf(err, errlen, "event load: %s", why);
        evlog_add(&s->log, s->core->t_ns, EV_ERROR, "event", user, "event file refused: %s", why);
        evf_free(p);
        rc = -1;
    } else {
        sync_generation(s);
        ctl_out_line(out, "loaded %s: %d lines from %d files", cmd->args[1], p->n, p->nfiles);
        evf_start(&s->ops->evf, p, s);
    }
    unlock_sc(s);
    return rc;
}

int ops_exec_unlocked(struct sim *s, const struct cl_cmd *cmd, const char *user,
                      struct ctl_out *out, char *err, size_t errlen)
{
    if (s->ops != NULL && cmd->verb == CL_SAVE)
        return save_unlocked(s, cmd, user, out, err, errlen);
    if (s->ops != NULL && cmd->verb == CL_RESTORE)
        return restore_unlocked(s, cmd, user, out, err, errlen);
    if (s->ops != NULL && cmd->verb == CL_EVENT && strcmp(cmd->args[0], "load") == 0)
        return event_load_unlocked(s, cmd, user, out, err, errlen);
    lock_sc(s, cmd);
    int rc = ops_exec(s, cmd, user, out, err, errlen);
    unlock_sc(s);
    return rc;
}

int ops_exec(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
             char *err, size_t errlen)
{
    const char *word = cl_verb_word(cmd->verb);
    if (s->ops == NULL) {
        snprintf(err, errlen, "%s: not available in this program", word);
        return -1;
    }
    sync_generation(s);
    if (cmd->verb == CL_EVENT && s->core != sim_sc(s, 0)) {
        /* Event files follow the first spacecraft's pool (their commands may address any). */
        snprintf(err, errlen, "%s: acts on the fleet's first spacecraft %s only, not on %s", word,
                 sim_sc(s, 0)->cfg.sc_name, s->core->cfg.sc_name);
        return -1;
    }
    switch (cmd->verb) {
    case CL_EVENT:
        return event_cmd(s, cmd, user, out, err, errlen);
    case CL_ANOMALY:
        return anomaly_cmd(s, cmd, user, out, err, errlen);
    case CL_RECORD:
        return record_cmd(s, cmd, user, out, err, errlen);
    case CL_SAVE:
        if (cl_get_opt(cmd, "fleet") != NULL
                ? save_fleet_locked(s, cmd->args[0], err, errlen) != 0
                : snap_save(s, ops_anom(s), s->files_dir, cmd->args[0], err, errlen) != 0)
            return -1;
        saved(s, cmd->args[0], s->core->t_ns, user, out);
        return 0;
    case CL_RESTORE: {
        char *buf, why[600];
        size_t len;
        int rc = fconf_read(s->files_dir, cmd->args[0], SNAPF_MAX_BYTES, &buf, &len, NULL, 0, why,
                            sizeof(why));
        if (rc != 0) {
            snprintf(err, errlen, "restore: %s", why);
        } else {
            rc = restore_bytes(s, cmd, (const unsigned char *)buf, len, err, errlen);
            free(buf);
        }
        if (rc != 0) {
            evlog_add(&s->log, s->core->t_ns, EV_ERROR, "kernel", user, "%s", err);
            return -1;
        }
        restored(s, cmd->args[0], user, out);
        return 0;
    }
    default:
        snprintf(err, errlen, "%s: not an operations command", word);
        return -1;
    }
}

void ops_status(struct sim *s, struct ctl_out *out)
{
    struct ops *o = s->ops;
    if (o == NULL)
        return;
    sync_generation(s);
    const struct evf_run *r = &o->evf;
    if (r->prog == NULL)
        ctl_out_line(out, "event_file none");
    else
        ctl_out_line(out, "event_file %s %s line %d of %d, %d passed, %d failed, %d command errors",
                     r->prog->files[0],
                     r->aborted ? "aborted"
                     : r->done  ? "done"
                                : "running",
                     r->next, r->prog->n, r->passed, r->failed, r->cmd_errors);
    anom_status(ops_anom(s), s->core, out);
    if (o->rec != NULL) {
        char d[1400];
        rec_describe(o->rec, d, sizeof(d));
        ctl_out_line(out, "%s", d);
        for (int i = 0; i < o->nmore; i++) {
            rec_describe(o->more[i], d, sizeof(d));
            ctl_out_line(out, "%s", d);
        }
    } else {
        ctl_out_line(out, "recording off");
    }
}

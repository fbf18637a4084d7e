/* The commands that act on the simulator itself: status, run control, pool access, telemetry
 * modification, the log, help. */
#include "ctl/ctl_exec.h"

#include "ops/ops.h"
#include "tmtc/tms.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void ctl_out_init(struct ctl_out *o)
{
    sb_init(&o->sb);
    o->n = 0;
}

void ctl_out_free(struct ctl_out *o)
{
    sb_free(&o->sb);
}

void ctl_out_line(struct ctl_out *o, const char *fmt, ...)
{
    char line[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof(line), fmt, ap);
    va_end(ap);
    sb_printf(&o->sb, "%s\n", line);
    o->n++;
}

void ctl_format_entry(const struct pool_entry *e, char *buf, size_t len)
{
    double shown = e->forced ? e->forced_eng : e->eng;
    int n = snprintf(buf, len, "%s %.10g %s t=%.3f %s", e->name, shown,
                     e->unit[0] != '\0' ? e->unit : "-", (double)e->t_ns * 1e-9,
                     e->valid ? "valid" : "invalid");
    if (e->forced && n > 0 && (size_t)n < len)
        snprintf(buf + n, len - (size_t)n, " forced true=%.10g", e->eng);
}

/* TM parameters out of their limits now (soft or hard): the spacecraft's alarms. */
static int alarms(const struct sim_core *c)
{
    return c->tms != NULL ? tms_alarms(c->tms) : 0;
}

/* One line per spacecraft of the fleet, for `status` and `sc`. */
static void fleet_lines(struct sim *s, struct ctl_out *o)
{
    ctl_out_line(o, "fleet %d workers %d", sim_fleet_count(s), sim_workers_count(s));
    for (int i = 0; i < sim_fleet_count(s); i++) {
        const struct sim_core *c = sim_sc(s, i);
        int32_t forced = pool_forced_count(&c->pool);
        int anomalies = s->ops != NULL ? s->ops->anom[c->cfg.member].n : 0;
        ctl_out_line(o, "sc %s spacecraft %s ticks %lld forced %d anomalies %d alarms %d%s%s%s",
                     c->cfg.sc_name, c->cfg.sc->name, (long long)c->tick, forced, anomalies,
                     alarms(c), c == s->core ? " current" : "", c->halted ? " halted " : "",
                     c->halted ? c->models[c->halt_model].def->name : "");
    }
}

static void status(struct sim *s, struct ctl_out *o)
{
    const struct sim_core *c = s->core;
    const struct rthealth *h = &s->health;
    char utc[40];
    simtime_format_utc(&c->epoch, c->t_ns, utc, sizeof(utc));
    ctl_out_line(o, "state %s", sim_state_name(s->state));
    ctl_out_line(o, "scenario %s %s", c->cfg.scen->name, c->cfg.scenario_path);
    ctl_out_line(o, "spacecraft %s", c->cfg.sc->name);
    if (s->nfleet > 1)
        ctl_out_line(o, "sc %s (%d of a fleet of %d)", c->cfg.sc_name, c->cfg.member + 1,
                     s->nfleet);
    ctl_out_line(o, "sim_time %s", utc);
    ctl_out_line(o, "elapsed_s %.3f", NS_TO_S(c->t_ns));
    if (s->speed == 0)
        ctl_out_line(o, "speed asked max achieved %.2f", h->speed);
    else
        ctl_out_line(o, "speed asked %g achieved %.3f", s->speed, h->speed);
    ctl_out_line(o, "ticks %lld", (long long)c->tick);
    ctl_out_line(o, "late_ticks %llu of %llu paced, slips %llu", (unsigned long long)h->late,
                 (unsigned long long)h->paced, (unsigned long long)h->slips);
    ctl_out_line(o, "lateness_us p50 %.1f p99 %.1f max %.1f",
                 (double)rth_percentile_ns(h, 50) / 1e3, (double)rth_percentile_ns(h, 99) / 1e3,
                 (double)h->max_late_ns / 1e3);
    ctl_out_line(o, "cpu_load_pct %.2f peak %.2f", h->load_pct, h->peak_load_pct);
    if (s->rt_active)
        ctl_out_line(o, "scheduling fifo %d", s->rt_priority);
    else
        ctl_out_line(o, "scheduling normal");
    char models[600] = "";
    size_t off = 0;
    for (int i = 0; i < c->nmodels && off < sizeof(models); i++)
        off += (size_t)snprintf(models + off, sizeof(models) - off, "%s%s/%lldms", i > 0 ? " " : "",
                                c->models[i].def->name,
                                (long long)(c->models[i].def->period_ns / 1000000));
    ctl_out_line(o, "models %d %s", c->nmodels, models);
    ctl_out_line(o, "pool_entries %d", c->pool.count);
    int32_t forced = pool_forced_count(&c->pool);
    ctl_out_line(o, "forced %d%s", forced, forced > 0 ? " (telemetry modification active)" : "");
    for (pool_id i = 0; i < c->pool.count; i++)
        if (c->pool.e[i].forced)
            ctl_out_line(o, "forced_entry %s %.10g", c->pool.e[i].name, c->pool.e[i].forced_eng);
    ops_status(s, o);
    if (s->nfleet > 1)
        fleet_lines(s, o);
}

static void list_cb(const struct pool_entry *e, void *ctx)
{
    ctl_out_line(ctx, "%s %s %s", e->name, e->unit[0] != '\0' ? e->unit : "-", e->owner);
}

static int get(struct sim *s, const struct cl_cmd *cmd, struct ctl_out *o, char *err, size_t errlen)
{
    struct pool *p = &s->core->pool;
    /* Check every name first: one unknown name changes nothing and returns nothing. */
    for (int i = 0; i < cmd->nargs; i++) {
        if (pool_find(p, cmd->args[i]) < 0) {
            snprintf(err, errlen, "get: no pool entry '%s' (see 'list')", cmd->args[i]);
            return -1;
        }
    }
    for (int i = 0; i < cmd->nargs; i++) {
        char line[300];
        ctl_format_entry(&p->e[pool_find(p, cmd->args[i])], line, sizeof(line));
        ctl_out_line(o, "%s", line);
    }
    return 0;
}

static int set(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *o,
               char *err, size_t errlen)
{
    struct pool *p = &s->core->pool;
    pool_id id = pool_find(p, cmd->args[0]);
    if (id < 0) {
        snprintf(err, errlen, "set: no pool entry '%s' (see 'list')", cmd->args[0]);
        return -1;
    }
    pool_force(p, id, cmd->num[1]);
    evlog_add(&s->log, s->core->t_ns, EV_WARNING, "ctl", user,
              "telemetry modification: %s forced to %.10g %s (true value %.10g)", cmd->args[0],
              cmd->num[1], p->e[id].unit, p->e[id].eng);
    char line[300];
    ctl_format_entry(&p->e[id], line, sizeof(line));
    ctl_out_line(o, "%s", line);
    return 0;
}

static int release(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *o,
                   char *err, size_t errlen)
{
    struct pool *p = &s->core->pool;
    if (cl_get_opt(cmd, "all") != NULL) {
        int n = 0;
        for (pool_id i = 0; i < p->count; i++) {
            if (p->e[i].forced) {
                pool_release(p, i);
                ctl_out_line(o, "%s released", p->e[i].name);
                n++;
            }
        }
        evlog_add(&s->log, s->core->t_ns, EV_INFO, "ctl", user,
                  "telemetry modification: all %d forced entries released", n);
        return 0;
    }
    if (cmd->nargs == 0) {
        snprintf(err, errlen, "release: give a pool entry NAME or --all");
        return -1;
    }
    pool_id id = pool_find(p, cmd->args[0]);
    if (id < 0) {
        snprintf(err, errlen, "release: no pool entry '%s' (see 'list')", cmd->args[0]);
        return -1;
    }
    if (!p->e[id].forced) {
        snprintf(err, errlen, "release: %s is not forced", cmd->args[0]);
        return -1;
    }
    pool_release(p, id);
    evlog_add(&s->log, s->core->t_ns, EV_INFO, "ctl", user,
              "telemetry modification: %s released (reports %.10g %s again)", cmd->args[0],
              p->e[id].eng, p->e[id].unit);
    ctl_out_line(o, "%s released", cmd->args[0]);
    return 0;
}

static int show_log(struct sim *s, const struct cl_cmd *cmd, struct ctl_out *o, char *err,
                    size_t errlen)
{
    const struct cl_opt *last = cl_get_opt(cmd, "last");
    const struct cl_opt *sev = cl_get_opt(cmd, "severity");
    int want = last != NULL ? (int)last->num : 20;
    enum ev_severity min = EV_DEBUG;
    if (sev != NULL && ev_severity_parse(sev->value, &min) != 0) {
        snprintf(err, errlen, "log: --severity: expected debug, info, warning or error, got '%s'",
                 sev->value);
        return -1;
    }
    struct ev_entry *all = malloc(sizeof(*all) * EVLOG_RING);
    if (all == NULL) {
        snprintf(err, errlen, "log: out of memory");
        return -1;
    }
    int n = evlog_since(&s->log, 0, all, EVLOG_RING);
    /* The first of the last WANT entries at or above the severity asked. */
    int first = n, matched = 0;
    while (first > 0 && matched < want)
        if (all[--first].sev >= min)
            matched++;
    for (int i = first; i < n; i++) {
        if (all[i].sev < min)
            continue;
        char line[EVLOG_TEXT_MAX + 128];
        ev_format(&all[i], &s->core->epoch, line, sizeof(line));
        ctl_out_line(o, "%s", line);
    }
    free(all);
    return 0;
}

static int help(const struct cl_cmd *cmd, struct ctl_out *o, char *err, size_t errlen)
{
    char text[4096];
    if (cmd->nargs == 0) {
        int n;
        const struct cl_verbspec *g = cl_grammar(&n);
        for (int i = 0; i < n; i++) {
            cl_help_index_line(&g[i], text, sizeof(text));
            ctl_out_line(o, "%s", text);
        }
        return 0;
    }
    const struct cl_verbspec *v = cl_lookup(cmd->args[0]);
    if (v == NULL) {
        snprintf(err, errlen, "help: no command '%s' (try 'help')", cmd->args[0]);
        return -1;
    }
    /* The text holds several lines; each becomes a data line. */
    cl_help_text(v, text, sizeof(text));
    for (char *line = text, *nl; line != NULL; line = nl != NULL ? nl + 1 : NULL) {
        nl = strchr(line, '\n');
        if (nl != NULL)
            *nl = '\0';
        ctl_out_line(o, "%s", line);
    }
    return 0;
}

static int telecommand(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *o,
                       char *err, size_t errlen)
{
    struct sim_core *c = s->core;
    if (c->tms == NULL) {
        snprintf(err, errlen, "tc: spacecraft %s has no telecommand database", c->cfg.sc->name);
        return -1;
    }
    struct tc_cmd tc;
    char why[300];
    if (tms_tc_by_name(c->tms, c, s->state == SIM_RUNNING, cmd->args[0],
                       cmd->nargs > 1 ? cmd->args[1] : NULL, user, &s->log, &tc, why,
                       sizeof(why)) != 0) {
        snprintf(err, errlen, "tc: %s", why);
        return -1;
    }
    ctl_out_line(o, "accepted %s opcode 0x%04X data %u: executes on the next subsystem tick",
                 tc.mnemonic, tc.opcode, (unsigned)tc.raw);
    return 0;
}

static int dwell(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *o,
                 char *err, size_t errlen)
{
    struct sim_core *c = s->core;
    if (c->tms == NULL) {
        snprintf(err, errlen, "dwell: spacecraft %s has no telemetry database", c->cfg.sc->name);
        return -1;
    }
    const char *names[CL_MAX_ARGS];
    for (int i = 0; i < cmd->nargs; i++)
        names[i] = cmd->args[i];
    char why[300];
    if (tms_dwell_select(c->tms, names, cmd->nargs, why, sizeof(why)) != 0) {
        snprintf(err, errlen, "dwell: %s", why);
        return -1;
    }
    bool off = strcmp(names[0], "off") == 0;
    evlog_add(&s->log, c->t_ns, EV_INFO, "tm", user, off ? "dwell off" : "dwell on %s%s%s%s%s%s%s",
              names[0], cmd->nargs > 1 ? " " : "", cmd->nargs > 1 ? names[1] : "",
              cmd->nargs > 2 ? " " : "", cmd->nargs > 2 ? names[2] : "", cmd->nargs > 3 ? " " : "",
              cmd->nargs > 3 ? names[3] : "");
    ctl_out_line(o, off ? "dwell off" : "dwell on: %d parameters every 0.25 s", cmd->nargs);
    return 0;
}

static bool same_pool(const struct pool *a, const struct pool *b)
{
    if (a->count != b->count)
        return false;
    for (pool_id i = 0; i < a->count; i++)
        if (strcmp(a->e[i].name, b->e[i].name) != 0)
            return false;
    return true;
}

/* `init NAME:`: spacecraft NAME of the fleet alone is built again from its scenario entry (as
 * `init` would build it, --set included) and brought up to the fleet's time by running it from
 * the epoch on its own, without the lock and with its log lines kept apart (they are past), then
 * swapped in at the tick the fleet has reached. Its run is then the same spacecraft's solo run,
 * without the commands and anomalies it had; the other spacecraft are not touched. A recording
 * holds its spacecraft, so none may run meanwhile. */
static int init_member(struct sim *s, const char *arg, const char *user, struct ctl_out *out,
                       char *err, size_t errlen)
{
    char sc[CFG_SCNAME_MAX], scenario[CFG_PATH_MAX + 32];
    size_t n = strlen(arg) - 1; /* without its ':' */
    if (n == 0 || n >= sizeof(sc)) {
        snprintf(err, errlen, "init %.40s: expected a spacecraft's fleet name before ':'", arg);
        return -1;
    }
    memcpy(sc, arg, n);
    sc[n] = '\0';
    sim_lock(s);
    int k = sim_fleet_find(s, sc);
    const char *why = NULL;
    if (sim_fleet_count(s) < 2)
        why = "restarts one spacecraft of a fleet; this simulation runs one (init restarts it)";
    else if (k < 0)
        why = "the fleet has no such spacecraft";
    else if (s->ops != NULL && s->ops->rec != NULL)
        why = "a recording is running (record stop first): it holds the spacecraft it records";
    if (why != NULL) {
        sim_unlock(s);
        snprintf(err, errlen, "init %s: %s", arg, why);
        return -1;
    }
    snprintf(scenario, sizeof(scenario), "%s", sim_sc(s, k)->cfg.scenario_path);
    const struct cfg_overrides *ov = strcmp(scenario, s->start_scenario) == 0 ? &s->start_ov : NULL;
    uint64_t gen = s->generation;
    int64_t target = sim_sc(s, k)->tick;
    sim_unlock(s);
    int pre = snprintf(err, errlen, "init %s: ", arg);
    struct evlog *past = malloc(sizeof(*past));
    if (past == NULL || evlog_init(past, NULL, err + pre, errlen - (size_t)pre) != 0) {
        free(past);
        return -1;
    }
    struct sim_core *fresh =
        sim_core_build_at(s->data_dir, scenario, k, ov, &s->log, err + pre, errlen - (size_t)pre);
    if (fresh == NULL) {
        evlog_close(past);
        free(past);
        return -1;
    }
    while (fresh->tick < target) /* the long part, while the fleet runs on */
        sim_core_tick(fresh, past);
    sim_lock(s);
    struct sim_core *old = NULL;
    if (s->generation != gen || sim_fleet_find(s, sc) != k) {
        snprintf(err, errlen, "init %s: the simulation was initialised meanwhile; nothing changed",
                 arg);
        old = fresh;
    } else if (!same_pool(&fresh->pool, &s->fleet[k]->pool)) {
        /* Links, watches, event files and the console keep pool ids by spacecraft: the new
         * one must have the same entries in the same places. */
        snprintf(err, errlen,
                 "init %s: its spacecraft data changed since the fleet was built (other pool "
                 "entries); init the whole fleet",
                 arg);
        old = fresh;
    } else {
        old = s->fleet[k];
        while (fresh->tick < old->tick) /* the few ticks the fleet ran meanwhile */
            sim_core_tick(fresh, past);
        if (fresh->tms != NULL)
            tms_restart_floor(fresh->tms);
        s->fleet[k] = fresh;
        if (s->core == old)
            s->core = fresh;
        if (s->log.epoch == &old->epoch)
            s->log.epoch = &fresh->epoch;
        if (s->ops != NULL)
            s->ops->anom[fresh->cfg.member].n = 0;
        evlog_add(&s->log, fresh->t_ns, EV_WARNING, "kernel", user,
                  "spacecraft %s restarted from its initial conditions: its run since the epoch "
                  "replayed alone without commands (%lld ticks); the rest of the fleet untouched",
                  sc, (long long)fresh->tick);
        ctl_out_line(out, "sc %s restarted ticks %lld", sc, (long long)fresh->tick);
    }
    bool ok = old != fresh;
    sim_unlock(s);
    sim_core_free(old);
    evlog_close(past);
    free(past);
    return ok ? 0 : -1;
}

int ctl_init(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
             char *err, size_t errlen)
{
    size_t alen = cmd->nargs > 0 ? strlen(cmd->args[0]) : 0;
    if (alen > 0 && cmd->args[0][alen - 1] == ':')
        return init_member(s, cmd->args[0], user, out, err, errlen);
    char scenario[CFG_PATH_MAX + 32];
    sim_lock(s);
    snprintf(scenario, sizeof(scenario), "%s", s->core->cfg.scenario_path);
    sim_unlock(s);
    if (cmd->nargs > 0)
        snprintf(scenario, sizeof(scenario), "%s", cmd->args[0]);
    int pre = snprintf(err, errlen, "init: ");
    int n = 0;
    /* `init` alone resets to the start configuration, --set included; a scenario named
     * explicitly loads as its files say. */
    const struct cfg_overrides *ov =
        cmd->nargs == 0 && strcmp(scenario, s->start_scenario) == 0 ? &s->start_ov : NULL;
    struct sim_core **fresh =
        sim_fleet_build(s->data_dir, scenario, ov, &s->log, &n, err + pre, errlen - (size_t)pre);
    if (fresh == NULL)
        return -1;
    sim_lock(s);
    if (n < s->fleet_min) {
        snprintf(err, errlen,
                 "init: %s has %d spacecraft; this artss serves TTC links for %d (restart artss "
                 "for a smaller fleet)",
                 scenario, n, s->fleet_min);
        sim_unlock(s);
        sim_fleet_free(fresh, n);
        return -1;
    }
    struct sim_core **old;
    int oldn;
    sim_replace_fleet(s, fresh, n, user, &old, &oldn);
    if (n > 1)
        ctl_out_line(out, "scenario %s fleet %d state ready", fresh[0]->cfg.scen->name, n);
    else
        ctl_out_line(out, "scenario %s spacecraft %s state ready", fresh[0]->cfg.scen->name,
                     fresh[0]->cfg.sc->name);
    sim_unlock(s);
    sim_fleet_free(old, oldn);
    return 0;
}

int ctl_exec(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
             char *err, size_t errlen)
{
    switch (cmd->verb) {
    case CL_STATUS:
        status(s, out);
        return 0;
    case CL_START:
        return sim_start(s, user, err, errlen);
    case CL_PAUSE:
        return sim_pause(s, user, err, errlen);
    case CL_CONTINUE:
        return sim_continue(s, user, err, errlen);
    case CL_SPEED:
        sim_set_speed(s, cmd->num[0], user);
        if (cmd->num[0] == 0)
            ctl_out_line(out, "speed max");
        else
            ctl_out_line(out, "speed %g", cmd->num[0]);
        return 0;
    case CL_LIST:
        pool_match(&s->core->pool, cmd->nargs > 0 ? cmd->args[0] : NULL, list_cb, out);
        return 0;
    case CL_GET:
        return get(s, cmd, out, err, errlen);
    case CL_SET:
        return set(s, cmd, user, out, err, errlen);
    case CL_RELEASE:
        return release(s, cmd, user, out, err, errlen);
    case CL_LOG:
        return show_log(s, cmd, out, err, errlen);
    case CL_SC:
        if (cmd->nargs > 0) {
            int k = sim_fleet_find(s, cmd->args[0]);
            if (k < 0) {
                snprintf(err, errlen, "sc: no spacecraft '%s' in the fleet (see 'sc')",
                         cmd->args[0]);
                return -1;
            }
            ctl_out_line(out, "sc %s spacecraft %s", cmd->args[0], sim_sc(s, k)->cfg.sc->name);
            return 0;
        }
        fleet_lines(s, out);
        return 0;
    case CL_HELP:
        return help(cmd, out, err, errlen);
    case CL_TC:
        return telecommand(s, cmd, user, out, err, errlen);
    case CL_DWELL:
        return dwell(s, cmd, user, out, err, errlen);
    case CL_EVENT:
    case CL_ANOMALY:
    case CL_SAVE:
    case CL_RESTORE:
    case CL_RECORD:
        return ops_exec(s, cmd, user, out, err, errlen);
    default:
        snprintf(err, errlen, "%s: not handled here", cl_verb_word(cmd->verb));
        return -1;
    }
}

int ctl_target(struct sim *s, const struct cl_cmd *cmd, char *err, size_t errlen)
{
    if (cmd->sc[0] == '\0')
        return 0;
    int k = sim_fleet_find(s, cmd->sc);
    if (k < 0) {
        if (s->nfleet > 1)
            snprintf(err, errlen, "%s: no spacecraft '%s' in the fleet (see 'sc')",
                     cl_verb_word(cmd->verb), cmd->sc);
        else
            snprintf(err, errlen, "%s: no spacecraft '%s': this simulation runs only '%s'",
                     cl_verb_word(cmd->verb), cmd->sc, sim_sc(s, 0)->cfg.sc_name);
    }
    return k;
}

int ctl_run(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *out,
            char *err, size_t errlen)
{
    if (cmd->sc[0] != '\0') { /* the fleet's names, read under the lock; none to check without */
        sim_lock(s);
        int k = ctl_target(s, cmd, err, errlen);
        sim_unlock(s);
        if (k < 0)
            return -1;
    }
    if (cmd->verb == CL_SAVE || cmd->verb == CL_RESTORE || cmd->verb == CL_EVENT)
        return ops_exec_unlocked(s, cmd, user, out, err, errlen);
    if (cmd->verb == CL_HELP) /* reads the grammar only: no reason to make the simulation wait */
        return ctl_exec(s, cmd, user, out, err, errlen);
    sim_lock(s);
    /* The command addresses spacecraft k: core points at it for the command's duration only. */
    int k = ctl_target(s, cmd, err, errlen);
    int rc = -1;
    if (k >= 0) {
        s->core = sim_sc(s, k);
        rc = ctl_exec(s, cmd, user, out, err, errlen);
        s->core = sim_sc(s, 0);
    }
    sim_unlock(s);
    return rc;
}

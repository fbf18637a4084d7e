/* Anomalies: resolving a (possibly qualified) name to a model's failure mode, checking its
 * parameters against the declared ranges, calling the model, and keeping the active set. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "ctl/ctl_exec.h"
#include "kernel/sim.h"
#include "ops/anom.h"

void anom_list(const struct sim_core *c, struct ctl_out *o)
{
    for (int m = 0; m < c->nmodels; m++) {
        const struct model_def *d = c->models[m].def;
        for (int k = 0; k < d->nanomalies; k++) {
            const struct model_anomaly *a = &d->anomalies[k];
            char params[600] = "";
            size_t off = 0;
            for (int p = 0; p < a->nparams && off < sizeof(params); p++) {
                const struct model_anomaly_param *ap = &a->params[p];
                off += (size_t)snprintf(params + off, sizeof(params) - off, " %s=%g[%g..%g]%s%s",
                                        ap->name, ap->def, ap->min, ap->max,
                                        ap->unit != NULL && ap->unit[0] ? "" : "",
                                        ap->unit != NULL ? ap->unit : "");
            }
            ctl_out_line(o, "%s.%s model %s%s : %s", d->name, a->name, d->name, params,
                         a->description != NULL ? a->description : "");
        }
    }
}

/* Finds NAME; returns 0 with *model and *index, or -1 with the reason. */
static int resolve(const struct sim_core *c, const char *name, int *model, int *index, char *err,
                   size_t errlen)
{
    const char *dot = strchr(name, '.');
    int found = 0;
    char which[400] = "";
    size_t off = 0;
    for (int m = 0; m < c->nmodels; m++) {
        const struct model_def *d = c->models[m].def;
        const char *an = name;
        if (dot != NULL) {
            if (strlen(d->name) != (size_t)(dot - name) ||
                strncasecmp(d->name, name, (size_t)(dot - name)) != 0)
                continue;
            an = dot + 1;
        }
        for (int k = 0; k < d->nanomalies; k++) {
            if (strcasecmp(d->anomalies[k].name, an) != 0)
                continue;
            *model = m;
            *index = k;
            found++;
            if (off < sizeof(which))
                off += (size_t)snprintf(which + off, sizeof(which) - off, "%s%s.%s",
                                        off > 0 ? ", " : "", d->name, d->anomalies[k].name);
        }
    }
    if (found == 1)
        return 0;
    if (found == 0)
        snprintf(err, errlen, "no anomaly '%s' (see 'anomaly list')", name);
    else
        snprintf(err, errlen, "anomaly '%.64s' is ambiguous: name one of %.150s", name, which);
    return -1;
}

static struct model_ctx ctx_of(struct sim *s, int m)
{
    struct sim_core *c = s->core;
    struct model_ctx ctx = {.t_ns = c->t_ns,
                            .dt_ns = c->models[m].def->period_ns,
                            .pool = &c->pool,
                            .time = &c->epoch,
                            .log = &s->log,
                            .sc = sim_core_log_name(c),
                            .seed = c->models[m].seed};
    return ctx;
}

static int find_active(const struct anom_set *set, int m, int k)
{
    for (int i = 0; i < set->n; i++)
        if (set->a[i].model == m && set->a[i].index == k)
            return i;
    return -1;
}

static void format_args(const struct model_anomaly *a, const double *args, char *buf, size_t len)
{
    size_t off = 0;
    buf[0] = '\0';
    for (int p = 0; p < a->nparams && off < len; p++)
        off += (size_t)snprintf(buf + off, len - off, " %s=%g", a->params[p].name, args[p]);
}

int anom_parse(const struct sim_core *c, const char *name, const char (*kv)[256], int nkv, int *mp,
               int *kp, double *args, char *err, size_t errlen)
{
    int m, k;
    char why[300];
    if (resolve(c, name, &m, &k, why, sizeof(why)) != 0) {
        snprintf(err, errlen, "anomaly inject: %s", why);
        return -1;
    }
    const struct model_def *d = c->models[m].def;
    const struct model_anomaly *a = &d->anomalies[k];
    if (a->nparams > ANOM_MAX_PARAMS) {
        snprintf(err, errlen, "anomaly inject: %s.%s declares more than %d parameters", d->name,
                 a->name, ANOM_MAX_PARAMS);
        return -1;
    }
    for (int p = 0; p < a->nparams; p++)
        args[p] = a->params[p].def;
    for (int i = 0; i < nkv; i++) {
        const char *eq = strchr(kv[i], '=');
        int p = 0;
        if (eq != NULL)
            while (p < a->nparams &&
                   (strlen(a->params[p].name) != (size_t)(eq - kv[i]) ||
                    strncasecmp(a->params[p].name, kv[i], (size_t)(eq - kv[i])) != 0))
                p++;
        if (eq == NULL || p == a->nparams) {
            char names[300] = "";
            size_t off = 0;
            for (int q = 0; q < a->nparams && off < sizeof(names); q++)
                off += (size_t)snprintf(names + off, sizeof(names) - off, "%s%s", q ? ", " : "",
                                        a->params[q].name);
            snprintf(err, errlen,
                     "anomaly inject: %s.%s: '%s': expected PARAM=VALUE with PARAM one of: %s",
                     d->name, a->name, kv[i],
                     a->nparams > 0 ? names : "(none: it takes no parameters)");
            return -1;
        }
        char *end;
        double v = strtod(eq + 1, &end);
        const struct model_anomaly_param *ap = &a->params[p];
        if (end == eq + 1 || *end != '\0' || !isfinite(v) ||
            (ap->min < ap->max && (v < ap->min || v > ap->max))) {
            snprintf(err, errlen,
                     "anomaly inject: %s.%s: %s: expected a number from %g to %g%s%s, got '%s'",
                     d->name, a->name, ap->name, ap->min, ap->max,
                     ap->unit != NULL && ap->unit[0] ? " " : "", ap->unit != NULL ? ap->unit : "",
                     eq + 1);
            return -1;
        }
        args[p] = v;
    }
    *mp = m;
    *kp = k;
    return 0;
}

int anom_inject(struct anom_set *set, struct sim *s, const char *name, const char (*kv)[256],
                int nkv, const char *user, struct ctl_out *o, char *err, size_t errlen)
{
    struct sim_core *c = s->core;
    int m, k;
    char why[300];
    double args[ANOM_MAX_PARAMS];
    if (anom_parse(c, name, kv, nkv, &m, &k, args, err, errlen) != 0)
        return -1;
    const struct model_def *d = c->models[m].def;
    const struct model_anomaly *a = &d->anomalies[k];
    int slot = find_active(set, m, k);
    if (slot < 0 && set->n >= ANOM_MAX_ACTIVE) {
        snprintf(err, errlen, "anomaly inject: already %d anomalies active", ANOM_MAX_ACTIVE);
        return -1;
    }
    struct model_ctx ctx = ctx_of(s, m);
    why[0] = '\0';
    if (d->anomaly == NULL || d->anomaly(c->models[m].state, c->models[m].params, k, true, args,
                                         &ctx, why, sizeof(why)) != 0) {
        snprintf(err, errlen, "anomaly inject: %s.%s: %s", d->name, a->name,
                 d->anomaly == NULL ? "the model has no anomaly handler" : why);
        return -1;
    }
    if (slot < 0)
        slot = set->n++;
    struct anom_active *act = &set->a[slot];
    memset(act, 0, sizeof(*act));
    act->model = m;
    act->index = k;
    act->nargs = a->nparams;
    memcpy(act->args, args, sizeof(double) * (size_t)a->nparams);
    act->t_ns = c->t_ns;
    char shown[400];
    format_args(a, args, shown, sizeof(shown));
    evlog_add_sc(&s->log, sim_core_log_name(c), c->t_ns, EV_WARNING, d->name, user,
                 "anomaly injected: %s.%s%s", d->name, a->name, shown);
    ctl_out_line(o, "injected %s.%s%s", d->name, a->name, shown);
    return 0;
}

int anom_clear(struct anom_set *set, struct sim *s, const char *name, const char *user,
               struct ctl_out *o, char *err, size_t errlen)
{
    struct sim_core *c = s->core;
    int m, k;
    char why[300];
    if (resolve(c, name, &m, &k, why, sizeof(why)) != 0) {
        snprintf(err, errlen, "anomaly clear: %s", why);
        return -1;
    }
    const struct model_def *d = c->models[m].def;
    int slot = find_active(set, m, k);
    if (slot < 0) {
        snprintf(err, errlen, "anomaly clear: %s.%s is not active", d->name, d->anomalies[k].name);
        return -1;
    }
    struct model_ctx ctx = ctx_of(s, m);
    why[0] = '\0';
    if (d->anomaly(c->models[m].state, c->models[m].params, k, false, set->a[slot].args, &ctx, why,
                   sizeof(why)) != 0) {
        snprintf(err, errlen, "anomaly clear: %s.%s: %s", d->name, d->anomalies[k].name, why);
        return -1;
    }
    set->a[slot] = set->a[--set->n];
    evlog_add_sc(&s->log, sim_core_log_name(c), c->t_ns, EV_INFO, d->name, user,
                 "anomaly cleared: %s.%s", d->name, d->anomalies[k].name);
    ctl_out_line(o, "cleared %s.%s", d->name, d->anomalies[k].name);
    return 0;
}

void anom_status(const struct anom_set *set, const struct sim_core *c, struct ctl_out *o)
{
    ctl_out_line(o, "anomalies %d", set->n);
    for (int i = 0; i < set->n; i++) {
        const struct anom_active *a = &set->a[i];
        const struct model_def *d = c->models[a->model].def;
        char shown[400];
        format_args(&d->anomalies[a->index], a->args, shown, sizeof(shown));
        ctl_out_line(o, "anomaly %s.%s%s since %.3f", d->name, d->anomalies[a->index].name, shown,
                     NS_TO_S(a->t_ns));
    }
}

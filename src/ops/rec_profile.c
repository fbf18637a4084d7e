/* Loading and resolving recording profiles (rec_profile.h). */
#include <fnmatch.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/yamlload.h"
#include "kernel/sim.h"
#include "ops/rec_profile.h"

struct yrule {
    char *match;
    enum rec_kind record;
    double period_s;
    double deadband;
};

struct ydoc {
    char *name;
    char *description;
    struct yrule *rules;
    unsigned rules_count;
};

static const cyaml_strval_t kinds[] = {
    {"off", REC_OFF}, {"model", REC_MODEL}, {"every", REC_EVERY}, {"change", REC_CHANGE}};

static const cyaml_schema_field_t rule_fields[] = {
    CYAML_FIELD_STRING_PTR("match", CYAML_FLAG_POINTER, struct yrule, match, 1, POOL_NAME_MAX + 15),
    CYAML_FIELD_ENUM("record", CYAML_FLAG_DEFAULT, struct yrule, record, kinds, 4),
    CYAML_FIELD_FLOAT("period_s", CYAML_FLAG_OPTIONAL, struct yrule, period_s),
    CYAML_FIELD_FLOAT("deadband", CYAML_FLAG_OPTIONAL, struct yrule, deadband), CYAML_FIELD_END};
static const cyaml_schema_value_t rule_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct yrule, rule_fields)};
static const cyaml_schema_field_t doc_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct ydoc, name, 1, 63),
    CYAML_FIELD_STRING_PTR("description", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct ydoc,
                           description, 0, 1000),
    CYAML_FIELD_SEQUENCE("rules", CYAML_FLAG_POINTER, struct ydoc, rules, &rule_schema, 1,
                         REC_PROFILE_RULES),
    CYAML_FIELD_END};
static const cyaml_schema_value_t doc_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct ydoc, doc_fields)};

static int check_rule(const char *path, unsigned i, const struct yrule *y, struct rec_rule *r,
                      char *err, size_t errlen)
{
    char key[64];
    snprintf(r->match, sizeof(r->match), "%s", y->match);
    r->kind = y->record;
    r->deadband = y->deadband;
    r->period_ns = (int64_t)llround(y->period_s * 1e9);
    snprintf(key, sizeof(key), "rules[%u].period_s", i);
    if (!isfinite(y->period_s) || y->period_s < 0 || y->period_s > 86400 ||
        r->period_ns % MODEL_TICK_NS != 0 || fabs((double)r->period_ns - y->period_s * 1e9) > 1.0)
        return yl_fail(err, errlen, path, key,
                       "expected a period from 0.01 to 86400 s in whole 10 ms ticks, got %g",
                       y->period_s);
    if (r->kind == REC_EVERY && r->period_ns == 0)
        return yl_fail(err, errlen, path, key, "'record: every' needs period_s");
    if ((r->kind == REC_MODEL || r->kind == REC_OFF) && r->period_ns != 0)
        return yl_fail(err, errlen, path, key,
                       "period_s applies to 'every' and 'change', not to this rule");
    snprintf(key, sizeof(key), "rules[%u].deadband", i);
    if (!isfinite(y->deadband) || y->deadband < 0)
        return yl_fail(err, errlen, path, key, "expected a deadband of 0 or more, got %g",
                       y->deadband);
    if (r->kind != REC_CHANGE && y->deadband != 0)
        return yl_fail(err, errlen, path, key, "deadband applies to 'record: change' only");
    return 0;
}

int rec_profile_load(const char *spacecraft_dir, const char *name, struct rec_profile *p, char *err,
                     size_t errlen)
{
    memset(p, 0, sizeof(*p));
    size_t nl = strlen(name);
    if (strchr(name, '/') != NULL || (nl > 5 && strcmp(name + nl - 5, ".yaml") == 0))
        snprintf(p->path, sizeof(p->path), "%s", name);
    else
        snprintf(p->path, sizeof(p->path), "%s/recording/%s.yaml", spacecraft_dir, name);
    struct ydoc *d = NULL;
    FILE *probe = fopen(p->path, "r");
    if (probe == NULL) {
        snprintf(err, errlen, "recording profile '%s': cannot open %s", name, p->path);
        return -1;
    }
    fclose(probe);
    if (yl_load(p->path, &doc_schema, (void **)&d, err, errlen) != 0)
        return -1;
    int rc = 0;
    snprintf(p->name, sizeof(p->name), "%s", d->name);
    for (unsigned i = 0; rc == 0 && i < d->rules_count; i++)
        rc = check_rule(p->path, i, &d->rules[i], &p->rule[i], err, errlen);
    p->nrules = (int)d->rules_count;
    yl_free(&doc_schema, d);
    return rc;
}

int rec_profile_patterns(const char (*patterns)[256], int n, struct rec_profile *p, char *err,
                         size_t errlen)
{
    memset(p, 0, sizeof(*p));
    snprintf(p->name, sizeof(p->name), "%s", n == 0 ? "all at model rate" : "patterns");
    if (n > REC_PROFILE_RULES) {
        snprintf(err, errlen, "record: at most %d patterns", REC_PROFILE_RULES);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        if (strlen(patterns[i]) >= sizeof(p->rule[i].match)) {
            snprintf(err, errlen, "record: pattern '%.60s...' is longer than %zu characters",
                     patterns[i], sizeof(p->rule[i].match) - 1);
            return -1;
        }
        snprintf(p->rule[i].match, sizeof(p->rule[i].match), "%s", patterns[i]);
        p->rule[i].kind = REC_MODEL;
    }
    if (n == 0) {
        snprintf(p->rule[0].match, sizeof(p->rule[0].match), "*");
        p->rule[0].kind = REC_MODEL;
        n = 1;
    }
    p->nrules = n;
    return 0;
}

/* The period, in ticks, of the model that writes entry E: every tick when no model owns it. */
static int64_t owner_ticks(const struct sim_core *c, const struct pool_entry *e)
{
    for (int i = 0; i < c->nmodels; i++)
        if (strcmp(c->models[i].def->name, e->owner) == 0)
            return c->models[i].period_ticks;
    return 1;
}

int rec_profile_resolve(const struct rec_profile *p, const struct sim_core *c,
                        struct rec_entry_rule *out, char *err, size_t errlen)
{
    bool used[REC_PROFILE_RULES] = {false};
    int n = 0;
    for (int32_t id = 0; id < c->pool.count; id++) {
        const struct pool_entry *e = &c->pool.e[id];
        int k = 0;
        while (k < p->nrules && fnmatch(p->rule[k].match, e->name, 0) != 0)
            k++;
        if (k == p->nrules)
            continue;
        used[k] = true;
        const struct rec_rule *r = &p->rule[k];
        if (r->kind == REC_OFF)
            continue;
        struct rec_entry_rule *o = &out[n++];
        o->id = id;
        o->kind = r->kind;
        o->deadband = r->deadband;
        o->check_ticks = r->period_ns > 0 ? r->period_ns / MODEL_TICK_NS : owner_ticks(c, e);
        if (r->kind == REC_MODEL)
            snprintf(o->rule_text, sizeof(o->rule_text), "model");
        else if (r->kind == REC_EVERY)
            snprintf(o->rule_text, sizeof(o->rule_text), "every %g s", NS_TO_S(r->period_ns));
        else if (r->period_ns > 0)
            snprintf(o->rule_text, sizeof(o->rule_text), "change %g every %g s", r->deadband,
                     NS_TO_S(r->period_ns));
        else
            snprintf(o->rule_text, sizeof(o->rule_text), "change %g", r->deadband);
    }
    for (int k = 0; k < p->nrules; k++)
        if (!used[k]) {
            snprintf(err, errlen, "%s%srule %d: no pool entry matches '%s' (see 'list')", p->path,
                     p->path[0] != '\0' ? ": " : "", k + 1, p->rule[k].match);
            return -1;
        }
    return n;
}

/* Reading a campaign file: libcyaml against the schema below (config/yamlload.h gives every
 * error as "file:line: field: reason"), then the checks the schema cannot make, each naming the
 * line of the value at fault. */
#include <libgen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "camp/camp.h"
#include "config/yamlload.h"
#include "ops/evf.h"

struct y_inject {
    char *at;
    char *anomaly;
    char **args;
    unsigned args_count;
};

struct y_anom {
    char *name;
    struct y_inject *inject;
    unsigned inject_count;
};

struct y_disp {
    char *path;
    int dist;
    double *min, *max, *mean, *sigma;
    char **values;
    unsigned values_count;
};

struct y_coll {
    char *name;
    char *pool;
    char *at;
    int stat;
};

struct y_seeds {
    uint64_t from;
    uint64_t count;
};

struct y_doc {
    char *name;
    uint64_t seed;
    struct y_seeds *seeds;
    char *until;
    double *timeout; /* absent: the default; 0 is refused, not taken for absent */
    char **scenarios;
    unsigned scenarios_count;
    char **procedures;
    unsigned procedures_count;
    struct y_anom *anomalies;
    unsigned anomalies_count;
    struct y_disp *dispersions;
    unsigned dispersions_count;
    struct y_coll *collect;
    unsigned collect_count;
};

static const cyaml_schema_value_t str_schema = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 1, 255)};

static const cyaml_schema_field_t inject_fields[] = {
    CYAML_FIELD_STRING_PTR("at", CYAML_FLAG_POINTER, struct y_inject, at, 1, 31),
    CYAML_FIELD_STRING_PTR("anomaly", CYAML_FLAG_POINTER, struct y_inject, anomaly, 1, 95),
    CYAML_FIELD_SEQUENCE("args", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_inject, args,
                         &str_schema, 0, ANOM_MAX_PARAMS),
    CYAML_FIELD_END};
static const cyaml_schema_value_t inject_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_inject, inject_fields)};

static const cyaml_schema_field_t anom_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct y_anom, name, 1, CAMP_NAME_MAX - 1),
    CYAML_FIELD_SEQUENCE("inject", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_anom, inject,
                         &inject_schema, 0, CAMP_MAX_INJ),
    CYAML_FIELD_END};
static const cyaml_schema_value_t anom_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_anom, anom_fields)};

static const cyaml_strval_t dists[] = {
    {"uniform", CAMP_UNIFORM}, {"normal", CAMP_NORMAL}, {"choice", CAMP_CHOICE}};
static const cyaml_schema_value_t val_schema = {
    CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, 127)};
static const cyaml_schema_field_t disp_fields[] = {
    CYAML_FIELD_STRING_PTR("path", CYAML_FLAG_POINTER, struct y_disp, path, 1, 140),
    CYAML_FIELD_ENUM("dist", CYAML_FLAG_DEFAULT, struct y_disp, dist, dists, 3),
    CYAML_FIELD_FLOAT_PTR("min", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_disp, min),
    CYAML_FIELD_FLOAT_PTR("max", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_disp, max),
    CYAML_FIELD_FLOAT_PTR("mean", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_disp, mean),
    CYAML_FIELD_FLOAT_PTR("sigma", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_disp, sigma),
    CYAML_FIELD_SEQUENCE("values", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_disp, values,
                         &val_schema, 1, 16),
    CYAML_FIELD_END};
static const cyaml_schema_value_t disp_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_disp, disp_fields)};

static const cyaml_strval_t stats[] = {{"none", -1}, {"max", CAMP_MAXIMUM}, {"min", CAMP_MINIMUM}};
static const cyaml_schema_field_t coll_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct y_coll, name, 1, CAMP_NAME_MAX - 1),
    CYAML_FIELD_STRING_PTR("pool", CYAML_FLAG_POINTER, struct y_coll, pool, 1, 63),
    CYAML_FIELD_STRING_PTR("at", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_coll, at, 1,
                           31),
    CYAML_FIELD_ENUM("stat", CYAML_FLAG_OPTIONAL, struct y_coll, stat, stats, 3), CYAML_FIELD_END};
static const cyaml_schema_value_t coll_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_coll, coll_fields)};

static const cyaml_schema_field_t seeds_fields[] = {
    CYAML_FIELD_UINT("from", CYAML_FLAG_DEFAULT, struct y_seeds, from),
    CYAML_FIELD_UINT("count", CYAML_FLAG_DEFAULT, struct y_seeds, count), CYAML_FIELD_END};

static const cyaml_schema_field_t doc_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct y_doc, name, 1, CAMP_NAME_MAX - 1),
    CYAML_FIELD_UINT("seed", CYAML_FLAG_OPTIONAL, struct y_doc, seed),
    CYAML_FIELD_MAPPING_PTR("seeds", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_doc, seeds,
                            seeds_fields),
    CYAML_FIELD_STRING_PTR("until", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_doc, until,
                           1, 31),
    CYAML_FIELD_FLOAT_PTR("timeout", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_doc,
                          timeout),
    CYAML_FIELD_SEQUENCE("scenarios", CYAML_FLAG_POINTER, struct y_doc, scenarios, &str_schema, 1,
                         CAMP_MAX_LIST),
    CYAML_FIELD_SEQUENCE("procedures", CYAML_FLAG_POINTER, struct y_doc, procedures, &str_schema, 1,
                         CAMP_MAX_LIST),
    CYAML_FIELD_SEQUENCE("anomalies", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_doc,
                         anomalies, &anom_schema, 1, CAMP_MAX_LIST),
    CYAML_FIELD_SEQUENCE("dispersions", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_doc,
                         dispersions, &disp_schema, 1, CAMP_MAX_DISP),
    CYAML_FIELD_SEQUENCE("collect", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_doc, collect,
                         &coll_schema, 1, CAMP_MAX_LIST),
    CYAML_FIELD_END};
static const cyaml_schema_value_t doc_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct y_doc, doc_fields)};

/* Names become parts of run ids and file names: letters, digits, '_' and '-'. */
static bool name_ok(const char *s)
{
    if (*s == '\0')
        return false;
    for (; *s != '\0'; s++)
        if (!((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') ||
              *s == '_' || *s == '-'))
            return false;
    return true;
}

/* FILE without its folder and its extension (".evt", ".yaml"). */
static void stem(const char *file, char *out, size_t len)
{
    const char *b = strrchr(file, '/');
    b = b != NULL ? b + 1 : file;
    snprintf(out, len, "%s", b);
    char *dot = strrchr(out, '.');
    if (dot != NULL && dot != out)
        *dot = '\0';
}

/* NAMES: N strings STRIDE bytes apart (a member of an array of structs). */
static int check_names(const char *path, const char *list, int n, const char *names, size_t stride,
                       const char *field, char *err, size_t errlen)
{
    for (int i = 0; i < n; i++) {
        const char *a = names + (size_t)i * stride;
        char kp[96];
        snprintf(kp, sizeof(kp), "%s[%d]%s", list, i, field);
        if (!name_ok(a))
            return yl_fail(err, errlen, path, kp,
                           "'%s': a name in run ids is letters, digits, '_' and '-'", a);
        for (int j = 0; j < i; j++)
            if (strcmp(a, names + (size_t)j * stride) == 0)
                return yl_fail(err, errlen, path, kp, "'%s' twice: run ids would not be unique", a);
    }
    return 0;
}

static int convert_disp(struct camp *c, const struct y_disp *y, int i, char *err, size_t errlen)
{
    struct camp_disp *d = &c->disp[i];
    char kp[64];
    snprintf(kp, sizeof(kp), "dispersions[%d].path", i);
    const char *colon = strchr(y->path, ':');
    size_t pre = colon != NULL ? (size_t)(colon - y->path) : 0;
    if (colon != NULL && pre == 8 && strncmp(y->path, "scenario", 8) == 0)
        d->file = CFG_SCENARIO;
    else if (colon != NULL && pre == 10 && strncmp(y->path, "spacecraft", 10) == 0)
        d->file = CFG_SPACECRAFT;
    else
        return yl_fail(err, errlen, c->path, kp,
                       "'%s': expected scenario:KEY.PATH or spacecraft:KEY.PATH", y->path);
    snprintf(d->path, sizeof(d->path), "%s", colon + 1);
    if (d->path[0] == '\0' || (d->file == CFG_SCENARIO && strcmp(d->path, "seed") == 0))
        return yl_fail(err, errlen, c->path, kp, "'%s': %s", y->path,
                       d->path[0] == '\0' ? "no key path"
                                          : "the scenario seed is the campaign's `seeds` range");
    d->dist = (enum camp_dist)y->dist;
    snprintf(kp, sizeof(kp), "dispersions[%d]", i);
    bool um = y->min != NULL || y->max != NULL, nm = y->mean != NULL || y->sigma != NULL;
    switch (d->dist) {
    case CAMP_UNIFORM:
        if (y->min == NULL || y->max == NULL || nm || y->values != NULL)
            return yl_fail(err, errlen, c->path, kp, "uniform takes min and max (only)");
        if (!(*y->min < *y->max) || !isfinite(*y->min) || !isfinite(*y->max))
            return yl_fail(err, errlen, c->path, kp, "uniform: min %g must be below max %g",
                           *y->min, *y->max);
        d->a = *y->min;
        d->b = *y->max;
        break;
    case CAMP_NORMAL:
        if (y->mean == NULL || y->sigma == NULL || um || y->values != NULL)
            return yl_fail(err, errlen, c->path, kp, "normal takes mean and sigma (only)");
        if (!(*y->sigma > 0) || !isfinite(*y->sigma) || !isfinite(*y->mean))
            return yl_fail(err, errlen, c->path, kp, "normal: sigma %g must be above 0", *y->sigma);
        d->a = *y->mean;
        d->b = *y->sigma;
        break;
    case CAMP_CHOICE:
        if (y->values == NULL || um || nm)
            return yl_fail(err, errlen, c->path, kp, "choice takes values (only)");
        d->nvalues = (int)y->values_count;
        for (unsigned k = 0; k < y->values_count; k++)
            snprintf(d->values[k], sizeof(d->values[k]), "%s", y->values[k]);
        break;
    }
    for (int j = 0; j < i; j++)
        if (c->disp[j].file == d->file && strcmp(c->disp[j].path, d->path) == 0)
            return yl_fail(err, errlen, c->path, kp, "'%s' is dispersed twice", y->path);
    return 0;
}

static int convert_anom(struct camp *c, const struct y_anom *y, int i, char *err, size_t errlen)
{
    struct camp_anomset *a = &c->anom[i];
    snprintf(a->name, sizeof(a->name), "%s", y->name);
    a->n = (int)y->inject_count;
    for (int k = 0; k < a->n; k++) {
        const struct y_inject *yi = &y->inject[k];
        struct camp_inject *in = &a->inj[k];
        char kp[64];
        snprintf(kp, sizeof(kp), "anomalies[%d].inject[%d].at", i, k);
        if (evf_parse_duration(yi->at, &in->at_ns) != 0)
            return yl_fail(err, errlen, c->path, kp,
                           "'%s': expected seconds or [HH:]MM:SS of simulation time", yi->at);
        snprintf(in->name, sizeof(in->name), "%s", yi->anomaly);
        in->nkv = (int)yi->args_count;
        for (int j = 0; j < in->nkv; j++) {
            if (strchr(yi->args[j], '=') == NULL) {
                snprintf(kp, sizeof(kp), "anomalies[%d].inject[%d].args[%d]", i, k, j);
                return yl_fail(err, errlen, c->path, kp, "'%s': expected PARAM=VALUE", yi->args[j]);
            }
            snprintf(in->kv[j], sizeof(in->kv[j]), "%s", yi->args[j]);
        }
    }
    return 0;
}

static int convert_coll(struct camp *c, const struct y_coll *y, int i, char *err, size_t errlen)
{
    struct camp_collect *k = &c->coll[i];
    char kp[64];
    snprintf(kp, sizeof(kp), "collect[%d]", i);
    snprintf(k->name, sizeof(k->name), "%s", y->name);
    snprintf(k->pool, sizeof(k->pool), "%s", y->pool);
    bool has_stat = y->stat == CAMP_MAXIMUM || y->stat == CAMP_MINIMUM;
    if ((y->at != NULL) == has_stat)
        return yl_fail(err, errlen, c->path, kp,
                       "give either `at: end|TIME` or `stat: max|min`, not %s",
                       has_stat ? "both" : "neither");
    if (has_stat) {
        k->kind = (enum camp_kind)y->stat;
    } else if (strcmp(y->at, "end") == 0) {
        k->kind = CAMP_END;
    } else {
        k->kind = CAMP_AT;
        if (evf_parse_duration(y->at, &k->at_ns) != 0) {
            snprintf(kp, sizeof(kp), "collect[%d].at", i);
            return yl_fail(err, errlen, c->path, kp,
                           "'%s': expected end, or seconds or [HH:]MM:SS of simulation time",
                           y->at);
        }
    }
    return 0;
}

static int convert(struct camp *c, const struct y_doc *y, char *err, size_t errlen)
{
    snprintf(c->name, sizeof(c->name), "%s", y->name);
    if (!name_ok(c->name))
        return yl_fail(err, errlen, c->path, "name",
                       "'%s': letters, digits, '_' and '-' (it names files)", c->name);
    c->seed = y->seed;
    c->seed_from = y->seeds != NULL ? y->seeds->from : 1;
    c->seed_count = y->seeds != NULL ? y->seeds->count : 1;
    if (c->seed_count < 1 || c->seed_count > 1000000)
        return yl_fail(err, errlen, c->path, "seeds.count", "%llu: expected 1 to 1000000",
                       (unsigned long long)c->seed_count);
    c->until_ns = -1;
    if (y->until != NULL && evf_parse_duration(y->until, &c->until_ns) != 0)
        return yl_fail(err, errlen, c->path, "until",
                       "'%s': expected seconds or [HH:]MM:SS of simulation time", y->until);
    c->timeout_s = y->timeout != NULL ? *y->timeout : 600;
    if (!isfinite(c->timeout_s) || c->timeout_s <= 0)
        return yl_fail(err, errlen, c->path, "timeout", "%g: expected wall-clock seconds above 0",
                       c->timeout_s);
    char dir[CFG_PATH_MAX];
    snprintf(dir, sizeof(dir), "%s", c->path);
    const char *folder = dirname(dir);
    c->nscen = (int)y->scenarios_count;
    for (int i = 0; i < c->nscen; i++) {
        const char *s = y->scenarios[i];
        /* A path is relative to the campaign file; a bare name is one under DATA/scenarios. */
        if (strchr(s, '/') != NULL && s[0] != '/')
            snprintf(c->scen[i], sizeof(c->scen[i]), "%s/%s", folder, s);
        else
            snprintf(c->scen[i], sizeof(c->scen[i]), "%s", s);
        stem(s, c->scen_name[i], sizeof(c->scen_name[i]));
    }
    if (check_names(c->path, "scenarios", c->nscen, c->scen_name[0], CAMP_NAME_MAX, "", err,
                    errlen) != 0)
        return -1;
    c->nproc = (int)y->procedures_count;
    for (int i = 0; i < c->nproc; i++) {
        const char *p = y->procedures[i];
        if (p[0] == '/')
            snprintf(c->proc[i].path, sizeof(c->proc[i].path), "%s", p);
        else
            snprintf(c->proc[i].path, sizeof(c->proc[i].path), "%s/%s", folder, p);
        stem(p, c->proc[i].name, sizeof(c->proc[i].name));
    }
    if (check_names(c->path, "procedures", c->nproc, c->proc[0].name, sizeof(struct camp_proc), "",
                    err, errlen) != 0)
        return -1;
    c->nanom = (int)y->anomalies_count;
    for (int i = 0; i < c->nanom; i++)
        if (convert_anom(c, &y->anomalies[i], i, err, errlen) != 0)
            return -1;
    if (c->nanom == 0) { /* no anomaly sets: every run nominal */
        c->nanom = 1;
        snprintf(c->anom[0].name, sizeof(c->anom[0].name), "nominal");
    } else if (check_names(c->path, "anomalies", c->nanom, c->anom[0].name,
                           sizeof(struct camp_anomset), ".name", err, errlen) != 0) {
        return -1;
    }
    c->ndisp = (int)y->dispersions_count;
    for (int i = 0; i < c->ndisp; i++)
        if (convert_disp(c, &y->dispersions[i], i, err, errlen) != 0)
            return -1;
    c->ncoll = (int)y->collect_count;
    for (int i = 0; i < c->ncoll; i++)
        if (convert_coll(c, &y->collect[i], i, err, errlen) != 0)
            return -1;
    if (check_names(c->path, "collect", c->ncoll, c->coll[0].name, sizeof(struct camp_collect),
                    ".name", err, errlen) != 0)
        return -1;
    return 0;
}

int camp_load(struct camp *c, const char *path, char *err, size_t errlen)
{
    memset(c, 0, sizeof(*c));
    if (strlen(path) >= sizeof(c->path)) {
        snprintf(err, errlen, "%s: path too long", path);
        return -1;
    }
    snprintf(c->path, sizeof(c->path), "%s", path);
    struct y_doc *y = NULL;
    if (yl_load(path, &doc_schema, (void **)&y, err, errlen) != 0)
        return -1;
    int rc = convert(c, y, err, errlen);
    yl_free(&doc_schema, y);
    return rc;
}

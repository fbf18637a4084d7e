/* tm.yaml: the libcyaml schema and its conversion into struct tmdb (checks in tmdb_check.c). */
#include <stdio.h>
#include <string.h>

#include "tmtc/tmdb.h"
#include "tmtc/tmdb_check.h"
#include "config/yamlload.h"

/* The file as libcyaml loads it; converted into the fixed arrays of struct tmdb and freed. */
struct y_point {
    double raw, eng;
};
struct y_state {
    int64_t raw;
    char *state;
};
struct y_cal {
    double *poly;
    unsigned poly_count;
    struct y_point *table;
    unsigned table_count;
    struct y_state *states;
    unsigned states_count;
};
struct y_comm {
    int64_t every, start;
    int64_t *frames;
    unsigned frames_count;
};
struct y_when {
    char *param;
    int op;
    double value;
};
struct y_lim {
    double *soft;
    unsigned soft_count;
    double *hard;
    unsigned hard_count;
    struct y_when *when;
    unsigned when_count;
};
struct y_param {
    char *name, *source, *description, *unit;
    int64_t word, bit, bits;
    int type;
    struct y_comm *commutation;
    struct y_cal *calibration;
    struct y_lim *limits;
};
struct y_tmdb {
    char *spacecraft;
    struct y_param *parameters;
    unsigned parameters_count;
};

static const cyaml_schema_value_t y_double = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_value_t y_int = {CYAML_VALUE_INT(CYAML_FLAG_DEFAULT, int64_t)};

static const cyaml_schema_field_t y_point_fields[] = {
    CYAML_FIELD_FLOAT("raw", CYAML_FLAG_DEFAULT, struct y_point, raw),
    CYAML_FIELD_FLOAT("eng", CYAML_FLAG_DEFAULT, struct y_point, eng),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_point_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_point, y_point_fields),
};
static const cyaml_schema_field_t y_state_fields[] = {
    CYAML_FIELD_INT("raw", CYAML_FLAG_DEFAULT, struct y_state, raw),
    CYAML_FIELD_STRING_PTR("state", CYAML_FLAG_POINTER, struct y_state, state, 1,
                           TM_STATE_NAME_MAX - 1),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_state_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_state, y_state_fields),
};
static const cyaml_schema_field_t y_cal_fields[] = {
    CYAML_FIELD_SEQUENCE("poly", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_cal, poly,
                         &y_double, 1, TM_CAL_MAX_POLY),
    CYAML_FIELD_SEQUENCE("table", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_cal, table,
                         &y_point_entry, 2, TM_CAL_MAX_POINTS),
    CYAML_FIELD_SEQUENCE("states", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_cal, states,
                         &y_state_entry, 1, TM_CAL_MAX_STATES),
    CYAML_FIELD_END,
};
static const cyaml_schema_field_t y_comm_fields[] = {
    CYAML_FIELD_INT("every", CYAML_FLAG_OPTIONAL, struct y_comm, every),
    CYAML_FIELD_INT("start", CYAML_FLAG_OPTIONAL, struct y_comm, start),
    CYAML_FIELD_SEQUENCE("frames", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_comm, frames,
                         &y_int, 1, TM_MINOR_FRAMES),
    CYAML_FIELD_END,
};
static const cyaml_strval_t y_cmps[] = {
    {"==", TM_CMP_EQ}, {"!=", TM_CMP_NE}, {"<", TM_CMP_LT},
    {"<=", TM_CMP_LE}, {">", TM_CMP_GT},  {">=", TM_CMP_GE},
};
static const cyaml_schema_field_t y_when_fields[] = {
    CYAML_FIELD_STRING_PTR("param", CYAML_FLAG_POINTER, struct y_when, param, 1, TMDB_NAME_MAX - 1),
    CYAML_FIELD_ENUM("op", CYAML_FLAG_STRICT, struct y_when, op, y_cmps, CYAML_ARRAY_LEN(y_cmps)),
    CYAML_FIELD_FLOAT("value", CYAML_FLAG_DEFAULT, struct y_when, value),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_when_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_when, y_when_fields),
};
static const cyaml_schema_field_t y_lim_fields[] = {
    CYAML_FIELD_SEQUENCE("soft", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_lim, soft,
                         &y_double, 2, 2),
    CYAML_FIELD_SEQUENCE("hard", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_lim, hard,
                         &y_double, 2, 2),
    CYAML_FIELD_SEQUENCE("when", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_lim, when,
                         &y_when_entry, 1, TM_LIM_WHEN_MAX),
    CYAML_FIELD_END,
};
static const cyaml_strval_t y_types[] = {
    {"unsigned", TM_RAW_UNSIGNED},
    {"signed", TM_RAW_SIGNED},
    {"float32", TM_RAW_FLOAT32},
};
static const cyaml_schema_field_t y_param_fields[] = {
    CYAML_FIELD_STRING_PTR("name", CYAML_FLAG_POINTER, struct y_param, name, 1, TMDB_NAME_MAX - 1),
    CYAML_FIELD_STRING_PTR("source", CYAML_FLAG_POINTER, struct y_param, source, 1,
                           TMDB_NAME_MAX - 1),
    CYAML_FIELD_STRING_PTR("description", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_param,
                           description, 0, TMDB_DESC_MAX - 1),
    CYAML_FIELD_STRING_PTR("unit", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_param, unit,
                           0, TMDB_UNIT_MAX - 1),
    CYAML_FIELD_INT("word", CYAML_FLAG_DEFAULT, struct y_param, word),
    CYAML_FIELD_INT("bit", CYAML_FLAG_OPTIONAL, struct y_param, bit),
    CYAML_FIELD_INT("bits", CYAML_FLAG_DEFAULT, struct y_param, bits),
    CYAML_FIELD_ENUM("type", CYAML_FLAG_STRICT, struct y_param, type, y_types,
                     CYAML_ARRAY_LEN(y_types)),
    CYAML_FIELD_MAPPING_PTR("commutation", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_param,
                            commutation, y_comm_fields),
    CYAML_FIELD_MAPPING_PTR("calibration", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_param,
                            calibration, y_cal_fields),
    CYAML_FIELD_MAPPING_PTR("limits", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_param,
                            limits, y_lim_fields),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_param_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_param, y_param_fields),
};
static const cyaml_schema_field_t y_tmdb_fields[] = {
    CYAML_FIELD_STRING_PTR("spacecraft", CYAML_FLAG_POINTER, struct y_tmdb, spacecraft, 1,
                           TMDB_NAME_MAX - 1),
    CYAML_FIELD_SEQUENCE("parameters", CYAML_FLAG_POINTER, struct y_tmdb, parameters,
                         &y_param_entry, 1, TMDB_MAX_PARAMS),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_tmdb_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct y_tmdb, y_tmdb_fields),
};

static void copy_str(char *dst, size_t n, const char *src)
{
    snprintf(dst, n, "%s", src != NULL ? src : "");
}

/* Converts one parameter; what the schema cannot express (exactly one calibration kind, a valid
 * commutation) is checked here because it decides how the data is stored. */
static int convert_param(const char *path, int i, const struct y_param *y, struct tm_param *p,
                         char *err, size_t errlen)
{
    char kp[64];
    memset(p, 0, sizeof(*p));
    copy_str(p->name, sizeof(p->name), y->name);
    copy_str(p->source, sizeof(p->source), y->source);
    copy_str(p->desc, sizeof(p->desc), y->description);
    copy_str(p->unit, sizeof(p->unit), y->unit);
    p->type = (enum tm_raw_type)y->type;
    /* Range-check before narrowing to int, so a huge value is reported, not wrapped. */
    if (y->word < 0 || y->word >= TM_FRAME_WORDS) {
        snprintf(kp, sizeof(kp), "parameters[%d].word", i);
        return yl_fail(err, errlen, path, kp, "word %lld is outside the frame (0 to %d)",
                       (long long)y->word, TM_FRAME_WORDS - 1);
    }
    if (y->bit < 0 || y->bit > 7) {
        snprintf(kp, sizeof(kp), "parameters[%d].bit", i);
        return yl_fail(err, errlen, path, kp, "bit %lld: a bit offset is 0 (MSB) to 7",
                       (long long)y->bit);
    }
    if (y->bits < 1 || y->bits > 32) {
        snprintf(kp, sizeof(kp), "parameters[%d].bits", i);
        return yl_fail(err, errlen, path, kp, "length %lld bits: must be 1 to 32",
                       (long long)y->bits);
    }
    p->word = (int)y->word;
    p->bit = (int)y->bit;
    p->bits = (int)y->bits;
    if (p->type == TM_RAW_SIGNED) {
        p->raw_min = -((int64_t)1 << (p->bits - 1));
        p->raw_max = ((int64_t)1 << (p->bits - 1)) - 1;
    } else {
        p->raw_min = 0;
        p->raw_max = ((int64_t)1 << p->bits) - 1;
    }

    const struct y_comm *c = y->commutation;
    if (c == NULL) {
        p->prime = true;
        p->frames = TM_ALL_FRAMES;
    } else {
        snprintf(kp, sizeof(kp), "parameters[%d].commutation", i);
        if ((c->every != 0) == (c->frames != NULL))
            return yl_fail(err, errlen, path, kp,
                           "give either every (with optional start) or a frames list");
        if (c->frames != NULL) {
            for (unsigned k = 0; k < c->frames_count; k++) {
                int64_t f = c->frames[k];
                if (f < 0 || f >= TM_MINOR_FRAMES || ((p->frames >> f) & 1u)) {
                    snprintf(kp, sizeof(kp), "parameters[%d].commutation.frames[%u]", i, k);
                    return yl_fail(err, errlen, path, kp,
                                   "minor frame %lld: must be 0 to %d and listed once",
                                   (long long)f, TM_MINOR_FRAMES - 1);
                }
                p->frames |= 1u << f;
            }
        } else {
            if (c->every < 1 || c->every > TM_MINOR_FRAMES || c->start < 0 || c->start >= c->every)
                return yl_fail(err, errlen, path, kp,
                               "every %lld start %lld: need 1 <= every <= %d and "
                               "0 <= start < every",
                               (long long)c->every, (long long)c->start, TM_MINOR_FRAMES);
            p->every = (int)c->every;
            p->start = (int)c->start;
            for (int k = p->start; k < TM_MINOR_FRAMES; k += p->every)
                p->frames |= 1u << k;
        }
        p->prime = p->frames == TM_ALL_FRAMES;
    }

    const struct y_cal *yc = y->calibration;
    snprintf(kp, sizeof(kp), "parameters[%d]", i);
    if (yc == NULL)
        return yl_fail(err, errlen, path, kp,
                       "calibration: missing (give poly, table or states; poly: [0, 1] for "
                       "a plain count)");
    int kinds = (yc->poly != NULL) + (yc->table != NULL) + (yc->states != NULL);
    snprintf(kp, sizeof(kp), "parameters[%d].calibration", i);
    if (kinds != 1)
        return yl_fail(err, errlen, path, kp, "give exactly one of poly, table or states");
    struct tm_calib *cal = &p->cal;
    if (yc->poly != NULL) {
        cal->kind = TM_CAL_POLY;
        cal->n = (int)yc->poly_count;
        memcpy(cal->poly, yc->poly, yc->poly_count * sizeof(double));
    } else if (yc->table != NULL) {
        cal->kind = TM_CAL_TABLE;
        cal->n = (int)yc->table_count;
        for (unsigned k = 0; k < yc->table_count; k++) {
            cal->t_raw[k] = yc->table[k].raw;
            cal->t_eng[k] = yc->table[k].eng;
        }
    } else {
        cal->kind = TM_CAL_STATES;
        cal->n = (int)yc->states_count;
        for (unsigned k = 0; k < yc->states_count; k++) {
            cal->states[k].raw = yc->states[k].raw;
            copy_str(cal->states[k].name, sizeof(cal->states[k].name), yc->states[k].state);
        }
    }

    const struct y_lim *yl = y->limits;
    if (yl != NULL) {
        if (yl->soft != NULL) {
            p->lim.has_soft = true;
            p->lim.soft_lo = yl->soft[0];
            p->lim.soft_hi = yl->soft[1];
        }
        if (yl->hard != NULL) {
            p->lim.has_hard = true;
            p->lim.hard_lo = yl->hard[0];
            p->lim.hard_hi = yl->hard[1];
        }
        p->lim.nwhen = (int)yl->when_count;
        for (unsigned k = 0; k < yl->when_count; k++) {
            struct tm_lim_when *w = &p->lim.when[k];
            copy_str(w->name, sizeof(w->name), yl->when[k].param);
            w->param = -1;
            w->op = (enum tm_cmp)yl->when[k].op;
            w->value = yl->when[k].value;
        }
    }
    return 0;
}

int tmdb_load(const char *path, struct tmdb *db, char *err, size_t errlen)
{
    memset(db, 0, sizeof(*db));
    copy_str(db->path, sizeof(db->path), path);
    struct y_tmdb *y = NULL;
    if (yl_load(path, &y_tmdb_schema, (void **)&y, err, errlen) != 0)
        return -1;
    int rc = 0;
    copy_str(db->spacecraft, sizeof(db->spacecraft), y->spacecraft);
    for (unsigned i = 0; i < y->parameters_count && rc == 0; i++) {
        rc = convert_param(path, (int)i, &y->parameters[i], &db->p[i], err, errlen);
        db->nparams = (int)i + 1;
    }
    yl_free(&y_tmdb_schema, y);
    for (int i = 0; i < db->nparams && rc == 0; i++) /* limit contexts name other parameters */
        for (int k = 0; k < db->p[i].lim.nwhen; k++)
            db->p[i].lim.when[k].param = tmdb_find(db, db->p[i].lim.when[k].name);
    if (rc == 0)
        rc = tmdb_check(db, err, errlen);
    if (rc != 0)
        db->nparams = 0;
    return rc;
}

int tmdb_find(const struct tmdb *db, const char *name)
{
    for (int i = 0; i < db->nparams; i++)
        if (strcmp(db->p[i].name, name) == 0)
            return i;
    return -1;
}

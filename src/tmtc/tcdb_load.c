/* tc.yaml: schema, conversion into struct tcdb and the checks of the command definitions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/yamlpos.h"
#include "tmtc/tc.h"
#include "tmtc/tcdb.h"
#include "config/yamlload.h"

struct y_state {
    int64_t raw;
    char *state;
};
struct y_data {
    struct y_state *states;
    unsigned states_count;
    double *range;
    unsigned range_count;
    double *poly;
    unsigned poly_count;
    char *unit;
};
struct y_verify {
    char *param;
    char *expect;
};
struct y_cmd {
    char *mnemonic, *description, *target, *handler;
    int64_t opcode;
    struct y_data *data;
    int critical;
    double arm_window_s;
    struct y_verify *verify;
};
struct y_tcdb {
    char *spacecraft;
    int64_t apid;
    struct y_cmd *commands;
    unsigned commands_count;
};

static const cyaml_schema_value_t y_double = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t y_state_fields[] = {
    CYAML_FIELD_INT("raw", CYAML_FLAG_DEFAULT, struct y_state, raw),
    CYAML_FIELD_STRING_PTR("state", CYAML_FLAG_POINTER, struct y_state, state, 1,
                           TM_STATE_NAME_MAX - 1),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_state_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_state, y_state_fields),
};
static const cyaml_schema_field_t y_data_fields[] = {
    CYAML_FIELD_SEQUENCE("states", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_data, states,
                         &y_state_entry, 1, TC_MAX_STATES),
    CYAML_FIELD_SEQUENCE("range", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_data, range,
                         &y_double, 2, 2),
    CYAML_FIELD_SEQUENCE("poly", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_data, poly,
                         &y_double, 2, 2),
    CYAML_FIELD_STRING_PTR("unit", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_data, unit, 0,
                           TMDB_UNIT_MAX - 1),
    CYAML_FIELD_END,
};
static const cyaml_schema_field_t y_verify_fields[] = {
    CYAML_FIELD_STRING_PTR("param", CYAML_FLAG_POINTER, struct y_verify, param, 1,
                           TMDB_NAME_MAX - 1),
    CYAML_FIELD_STRING_PTR("expect", CYAML_FLAG_POINTER, struct y_verify, expect, 1,
                           TM_STATE_NAME_MAX - 1),
    CYAML_FIELD_END,
};
/* libcyaml reads any unknown word as true for a bool; a strict enum refuses "critical: maybe". */
static const cyaml_strval_t y_bools[] = {
    {"false", 0},
    {"true", 1},
    {"no", 0},
    {"yes", 1},
};
static const cyaml_schema_field_t y_cmd_fields[] = {
    CYAML_FIELD_STRING_PTR("mnemonic", CYAML_FLAG_POINTER, struct y_cmd, mnemonic, 1,
                           TMDB_NAME_MAX - 1),
    CYAML_FIELD_INT("opcode", CYAML_FLAG_DEFAULT, struct y_cmd, opcode),
    CYAML_FIELD_STRING_PTR("description", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_cmd,
                           description, 0, TMDB_DESC_MAX - 1),
    CYAML_FIELD_STRING_PTR("target", CYAML_FLAG_POINTER, struct y_cmd, target, 1,
                           TCDB_TARGET_MAX - 1),
    CYAML_FIELD_STRING_PTR("handler", CYAML_FLAG_POINTER, struct y_cmd, handler, 1,
                           TCDB_HANDLER_MAX - 1),
    CYAML_FIELD_MAPPING_PTR("data", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_cmd, data,
                            y_data_fields),
    CYAML_FIELD_ENUM("critical", CYAML_FLAG_OPTIONAL | CYAML_FLAG_STRICT, struct y_cmd, critical,
                     y_bools, CYAML_ARRAY_LEN(y_bools)),
    CYAML_FIELD_FLOAT("arm_window_s", CYAML_FLAG_OPTIONAL, struct y_cmd, arm_window_s),
    CYAML_FIELD_MAPPING_PTR("verify", CYAML_FLAG_POINTER | CYAML_FLAG_OPTIONAL, struct y_cmd,
                            verify, y_verify_fields),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_cmd_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct y_cmd, y_cmd_fields),
};
static const cyaml_schema_field_t y_tcdb_fields[] = {
    CYAML_FIELD_STRING_PTR("spacecraft", CYAML_FLAG_POINTER, struct y_tcdb, spacecraft, 1,
                           TMDB_NAME_MAX - 1),
    CYAML_FIELD_INT("apid", CYAML_FLAG_DEFAULT, struct y_tcdb, apid),
    CYAML_FIELD_SEQUENCE("commands", CYAML_FLAG_POINTER, struct y_tcdb, commands, &y_cmd_entry, 1,
                         TCDB_MAX_CMDS),
    CYAML_FIELD_END,
};
static const cyaml_schema_value_t y_tcdb_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct y_tcdb, y_tcdb_fields),
};

static void copy_str(char *dst, size_t n, const char *src)
{
    snprintf(dst, n, "%s", src != NULL ? src : "");
}

static int convert_data(const char *path, int i, const struct y_data *y, struct tc_def *c,
                        char *err, size_t errlen)
{
    char kp[64];
    snprintf(kp, sizeof(kp), "commands[%d].data", i);
    if (y == NULL) {
        c->data = TC_DATA_NONE;
        return 0;
    }
    if ((y->states != NULL) == (y->range != NULL))
        return yl_fail(err, errlen, path, kp,
                       "give either states or range (leave data out for a command without a "
                       "data word)");
    copy_str(c->unit, sizeof(c->unit), y->unit);
    if (y->states != NULL) {
        if (y->poly != NULL)
            return yl_fail(err, errlen, path, kp, "poly applies to a range, not to states");
        c->data = TC_DATA_STATES;
        c->nstates = (int)y->states_count;
        for (int k = 0; k < c->nstates; k++) {
            snprintf(kp, sizeof(kp), "commands[%d].data.states[%d]", i, k);
            if (y->states[k].raw < 0 || y->states[k].raw > 0xFFFFFFFFll)
                return yl_fail(err, errlen, path, kp, "raw %lld is not a 32-bit data word",
                               (long long)y->states[k].raw);
            c->states[k].raw = y->states[k].raw;
            copy_str(c->states[k].name, sizeof(c->states[k].name), y->states[k].state);
            for (int j = 0; j < k; j++)
                if (c->states[j].raw == c->states[k].raw ||
                    strcmp(c->states[j].name, c->states[k].name) == 0)
                    return yl_fail(err, errlen, path, kp, "repeats state %d", j);
        }
        return 0;
    }
    c->data = TC_DATA_RANGE;
    c->min = y->range[0];
    c->max = y->range[1];
    c->c0 = y->poly != NULL ? y->poly[0] : 0.0;
    c->c1 = y->poly != NULL ? y->poly[1] : 1.0;
    snprintf(kp, sizeof(kp), "commands[%d].data.range", i);
    if (!(isfinite(c->min) && isfinite(c->max) && c->min <= c->max))
        return yl_fail(err, errlen, path, kp, "[%g, %g]: need finite min <= max", c->min, c->max);
    snprintf(kp, sizeof(kp), "commands[%d].data.poly", i);
    if (!(isfinite(c->c0) && isfinite(c->c1) && c->c1 != 0.0))
        return yl_fail(err, errlen, path, kp, "[c0, c1] must be finite with c1 != 0");
    /* Both ends of the range must be reachable by a 32-bit unsigned data word. */
    double r1 = (c->min - c->c0) / c->c1, r2 = (c->max - c->c0) / c->c1;
    if (fmin(r1, r2) < -0.5 || fmax(r1, r2) > 4294967295.5) {
        snprintf(kp, sizeof(kp), "commands[%d].data.range", i);
        return yl_fail(err, errlen, path, kp,
                       "[%g, %g] needs raw words %.0f to %.0f, outside 0 to 4294967295", c->min,
                       c->max, fmin(r1, r2), fmax(r1, r2));
    }
    return 0;
}

static int convert_verify(const char *path, int i, const struct y_verify *y, struct tc_def *c,
                          char *err, size_t errlen)
{
    if (y == NULL) {
        c->verify = TC_VERIFY_NONE;
        return 0;
    }
    copy_str(c->verify_param, sizeof(c->verify_param), y->param);
    const char *e = y->expect;
    char *end = NULL;
    double v = strtod(e, &end);
    if (strcmp(e, "data") == 0) {
        if (c->data == TC_DATA_NONE) {
            char kp[64];
            snprintf(kp, sizeof(kp), "commands[%d].verify.expect", i);
            return yl_fail(err, errlen, path, kp, "'data' needs a command with a data word");
        }
        c->verify = TC_VERIFY_DATA;
    } else if (strcmp(e, "increment") == 0) {
        c->verify = TC_VERIFY_INCREMENT;
    } else if (end != e && *end == '\0') {
        c->verify = TC_VERIFY_VALUE;
        c->verify_value = v;
    } else {
        c->verify = TC_VERIFY_STATE;
        copy_str(c->verify_state, sizeof(c->verify_state), e);
    }
    return 0;
}

static int convert_cmd(const char *path, int i, const struct y_cmd *y, struct tc_def *c, char *err,
                       size_t errlen)
{
    char kp[64];
    memset(c, 0, sizeof(*c));
    copy_str(c->mnemonic, sizeof(c->mnemonic), y->mnemonic);
    copy_str(c->desc, sizeof(c->desc), y->description);
    copy_str(c->target, sizeof(c->target), y->target);
    copy_str(c->handler, sizeof(c->handler), y->handler);
    snprintf(kp, sizeof(kp), "commands[%d].mnemonic", i);
    for (const char *ch = c->mnemonic; *ch != '\0'; ch++)
        if (!((*ch >= 'A' && *ch <= 'Z') || (*ch >= '0' && *ch <= '9') || *ch == '_'))
            return yl_fail(err, errlen, path, kp, "'%s': a mnemonic is A-Z, 0-9 and _ only",
                           c->mnemonic);
    snprintf(kp, sizeof(kp), "commands[%d].opcode", i);
    if (y->opcode < 1 || y->opcode > 0xFFFF)
        return yl_fail(err, errlen, path, kp, "%lld: an opcode is 1 to 65535 (0 is reserved)",
                       (long long)y->opcode);
    c->opcode = (uint16_t)y->opcode;
    c->critical = y->critical != 0;
    c->arm_window_s = y->arm_window_s;
    snprintf(kp, sizeof(kp), "commands[%d].arm_window_s", i);
    if (c->critical && !(c->arm_window_s > 0.0 && c->arm_window_s <= 600.0))
        return yl_fail(err, errlen, path, kp,
                       "a critical command needs an arm window of more than 0 and at most "
                       "600 s");
    if (!c->critical && c->arm_window_s != 0.0)
        return yl_fail(err, errlen, path, kp, "only a critical command has an arm window");
    if (strcmp(c->target, TC_TARGET_LOCAL) == 0 && !tc_local_handler_known(c->handler)) {
        snprintf(kp, sizeof(kp), "commands[%d].handler", i);
        return yl_fail(err, errlen, path, kp, "'%s' is not a handler of target tmtc (%s)",
                       c->handler, tc_local_handler_list());
    }
    if (convert_data(path, i, y->data, c, err, errlen) != 0)
        return -1;
    return convert_verify(path, i, y->verify, c, err, errlen);
}

static int check_unique(const struct tcdb *db, char *err, size_t errlen)
{
    for (int i = 0; i < db->ncmds; i++) {
        for (int j = 0; j < i; j++) {
            char kp[64], kj[64];
            snprintf(kj, sizeof(kj), "commands[%d]", j);
            if (strcmp(db->c[i].mnemonic, db->c[j].mnemonic) == 0) {
                snprintf(kp, sizeof(kp), "commands[%d].mnemonic", i);
                return yl_fail(err, errlen, db->path, kp,
                               "duplicate mnemonic '%s' (first at line %d)", db->c[i].mnemonic,
                               yamlpos_line(db->path, kj));
            }
            if (db->c[i].opcode == db->c[j].opcode) {
                snprintf(kp, sizeof(kp), "commands[%d].opcode", i);
                return yl_fail(err, errlen, db->path, kp,
                               "duplicate opcode 0x%04X: already %s (line %d)", db->c[i].opcode,
                               db->c[j].mnemonic, yamlpos_line(db->path, kj));
            }
        }
    }
    return 0;
}

int tcdb_load(const char *path, struct tcdb *db, char *err, size_t errlen)
{
    memset(db, 0, sizeof(*db));
    copy_str(db->path, sizeof(db->path), path);
    struct y_tcdb *y = NULL;
    if (yl_load(path, &y_tcdb_schema, (void **)&y, err, errlen) != 0)
        return -1;
    int rc = 0;
    copy_str(db->spacecraft, sizeof(db->spacecraft), y->spacecraft);
    if (y->apid < 0 || y->apid >= 0x7FF)
        rc = yl_fail(err, errlen, path, "apid",
                     "%lld: an APID is 0 to 2046 (2047 is the idle packet)", (long long)y->apid);
    db->apid = (uint16_t)(rc == 0 ? y->apid : 0);
    for (unsigned i = 0; i < y->commands_count && rc == 0; i++) {
        rc = convert_cmd(path, (int)i, &y->commands[i], &db->c[i], err, errlen);
        db->ncmds = (int)i + 1;
    }
    yl_free(&y_tcdb_schema, y);
    if (rc == 0)
        rc = check_unique(db, err, errlen);
    if (rc != 0)
        db->ncmds = 0;
    return rc;
}

int tcdb_check_tm(const struct tcdb *db, const struct tmdb *tm, char *err, size_t errlen)
{
    for (int i = 0; i < db->ncmds; i++) {
        const struct tc_def *c = &db->c[i];
        if (c->verify == TC_VERIFY_NONE)
            continue;
        char kp[64];
        snprintf(kp, sizeof(kp), "commands[%d].verify.param", i);
        int k = tmdb_find(tm, c->verify_param);
        if (k < 0)
            return yl_fail(err, errlen, db->path, kp, "'%s' is not a parameter of %s",
                           c->verify_param, tm->path);
        if (c->verify == TC_VERIFY_STATE) {
            const struct tm_calib *cal = &tm->p[k].cal;
            bool found = false;
            for (int s = 0; cal->kind == TM_CAL_STATES && s < cal->n; s++)
                found = found || strcmp(cal->states[s].name, c->verify_state) == 0;
            if (!found) {
                snprintf(kp, sizeof(kp), "commands[%d].verify.expect", i);
                return yl_fail(err, errlen, db->path, kp,
                               "'%s' is not a state of %s (nor a number, 'data' or "
                               "'increment')",
                               c->verify_state, c->verify_param);
            }
        }
    }
    return 0;
}

int tcdb_check_handlers(const struct tcdb *db, tcdb_handler_fn have, void *ctx, char *err,
                        size_t errlen)
{
    for (int i = 0; i < db->ncmds; i++) {
        const struct tc_def *c = &db->c[i];
        if (strcmp(c->target, TC_TARGET_LOCAL) == 0 || have(ctx, c->target, c->handler))
            continue;
        char kp[64];
        snprintf(kp, sizeof(kp), "commands[%d].handler", i);
        return yl_fail(err, errlen, db->path, kp,
                       "model '%s' has no command handler '%s' (or is not on this spacecraft)",
                       c->target, c->handler);
    }
    return 0;
}

int tcdb_find(const struct tcdb *db, const char *mnemonic)
{
    for (int i = 0; i < db->ncmds; i++)
        if (strcmp(db->c[i].mnemonic, mnemonic) == 0)
            return i;
    return -1;
}

int tcdb_find_opcode(const struct tcdb *db, uint16_t opcode)
{
    for (int i = 0; i < db->ncmds; i++)
        if (db->c[i].opcode == opcode)
            return i;
    return -1;
}

int tcdb_decode_value(const struct tc_def *c, uint32_t raw, double *value)
{
    switch (c->data) {
    case TC_DATA_NONE:
        *value = 0.0;
        return raw == 0 ? 0 : -1;
    case TC_DATA_STATES:
        *value = (double)raw;
        for (int k = 0; k < c->nstates; k++)
            if (c->states[k].raw == (int64_t)raw)
                return 0;
        return -1;
    case TC_DATA_RANGE:
        break;
    }
    double v = c->c0 + c->c1 * (double)raw;
    *value = v;
    /* A relative tolerance of 1e-9 lets the word nearest a range end through despite rounding of
     * the calibration; it is far below one count of any realistic scale factor. */
    double tol = 1e-9 * fmax(fabs(c->min), fmax(fabs(c->max), 1.0));
    return (v >= c->min - tol && v <= c->max + tol) ? 0 : -1;
}

int tcdb_encode_value(const struct tc_def *c, const char *text, uint32_t *raw, char *err,
                      size_t errlen)
{
    *raw = 0;
    bool empty = text == NULL || text[0] == '\0';
    switch (c->data) {
    case TC_DATA_NONE:
        if (!empty) {
            snprintf(err, errlen, "%s takes no value", c->mnemonic);
            return -1;
        }
        return 0;
    case TC_DATA_STATES:
        for (int k = 0; !empty && k < c->nstates; k++) {
            if (strcmp(c->states[k].name, text) == 0) {
                *raw = (uint32_t)c->states[k].raw;
                return 0;
            }
        }
        snprintf(err, errlen, "%s takes one of:", c->mnemonic);
        for (int k = 0; k < c->nstates; k++) {
            size_t n = strlen(err);
            snprintf(err + n, errlen > n ? errlen - n : 0, " %s", c->states[k].name);
        }
        return -1;
    case TC_DATA_RANGE:
        break;
    }
    char *end = NULL;
    double v = empty ? NAN : strtod(text, &end);
    if (empty || *end != '\0' || !isfinite(v)) {
        snprintf(err, errlen, "%s takes a number from %g to %g %s", c->mnemonic, c->min, c->max,
                 c->unit);
        return -1;
    }
    /* An argument counted in whole steps takes whole numbers: 1.5 is refused, not rounded. */
    if (c->c1 == floor(c->c1) && c->c0 == floor(c->c0) && v != floor(v)) {
        snprintf(err, errlen, "%s takes a whole number from %g to %g %s, got '%s'", c->mnemonic,
                 c->min, c->max, c->unit, text);
        return -1;
    }
    double r = round((v - c->c0) / c->c1);
    double check = 0.0;
    if (r < 0.0 || r > 4294967295.0 || tcdb_decode_value(c, (uint32_t)r, &check) != 0) {
        snprintf(err, errlen, "%s: %g is outside %g to %g %s", c->mnemonic, v, c->min, c->max,
                 c->unit);
        return -1;
    }
    *raw = (uint32_t)r;
    return 0;
}

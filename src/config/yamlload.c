/* libcyaml loading with a log function that keeps the first error and its backtrace position. */
#include "config/yamlload.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/yamlpos.h"

/* What the log function gathers while libcyaml loads one file. */
struct ylog {
    char reason[256]; /* the first error message */
    char field[96];   /* the innermost mapping field of the backtrace */
    int line;         /* its line, 0 when libcyaml gave none */
};

static void trim(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == ' '))
        s[--n] = '\0';
}

/* libcyaml reports an error as one message and then a backtrace, innermost first, of lines like
 * "  in mapping field 'word' (line: 12, column: 11)". The innermost position is the useful one. */
static void ylog_fn(cyaml_log_t level, void *ctx, const char *fmt, va_list args)
{
    struct ylog *l = ctx;
    if (level < CYAML_LOG_ERROR)
        return;
    char msg[256];
    vsnprintf(msg, sizeof(msg), fmt, args);
    trim(msg);
    const char *lp = strstr(msg, "(line: ");
    if (lp != NULL) {
        if (l->line == 0) {
            l->line = atoi(lp + 7);
            const char *q = strchr(msg, '\'');
            const char *q2 = q ? strchr(q + 1, '\'') : NULL;
            if (q != NULL && q2 != NULL && l->field[0] == '\0' &&
                (size_t)(q2 - q - 1) < sizeof(l->field)) {
                memcpy(l->field, q + 1, (size_t)(q2 - q - 1));
                l->field[q2 - q - 1] = '\0';
            }
        }
        return;
    }
    if (strstr(msg, "Backtrace") != NULL || l->reason[0] != '\0')
        return;
    const char *m = msg;
    if (strncmp(m, "Load: ", 6) == 0)
        m += 6;
    snprintf(l->reason, sizeof(l->reason), "%s", m);
}

/* For an unexpected key libcyaml gives the line where the enclosing mapping starts; the key
 * itself is the first "KEY:" at or after that line. Returns that line, or from when not found. */
static int key_line(const char *path, const char *key, int from)
{
    FILE *f = fopen(path, "r");
    if (f == NULL)
        return from;
    char line[1024];
    size_t klen = strlen(key);
    for (int n = 1; fgets(line, sizeof(line), f) != NULL; n++) {
        if (n < from)
            continue;
        for (const char *p = strstr(line, key); p != NULL; p = strstr(p + 1, key)) {
            bool starts = p == line || p[-1] == ' ' || p[-1] == '{' || p[-1] == ',';
            if (starts && p[klen] == ':') {
                fclose(f);
                return n;
            }
        }
    }
    fclose(f);
    return from;
}

/* Reads PATH whole into a NUL-terminated buffer (free it). NULL when it cannot be read. */
static char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        return NULL;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    while (buf != NULL) {
        if (n + 1024 > cap) {
            char *nb = realloc(buf, cap * 2);
            if (nb == NULL) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
            cap *= 2;
        }
        size_t r = fread(buf + n, 1, cap - n - 1, f);
        n += r;
        if (r == 0)
            break;
    }
    fclose(f);
    if (buf != NULL) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}

/* Replaces the scalar at ov->keypath in *buf by ov->value as a double-quoted YAML scalar on the
 * same line, so that every line number of the file stays what it was. */
static int apply_override(char **buf, size_t *len, const char *path, const struct yl_override *ov,
                          char *err, size_t errlen)
{
    size_t start = 0, end = 0;
    int line = yamlpos_scalar_span(*buf, *len, ov->keypath, &start, &end);
    if (line < 0) {
        snprintf(err, errlen,
                 "%s: %s: no such field to override (only values the file holds "
                 "can be overridden)",
                 path, ov->keypath);
        return -1;
    }
    if (line == 0) {
        snprintf(err, errlen,
                 "%s: %s: not a single value (a mapping or a list): override its "
                 "elements",
                 path, ov->keypath);
        return -1;
    }
    size_t vlen = strlen(ov->value), qcap = 2 * vlen + 3;
    char *q = malloc(qcap), *nb = NULL;
    if (q == NULL)
        goto oom;
    size_t k = 0;
    q[k++] = '"';
    for (const char *p = ov->value; *p != '\0'; p++) {
        if (*p == '\n' || *p == '\r') {
            free(q);
            snprintf(err, errlen, "%s: %s: an override value is one line", path, ov->keypath);
            return -1;
        }
        if (*p == '"' || *p == '\\')
            q[k++] = '\\';
        q[k++] = *p;
    }
    q[k++] = '"';
    size_t nlen = *len - (end - start) + k;
    if ((nb = malloc(nlen + 1)) == NULL)
        goto oom;
    memcpy(nb, *buf, start);
    memcpy(nb + start, q, k);
    memcpy(nb + start + k, *buf + end, *len - end);
    nb[nlen] = '\0';
    free(q);
    free(*buf);
    *buf = nb;
    *len = nlen;
    return 0;
oom:
    free(q);
    snprintf(err, errlen, "%s: out of memory applying overrides", path);
    return -1;
}

int yl_load_over(const char *path, const cyaml_schema_value_t *schema, void **out,
                 const struct yl_override *ov, int nov, char *err, size_t errlen)
{
    struct ylog l;
    memset(&l, 0, sizeof(l));
    cyaml_config_t cfg = {
        .log_fn = ylog_fn,
        .log_ctx = &l,
        .mem_fn = cyaml_mem,
        .log_level = CYAML_LOG_ERROR,
        .flags = CYAML_CFG_NO_ALIAS,
    };
    *out = NULL;
    cyaml_err_t e;
    if (nov <= 0) {
        e = cyaml_load_file(path, &cfg, schema, (cyaml_data_t **)out, NULL);
    } else {
        size_t len = 0;
        char *buf = read_all(path, &len);
        if (buf == NULL) {
            snprintf(err, errlen, "%s: cannot open the file", path);
            return -1;
        }
        for (int i = 0; i < nov; i++) {
            if (apply_override(&buf, &len, path, &ov[i], err, errlen) != 0) {
                free(buf);
                return -1;
            }
        }
        e = cyaml_load_data((const uint8_t *)buf, len, &cfg, schema, (cyaml_data_t **)out, NULL);
        free(buf);
    }
    if (e == CYAML_OK && *out == NULL) {
        /* libcyaml accepts an empty document and gives no data: nothing to run on. */
        snprintf(err, errlen, "%s:1: the file is empty", path);
        return -1;
    }
    if (e == CYAML_OK)
        return 0;
    if (e == CYAML_ERR_FILE_OPEN) {
        snprintf(err, errlen, "%s: cannot open the file", path);
        return -1;
    }
    const char *why = l.reason[0] != '\0' ? l.reason : cyaml_strerror(e);
    const char *unexpected = "Unexpected key: ";
    if (strncmp(l.reason, unexpected, strlen(unexpected)) == 0 && l.line > 0) {
        const char *key = l.reason + strlen(unexpected);
        l.line = key_line(path, key, l.line);
        snprintf(l.field, sizeof(l.field), "%.*s", (int)sizeof(l.field) - 1, key);
        why = "not a field here (misspelt, or in the wrong place)";
    }
    int n;
    if (l.line > 0 && l.field[0] != '\0')
        n = snprintf(err, errlen, "%s:%d: %s: %s", path, l.line, l.field, why);
    else if (l.line > 0)
        n = snprintf(err, errlen, "%s:%d: %s", path, l.line, why);
    else
        n = snprintf(err, errlen, "%s: %s", path, why);
    /* The value at fault may be one the overrides put there: say which they were. */
    for (int i = 0; i < nov && n >= 0 && (size_t)n < errlen; i++)
        n += snprintf(err + n, errlen - (size_t)n, "%s%s=%s", i == 0 ? " (overridden: " : ", ",
                      ov[i].keypath, ov[i].value);
    if (nov > 0 && n >= 0 && (size_t)n < errlen)
        snprintf(err + n, errlen - (size_t)n, ")");
    return -1;
}

int yl_load(const char *path, const cyaml_schema_value_t *schema, void **out, char *err,
            size_t errlen)
{
    return yl_load_over(path, schema, out, NULL, 0, err, errlen);
}

void yl_free(const cyaml_schema_value_t *schema, void *data)
{
    if (data == NULL)
        return;
    cyaml_config_t cfg = {.mem_fn = cyaml_mem, .log_level = CYAML_LOG_ERROR};
    cyaml_free(&cfg, schema, data, 0);
}

int yl_fail(char *err, size_t errlen, const char *path, const char *keypath, const char *fmt, ...)
{
    char why[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof(why), fmt, ap);
    va_end(ap);
    /* A field that is missing has no line: report the closest enclosing node that has one. */
    char kp[256];
    snprintf(kp, sizeof(kp), "%s", keypath);
    int line = yamlpos_line(path, kp);
    while (line == 0) {
        char *cut = strrchr(kp, '.');
        char *br = strrchr(kp, '[');
        if (br != NULL && (cut == NULL || br > cut))
            cut = br;
        if (cut == NULL)
            break;
        *cut = '\0';
        line = yamlpos_line(path, kp);
    }
    snprintf(err, errlen, "%s:%d: %s: %s", path, line, keypath, why);
    return -1;
}

/* CSV export of a recording: columns t_s (seconds from the scenario epoch), utc, then one per
 * entry asked; a cell holds the entry's latest recorded value at or before the row's time, and is
 * empty before its first sample or while it was invalid. */
#include <sqlite3.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "kernel/simtime.h"
#include "ops/rec_export.h"

#define MAX_COLS 256

struct col {
    char name[64];
    int id;
    bool have, valid;
    double v;
};

static void emit(FILE *out, const struct simtime_epoch *ep, int64_t t, const struct col *c, int n)
{
    char utc[40] = "";
    if (ep != NULL)
        simtime_format_utc(ep, t, utc, sizeof(utc));
    fprintf(out, "%.3f,%s", (double)t * 1e-9, utc);
    for (int i = 0; i < n; i++) {
        if (c[i].have && c[i].valid)
            fprintf(out, ",%.17g", c[i].v);
        else
            fputc(',', out);
    }
    fputc('\n', out);
}

static int split_params(const char *list, struct col *cols, int *n, char *err, size_t errlen)
{
    *n = 0;
    const char *p = list;
    while (*p != '\0') {
        size_t len = strcspn(p, ",");
        if (len == 0 || len >= sizeof(cols[0].name) || *n >= MAX_COLS) {
            snprintf(err, errlen,
                     "--params: expected NAME,NAME,... (at most %d names of up to 63 "
                     "characters), got '%s'",
                     MAX_COLS, list);
            return -1;
        }
        memcpy(cols[*n].name, p, len);
        cols[*n].name[len] = '\0';
        (*n)++;
        p += len;
        if (*p == ',')
            p++;
    }
    if (*n == 0) {
        snprintf(err, errlen, "--params: no names given");
        return -1;
    }
    return 0;
}

int rec_export_csv(const struct rec_csv_opts *o, FILE *out, char *err, size_t errlen)
{
    struct col *cols = calloc(MAX_COLS, sizeof(*cols));
    int n = 0, rc = -1;
    sqlite3 *db = NULL;
    sqlite3_stmt *st = NULL;
    if (cols == NULL || split_params(o->params, cols, &n, err, errlen) != 0)
        goto out;
    if (sqlite3_open_v2(o->db, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(db, "SELECT id FROM param WHERE name = ?", -1, &st, NULL) != SQLITE_OK) {
        snprintf(err, errlen, "%s: not a readable ARTSS recording (%s)", o->db,
                 db != NULL ? sqlite3_errmsg(db) : "cannot open");
        goto out;
    }
    for (int i = 0; i < n; i++) {
        sqlite3_bind_text(st, 1, cols[i].name, -1, SQLITE_STATIC);
        if (sqlite3_step(st) != SQLITE_ROW) {
            snprintf(err, errlen, "--params: %s is not in recording %s", cols[i].name, o->db);
            goto out;
        }
        cols[i].id = sqlite3_column_int(st, 0);
        sqlite3_reset(st);
    }
    sqlite3_finalize(st);
    st = NULL;
    struct simtime_epoch ep, *epp = NULL;
    if (sqlite3_prepare_v2(db, "SELECT value FROM meta WHERE key = 'epoch_utc'", -1, &st, NULL) ==
            SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW) {
        char why[100];
        if (simtime_parse_utc((const char *)sqlite3_column_text(st, 0), 0.0, &ep, why,
                              sizeof(why)) == 0)
            epp = &ep;
    }
    sqlite3_finalize(st);
    st = NULL;
    if (sqlite3_prepare_v2(db,
                           "SELECT t_ns, param, eng, valid FROM sample WHERE t_ns <= ? "
                           "ORDER BY t_ns, rowid",
                           -1, &st, NULL) != SQLITE_OK) {
        snprintf(err, errlen, "%s: %s", o->db, sqlite3_errmsg(db));
        goto out;
    }
    sqlite3_bind_int64(st, 1, o->to_ns);
    fprintf(out, "t_s,utc");
    for (int i = 0; i < n; i++)
        fprintf(out, ",%s", cols[i].name);
    fputc('\n', out);
    int64_t cur = INT64_MIN, grid = o->from_ns, last = INT64_MIN;
    bool any = false;
    int step;
    while ((step = sqlite3_step(st)) == SQLITE_ROW) {
        int64_t t = sqlite3_column_int64(st, 0);
        int id = sqlite3_column_int(st, 1);
        int k = 0;
        while (k < n && cols[k].id != id)
            k++;
        if (k == n)
            continue;
        if (o->every_ns > 0) {
            if (grid == INT64_MIN)
                grid = t;
            while (grid < t && grid <= o->to_ns) {
                if (any)
                    emit(out, epp, grid, cols, n);
                grid += o->every_ns;
            }
        } else if (t != cur) {
            if (any && cur >= o->from_ns)
                emit(out, epp, cur, cols, n);
            cur = t;
        }
        cols[k].have = true;
        cols[k].valid = sqlite3_column_int(st, 3) != 0;
        cols[k].v = sqlite3_column_double(st, 2);
        any = true;
        last = t;
    }
    if (step != SQLITE_DONE) {
        snprintf(err, errlen, "%s: %s", o->db, sqlite3_errmsg(db));
        goto out;
    }
    if (o->every_ns > 0) {
        int64_t end = o->to_ns != INT64_MAX ? o->to_ns : last;
        for (; any && grid <= end; grid += o->every_ns)
            emit(out, epp, grid, cols, n);
    } else if (any && cur >= o->from_ns) {
        emit(out, epp, cur, cols, n);
    }
    rc = 0;
out:
    sqlite3_finalize(st);
    sqlite3_close(db);
    free(cols);
    return rc;
}

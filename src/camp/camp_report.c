/* JUnit, CSV and summary reports of a campaign (camp_report.h). */
#include "camp/camp_report.h"
#include "util/xmlesc.h"

#include <assert.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int camp_all_read(const struct camp *c, const char *dir, struct camp_all *a)
{
    memset(a, 0, sizeof(*a));
    a->n = camp_nruns(c);
    a->r = calloc((size_t)a->n, sizeof(*a->r));
    a->have = calloc((size_t)a->n, sizeof(*a->have));
    if (a->r == NULL || a->have == NULL)
        return -1;
    for (long i = 0; i < a->n; i++) {
        struct camp_run run;
        camp_run_at(c, i, &run);
        a->have[i] = camp_result_read(dir, run.id, &a->r[i]) == 0;
        if (!a->have[i]) {
            snprintf(a->r[i].id, sizeof(a->r[i].id), "%s", run.id);
            a->r[i].status = CAMP_ERROR;
            snprintf(a->r[i].error, sizeof(a->r[i].error), "no result (the run did not finish)");
        }
        a->count[a->r[i].status]++;
    }
    return 0;
}

void camp_all_free(struct camp_all *a)
{
    for (long i = 0; a->r != NULL && i < a->n; i++)
        camp_result_free(&a->r[i]);
    free(a->r);
    free(a->have);
    memset(a, 0, sizeof(*a));
}

static int cmp_double(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return a < b ? -1 : a > b;
}

void camp_stats_of(const struct camp_all *a, int v, struct camp_stats *s)
{
    memset(s, 0, sizeof(*s));
    double *x = malloc((size_t)(a->n > 0 ? a->n : 1) * sizeof(double));
    if (x == NULL)
        return;
    for (long i = 0; i < a->n; i++)
        if (v < a->r[i].nval && isfinite(a->r[i].val[v]))
            x[s->n++] = a->r[i].val[v];
    if (s->n > 0) {
        qsort(x, (size_t)s->n, sizeof(double), cmp_double);
        s->min = x[0];
        s->max = x[s->n - 1];
        /* Median: the mean of the middle two for an even count. p95: the nearest rank,
         * ceil(0.95 n) (the smallest value at or above which 5 % of the runs lie). */
        s->median = s->n % 2 ? x[s->n / 2] : 0.5 * (x[s->n / 2 - 1] + x[s->n / 2]);
        long k = (long)ceil(0.95 * (double)s->n);
        s->p95 = x[(k > 0 ? k : 1) - 1];
    }
    free(x);
}

static FILE *open_out(const char *dir, const char *name, char *path, size_t len, char *err,
                      size_t errlen)
{
    snprintf(path, len, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    if (f == NULL)
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
    return f;
}

static int close_out(FILE *f, const char *path, char *err, size_t errlen)
{
    if (fclose(f) != 0) {
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

static int write_junit(const struct camp *c, const struct camp_all *a, const char *dir, char *err,
                       size_t errlen)
{
    char path[CFG_PATH_MAX + 32];
    FILE *f = open_out(dir, "junit.xml", path, sizeof(path), err, errlen);
    if (f == NULL)
        return -1;
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"");
    xml_escape(f, c->name);
    fprintf(f, "\">\n");
    for (long i = 0; i < a->n; i++) {
        const struct camp_result *r = &a->r[i];
        int fails = 0;
        for (int k = 0; k < r->nchecks; k++)
            fails += !r->checks[k].pass;
        /* A run that did not complete (error, crash, timeout) is one more case, in error. */
        bool broken = r->status == CAMP_ERROR || r->status == CAMP_CRASH ||
                      r->status == CAMP_TIMEOUT || (r->status == CAMP_FAIL && r->error[0] != 0);
        fprintf(f, "  <testsuite name=\"");
        xml_escape(f, r->id);
        fprintf(f, "\" tests=\"%d\" failures=\"%d\" errors=\"%d\" time=\"%.3f\">\n",
                r->nchecks + broken, fails, broken, r->wall_s);
        if (broken) {
            fprintf(f, "    <testcase classname=\"");
            xml_escape(f, r->id);
            fprintf(f, "\" name=\"run\" time=\"%.3f\">\n      <error type=\"%s\" message=\"",
                    r->wall_s, camp_status_name(r->status));
            xml_escape(f, r->error);
            fprintf(f, "\">log: runs/");
            xml_escape(f, r->id);
            fprintf(f, ".out</error>\n    </testcase>\n");
        }
        for (int k = 0; k < r->nchecks; k++) {
            fprintf(f, "    <testcase classname=\"");
            xml_escape(f, r->id);
            fprintf(f, "\" name=\"");
            xml_escape(f, r->checks[k].name);
            fprintf(f, "\" time=\"0\"");
            if (r->checks[k].pass) {
                fprintf(f, "/>\n");
                continue;
            }
            fprintf(f, ">\n      <failure message=\"");
            xml_escape(f, r->checks[k].detail);
            fprintf(f, "\">");
            xml_escape(f, r->checks[k].detail);
            fprintf(f, "</failure>\n    </testcase>\n");
        }
        fprintf(f, "  </testsuite>\n");
    }
    fprintf(f, "</testsuites>\n");
    return close_out(f, path, err, errlen);
}

static void csv_field(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s != '\0'; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static int write_csv(const struct camp *c, const struct camp_all *a, const char *dir, char *err,
                     size_t errlen)
{
    char path[CFG_PATH_MAX + 32];
    FILE *f = open_out(dir, "results.csv", path, sizeof(path), err, errlen);
    if (f == NULL)
        return -1;
    fprintf(f, "id,scenario,procedure,anomalies,seed,status,checks,failed,sim_s,wall_s");
    for (int d = 0; d < c->ndisp; d++)
        fprintf(f, ",%s:%s", c->disp[d].file == CFG_SCENARIO ? "scenario" : "spacecraft",
                c->disp[d].path);
    for (int v = 0; v < c->ncoll; v++)
        fprintf(f, ",%s", c->coll[v].name);
    fprintf(f, ",error\n");
    for (long i = 0; i < a->n; i++) {
        const struct camp_result *r = &a->r[i];
        struct camp_run run;
        camp_run_at(c, i, &run);
        int fails = 0;
        for (int k = 0; k < r->nchecks; k++)
            fails += !r->checks[k].pass;
        fprintf(f, "%s,%s,%s,%s,%llu,%s,%d,%d,%.17g,%.3f", run.id, c->scen_name[run.scen],
                c->proc[run.proc].name, c->anom[run.anom].name, (unsigned long long)run.seed,
                camp_status_name(r->status), r->nchecks, fails, r->sim_s, r->wall_s);
        for (int d = 0; d < c->ndisp; d++) {
            fputc(',', f);
            csv_field(f, run.ov.o[d + 1].value);
        }
        for (int v = 0; v < c->ncoll; v++) {
            if (v < r->nval && isfinite(r->val[v]))
                fprintf(f, ",%.17g", r->val[v]);
            else
                fprintf(f, ",");
        }
        fputc(',', f);
        csv_field(f, r->error);
        fputc('\n', f);
    }
    return close_out(f, path, err, errlen);
}

static void summary(const struct camp *c, const struct camp_all *a, FILE *f)
{
    fprintf(f,
            "campaign %s: %ld runs: %ld passed, %ld failed, %ld errors, %ld crashed, %ld timed "
            "out (pass rate %.1f %%)\n",
            c->name, a->n, a->count[CAMP_PASS], a->count[CAMP_FAIL], a->count[CAMP_ERROR],
            a->count[CAMP_CRASH], a->count[CAMP_TIMEOUT],
            a->n > 0 ? 100.0 * (double)a->count[CAMP_PASS] / (double)a->n : 0.0);
    /* One pass over the runs fills the procedure x anomaly-set matrix (64 x 64 at most). */
    static_assert(CAMP_MAX_LIST <= 64, "the pass matrix below is sized for 64 x 64");
    long n[64][64] = {{0}}, ok[64][64] = {{0}};
    for (long i = 0; i < a->n; i++) {
        struct camp_run run;
        camp_run_at(c, i, &run);
        n[run.proc][run.anom]++;
        ok[run.proc][run.anom] += a->r[i].status == CAMP_PASS;
    }
    for (int p = 0; p < c->nproc; p++)
        for (int an = 0; an < c->nanom; an++)
            fprintf(f, "  %-24s x %-20s %ld/%ld passed (%.1f %%)\n", c->proc[p].name,
                    c->anom[an].name, ok[p][an], n[p][an],
                    n[p][an] > 0 ? 100.0 * (double)ok[p][an] / (double)n[p][an] : 0.0);
    for (int v = 0; v < c->ncoll; v++) {
        struct camp_stats s;
        camp_stats_of(a, v, &s);
        if (s.n == 0)
            fprintf(f, "  %s (%s): no valid value in any run\n", c->coll[v].name, c->coll[v].pool);
        else
            fprintf(f, "  %s (%s) over %ld runs: min %.9g median %.9g p95 %.9g max %.9g\n",
                    c->coll[v].name, c->coll[v].pool, s.n, s.min, s.median, s.p95, s.max);
    }
    for (long i = 0; i < a->n; i++)
        if (a->r[i].status != CAMP_PASS)
            fprintf(f, "  %s %s%s%s (replay: artss campaign %s --only %s)\n",
                    camp_status_name(a->r[i].status), a->r[i].id, a->r[i].error[0] ? ": " : "",
                    a->r[i].error, c->path, a->r[i].id);
}

int camp_report_write(const struct camp *c, const struct camp_all *a, const char *dir, FILE *out,
                      char *err, size_t errlen)
{
    if (write_junit(c, a, dir, err, errlen) != 0 || write_csv(c, a, dir, err, errlen) != 0)
        return -1;
    char path[CFG_PATH_MAX + 32];
    FILE *f = open_out(dir, "summary.txt", path, sizeof(path), err, errlen);
    if (f == NULL)
        return -1;
    summary(c, a, f);
    if (close_out(f, path, err, errlen) != 0)
        return -1;
    summary(c, a, out);
    snprintf(path, sizeof(path), "%s/report.html", dir);
    return camp_html_write(c, a, path, err, errlen);
}

/* The campaign's HTML report: one self-contained file (inline style and SVG, no script, nothing
 * fetched) with the pass/fail matrix of procedures (per scenario) against anomaly sets, one cell
 * square per seed linking to the run's output when it did not pass, and a histogram of each
 * collected value. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "camp/camp_report.h"
#include "util/xmlesc.h"

#define HIST_BINS 20

static const char *const colour[] = {"#2e7d32", "#c62828", "#6a1b9a", "#e65100", "#f9a825"};

static void matrix(FILE *f, const struct camp *c, const struct camp_all *a)
{
    fprintf(f, "<h2>Runs</h2>\n<table><tr><th>scenario</th><th>procedure</th>");
    for (int an = 0; an < c->nanom; an++) {
        fprintf(f, "<th>");
        xml_escape(f, c->anom[an].name);
        fprintf(f, "</th>");
    }
    fprintf(f, "</tr>\n");
    for (int sc = 0; sc < c->nscen; sc++) {
        for (int p = 0; p < c->nproc; p++) {
            fprintf(f, "<tr><td>");
            xml_escape(f, c->scen_name[sc]);
            fprintf(f, "</td><td>");
            xml_escape(f, c->proc[p].name);
            fprintf(f, "</td>");
            for (int an = 0; an < c->nanom; an++) {
                fprintf(f, "<td>");
                long base = (((long)sc * c->nproc + p) * c->nanom + an) * (long)c->seed_count;
                for (long k = 0; k < (long)c->seed_count; k++) {
                    const struct camp_result *r = &a->r[base + k];
                    const char *st = camp_status_name(r->status);
                    if (r->status != CAMP_PASS) {
                        fprintf(f, "<a href=\"runs/");
                        xml_escape(f, r->id);
                        fprintf(f, ".out\">");
                    }
                    fprintf(f, "<span class=\"c\" style=\"background:%s\" title=\"",
                            colour[r->status]);
                    xml_escape(f, r->id);
                    fprintf(f, ": %s", st);
                    if (r->error[0] != '\0') {
                        fprintf(f, ": ");
                        xml_escape(f, r->error);
                    }
                    fprintf(f, "\"></span>");
                    if (r->status != CAMP_PASS)
                        fprintf(f, "</a>");
                }
                fprintf(f, "</td>");
            }
            fprintf(f, "</tr>\n");
        }
    }
    fprintf(f, "</table>\n<p>");
    for (int s = 0; s < 5; s++)
        fprintf(f, "<span class=\"c\" style=\"background:%s\"></span> %s %ld &nbsp; ", colour[s],
                camp_status_name((enum camp_status)s), a->count[s]);
    fprintf(f, "(one square per seed; those not passed link to the run's output)</p>\n");
}

static void histogram(FILE *f, const struct camp *c, const struct camp_all *a, int v)
{
    struct camp_stats s;
    camp_stats_of(a, v, &s);
    fprintf(f, "<h3>");
    xml_escape(f, c->coll[v].name);
    fprintf(f, " (");
    xml_escape(f, c->coll[v].pool);
    fprintf(f, ")</h3>\n");
    if (s.n == 0) {
        fprintf(f, "<p>no valid value in any run</p>\n");
        return;
    }
    fprintf(f, "<p>%ld runs: min %.9g, median %.9g, p95 %.9g, max %.9g</p>\n", s.n, s.min, s.median,
            s.p95, s.max);
    long bins[HIST_BINS] = {0}, top = 1;
    double w = (s.max - s.min) / HIST_BINS;
    for (long i = 0; i < a->n; i++) {
        if (v >= a->r[i].nval || !isfinite(a->r[i].val[v]))
            continue;
        int b = w > 0 ? (int)((a->r[i].val[v] - s.min) / w) : 0;
        b = b < 0 ? 0 : b >= HIST_BINS ? HIST_BINS - 1 : b;
        if (++bins[b] > top)
            top = bins[b];
    }
    const int W = 400, H = 120, bw = W / HIST_BINS;
    fprintf(f, "<svg width=\"%d\" height=\"%d\" xmlns=\"http://www.w3.org/2000/svg\">\n", W + 2,
            H + 20);
    for (int b = 0; b < HIST_BINS; b++) {
        int h = (int)((double)bins[b] * H / (double)top);
        fprintf(f,
                "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"#1565c0\">"
                "<title>%.6g .. %.6g: %ld</title></rect>\n",
                1 + b * bw, H - h, bw - 1, h, s.min + b * w, s.min + (b + 1) * w, bins[b]);
    }
    fprintf(f,
            "<text x=\"1\" y=\"%d\" font-size=\"11\">%.6g</text>"
            "<text x=\"%d\" y=\"%d\" font-size=\"11\" text-anchor=\"end\">%.6g</text>\n</svg>\n",
            H + 15, s.min, W, H + 15, s.max);
}

int camp_html_write(const struct camp *c, const struct camp_all *a, const char *path, char *err,
                    size_t errlen)
{
    FILE *f = fopen(path, "w");
    if (f == NULL) {
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
        return -1;
    }
    fprintf(f, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Campaign ");
    xml_escape(f, c->name);
    fprintf(f, "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:"
               "collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left}"
               ".c{display:inline-block;width:12px;height:12px;margin:1px}</style></head>\n"
               "<body><h1>Campaign ");
    xml_escape(f, c->name);
    fprintf(f,
            "</h1>\n<p>%ld runs: %ld passed (%.1f %%), %ld failed, %ld errors, %ld crashed, "
            "%ld timed out. Campaign seed %llu, scenario seeds %llu to %llu.</p>\n",
            a->n, a->count[CAMP_PASS],
            a->n > 0 ? 100.0 * (double)a->count[CAMP_PASS] / (double)a->n : 0.0,
            a->count[CAMP_FAIL], a->count[CAMP_ERROR], a->count[CAMP_CRASH], a->count[CAMP_TIMEOUT],
            (unsigned long long)c->seed, (unsigned long long)c->seed_from,
            (unsigned long long)(c->seed_from + c->seed_count - 1));
    matrix(f, c, a);
    if (c->ncoll > 0)
        fprintf(f, "<h2>Collected values</h2>\n");
    for (int v = 0; v < c->ncoll; v++)
        histogram(f, c, a, v);
    fprintf(f, "</body></html>\n");
    if (fclose(f) != 0) {
        snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

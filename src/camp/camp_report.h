/* The campaign's reports, from the result files in DIR/runs (so a resumed campaign reports every
 * run, done now or before): DIR/junit.xml (a test suite per run, a test case per check), DIR/
 * results.csv (a row per run with the collected values), DIR/summary.txt (pass rates, and min /
 * median / p95 / max of each collected value) and DIR/report.html (camp_html.c). */
#ifndef ARTSS_CAMP_REPORT_H
#define ARTSS_CAMP_REPORT_H

#include <stdio.h>

#include "camp/camp.h"
#include "camp/camp_result.h"

struct camp_all {
    long n;
    struct camp_result *r; /* by run index; a run without a result has status CAMP_ERROR */
    bool *have;
    long count[5]; /* by status */
};

int camp_all_read(const struct camp *c, const char *dir, struct camp_all *a);
void camp_all_free(struct camp_all *a);

/* Statistics of collected value V over the runs where it is a number: 0 when there is none. */
struct camp_stats {
    long n;
    double min, median, p95, max;
};
void camp_stats_of(const struct camp_all *a, int v, struct camp_stats *s);

/* Writes the four reports and prints the summary on OUT. 0, or -1 with err. */
int camp_report_write(const struct camp *c, const struct camp_all *a, const char *dir, FILE *out,
                      char *err, size_t errlen);
int camp_html_write(const struct camp *c, const struct camp_all *a, const char *path, char *err,
                    size_t errlen);

#endif

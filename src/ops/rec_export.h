/* Reading a recording back: pool entries of an SQLite recording (rec.h) as CSV for analysis
 * tools, either at every sample time or on a regular grid with sample-and-hold. */
#ifndef ARTSS_REC_EXPORT_H
#define ARTSS_REC_EXPORT_H

#include <stdint.h>
#include <stdio.h>

struct rec_csv_opts {
    const char *db;
    const char *params;     /* comma-separated pool entry names */
    int64_t from_ns, to_ns; /* INT64_MIN / INT64_MAX: unbounded */
    int64_t every_ns;       /* 0: a row per sample time */
};

/* Returns 0, or -1 with the reason in err. */
int rec_export_csv(const struct rec_csv_opts *o, FILE *out, char *err, size_t errlen);

#endif

/* Reading a recording back (rec_store.h): pool entries as CSV for analysis tools, on every sample
 * time or on a grid of whole multiples of a step with sample-and-hold; the TM stream as a raw
 * CCSDS packet file or as pcapng (link type Wireshark upper PDU, dissector "ccsds") that
 * Wireshark and tshark open and decode as they are; and the TM rows for replay. */
#ifndef ARTSS_REC_EXPORT_H
#define ARTSS_REC_EXPORT_H

#include <sqlite3.h>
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

enum rec_tm_format { REC_TM_RAW, REC_TM_PCAPNG };

/* Writes the TM packets recorded between from_ns and to_ns, in order, to OUT. *count gets their
 * number. Returns 0, or -1 with the reason. */
int rec_export_tm(const char *db, enum rec_tm_format fmt, int64_t from_ns, int64_t to_ns, FILE *out,
                  long *count, char *err, size_t errlen);

/* Opens a recording read-only and checks its format; says on stderr when a journal of a crashed
 * recording holds data the database does not have yet. Returns NULL with the reason. */
sqlite3 *rec_open_read(const char *path, char *err, size_t errlen);
/* The meta value of KEY into buf ("" when it has none); returns buf. */
char *rec_meta(sqlite3 *db, const char *key, char *buf, size_t len);

#endif

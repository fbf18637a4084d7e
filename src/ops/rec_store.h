/* The SQLite side of a recording (format 'artss-recording 2', schema in docs/operations.md):
 * samples are kept per entry in blocks of up to REC_BLOCK samples, one row per block with one
 * REAL column per sample, so that any SQLite client reads them through the view `sample` (one
 * row per sample) while a day of telemetry takes a fraction of the space of a row per sample.
 * Used by the recorder's writer thread and by crash recovery; never on the simulation thread. */
#ifndef ARTSS_REC_STORE_H
#define ARTSS_REC_STORE_H

#include <sqlite3.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define REC_BLOCK  64
#define REC_FORMAT "artss-recording 2"

struct rec_block {
    int n;
    int64_t t[REC_BLOCK];
    double v[REC_BLOCK];
    bool valid[REC_BLOCK];
};

struct rec_store {
    sqlite3 *db;
    sqlite3_stmt *ins_block, *ins_times, *ins_tm, *ins_event;
    int32_t nparams;
    struct rec_block *open; /* [nparams]: the samples not yet in a row */
    uint64_t rows;
};

struct rec_param_info {
    const char *name, *unit, *rule;
};

/* Creates the database PATH (which must not exist) with its schema, meta (key/value pairs, NULL
 * terminated) and params. Returns 0, or -1 with the reason. */
int rec_store_create(struct rec_store *st, const char *path, const char *const *meta,
                     const struct rec_param_info *params, int32_t nparams, char *err,
                     size_t errlen);
/* Opens an existing recording for appending (crash recovery). */
int rec_store_open(struct rec_store *st, const char *path, char *err, size_t errlen);
void rec_store_close(struct rec_store *st);

int rec_store_begin(struct rec_store *st);
int rec_store_commit(struct rec_store *st);
/* Appends a sample of param (samples of one param arrive in time order); writes a row when the
 * block is full. */
int rec_store_sample(struct rec_store *st, int32_t param, int64_t t_ns, bool valid, double eng);
/* Writes every partial block as a row (a flush, so that the database holds every sample). */
int rec_store_flush(struct rec_store *st);
int rec_store_packet(struct rec_store *st, uint64_t seq, int64_t t_ns, const uint8_t *data,
                     size_t len);
int rec_store_event(struct rec_store *st, uint64_t seq, int64_t sim_ns, int64_t wall_ns,
                    const char *sev, const char *source, const char *user, const char *text);
const char *rec_store_error(const struct rec_store *st);

#endif

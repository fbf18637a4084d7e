/* Recording: pool entries at their own rates (an entry is sampled on every tick it was written),
 * telemetry packets and the event log, into an SQLite database in WAL mode. The simulation thread
 * only copies samples into bounded single-producer rings (rec_tick); a recorder thread writes them
 * in transactions committed every 100 ms or sooner, so a crash or kill -9 loses at most the last
 * fraction of a second and never corrupts the file. docs/operations.md has the schema. */
#ifndef ARTSS_REC_H
#define ARTSS_REC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct sim;
struct sim_core;
struct rec;

/* Starts recording the entries matching any of PATTERNS (all when n is 0) into PATH, which must
 * not exist yet. LOSSLESS: when the rings are full the simulation thread waits for the writer
 * (batch runs); otherwise samples are dropped and counted (the simulation's pace comes first).
 * Lock held. Returns the recorder, or NULL with the reason in err. */
struct rec *rec_start(struct sim *s, const char *path, const char (*patterns)[256], int n,
                      bool lossless, char *err, size_t errlen);
/* Per tick on the simulation thread: copies what was written this tick. No allocation. */
void rec_tick(struct rec *r, const struct sim_core *c);
/* Stops: the writer drains the rings, indexes, closes the database; then frees R. */
void rec_stop(struct rec *r);
/* One `status` line. */
void rec_describe(const struct rec *r, char *buf, size_t len);
const char *rec_path(const struct rec *r);
/* True when the writer failed (it logged why); the recorder should be stopped. */
bool rec_failed(const struct rec *r);

#endif

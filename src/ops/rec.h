/* Recording: the pool entries a recording profile asks for, at the rates it asks (rec_profile.h),
 * every telemetry packet and the event log, into an SQLite database (rec_store.h). The
 * simulation thread only applies the profile's rules to the entries due this tick and copies the
 * samples into rings; a writer thread packs them into blocks in SQLite. The rings live in a
 * memory-mapped journal file beside the database (FILE.ring), so samples and packets survive a
 * kill -9 of the process in the kernel's page cache and rec_recover() folds them into the
 * database afterwards. Nothing the profile asks for is dropped: a tick that finds the ring full
 * waits for the writer. docs/operations.md has the schema and the guarantees. */
#ifndef ARTSS_REC_H
#define ARTSS_REC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct sim;
struct sim_core;
struct rec;
struct rec_profile;

/* Starts recording what PROFILE asks for into PATH, which must not exist yet (nor PATH.ring).
 * Lock held. Returns the recorder, or NULL with the reason in err. */
struct rec *rec_start(struct sim *s, const char *path, const struct rec_profile *profile, char *err,
                      size_t errlen);
/* Per tick on the simulation thread: the samples due this tick and new TM packets. No
 * allocation. */
void rec_tick(struct rec *r, const struct sim_core *c);
/* Stops: the writer drains the rings into the database, closes it and removes the journal;
 * then frees R. */
void rec_stop(struct rec *r);
/* One `status` line. */
void rec_describe(const struct rec *r, char *buf, size_t len);
const char *rec_path(const struct rec *r);
/* True when the writer failed (it logged why); the recorder should be stopped. */
bool rec_failed(const struct rec *r);

/* After a crash: folds what PATH.ring holds beyond the database into PATH and removes the
 * journal. Returns 1 when something was recovered (summary in msg), 0 when there was no
 * journal, -1 with the reason (a recording still in progress, a damaged journal: the database is
 * left as it was). */
int rec_recover(const char *path, char *msg, size_t msglen);

#endif

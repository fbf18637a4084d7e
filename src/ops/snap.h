/* Save and restore of the whole simulation state: every model's state (the arena), the pool
 * (values, validity, forced telemetry), the kernel's time and counters, the TM/TC service state
 * (formatter counters, dwell, command verification, queued commands) and the active anomalies.
 * Random generators live inside model states and come with them. A file names its format version,
 * spacecraft and a layout fingerprint, carries a checksum, and is written atomically. Restoring
 * checks every field it takes (names and units equal to the running layout's, counters and
 * indices in range, strings terminated, flags 0 or 1, numbers finite where they must be, each
 * model's own state check) before anything changes; a file that fails any check is refused with
 * the simulation untouched. docs/operations.md describes the format.
 *
 * The control port and the console read and write the file outside the simulator lock
 * (snap_encode / snap_apply around fconf_read / fconf_write); event files use snap_save /
 * snap_restore, which do it all with the lock held. */
#ifndef ARTSS_SNAP_H
#define ARTSS_SNAP_H

#include <stddef.h>
#include <stdint.h>

struct sim;
struct anom_set;

#define SNAP_VERSION 2
/* No snapshot of a real spacecraft comes near this. */
#define SNAP_MAX_BYTES (256u << 20)

/* Lock held: the state as a snapshot file's bytes in a new buffer (free it). 0 or -1. */
int snap_encode(struct sim *s, const struct anom_set *anom, unsigned char **buf, size_t *len,
                char *err, size_t errlen);
/* Lock held: checks the LEN bytes of a snapshot (NAME is what messages call it) and applies them.
 * Returns 0, or -1 with the reason in err and nothing changed. */
int snap_apply(struct sim *s, struct anom_set *anom, const unsigned char *buf, size_t len,
               const char *name, char *err, size_t errlen);

/* snap_apply's checks alone: 0 when snap_apply would apply BUF, nothing changed either way. */
int snap_check(struct sim *s, struct anom_set *anom, const unsigned char *buf, size_t len,
               const char *name, char *err, size_t errlen);
/* The simulation time a snapshot was taken at (header only, unchecked). 0, or -1 for no snapshot.
 */
int snap_time(const unsigned char *buf, size_t len, int64_t *t_ns);

/* Lock held, file work included: NAME inside the file directory ROOT (util/fconf.h). */
int snap_save(struct sim *s, const struct anom_set *anom, const char *root, const char *name,
              char *err, size_t errlen);
int snap_restore(struct sim *s, struct anom_set *anom, const char *root, const char *name,
                 char *err, size_t errlen);

/* The layout fingerprint of the running core (also printed by `save`). */
uint64_t snap_layout(const struct sim *s);

#endif

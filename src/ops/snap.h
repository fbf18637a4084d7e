/* Save and restore of the whole simulation state: every model's state (the arena), the pool
 * (values, validity, forced telemetry), the kernel's time and counters, the TM/TC service state
 * (formatter counters, dwell, command verification, queued commands) and the active anomalies.
 * Random generators live inside model states and come with them. A file names its format version,
 * spacecraft and a layout fingerprint, carries a checksum, and is written atomically; a file that
 * does not match is refused before anything changes. docs/operations.md describes the format. */
#ifndef ARTSS_SNAP_H
#define ARTSS_SNAP_H

#include <stddef.h>
#include <stdint.h>

struct sim;
struct anom_set;

#define SNAP_VERSION 1

/* Lock held. Return 0, or -1 with the reason in err. */
int snap_save(struct sim *s, const struct anom_set *anom, const char *path, char *err,
              size_t errlen);
int snap_restore(struct sim *s, struct anom_set *anom, const char *path, char *err, size_t errlen);

/* The layout fingerprint of the running core (also printed by `save`). */
uint64_t snap_layout(const struct sim *s);

#endif

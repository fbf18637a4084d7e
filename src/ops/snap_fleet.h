/* Fleet snapshot files: every spacecraft of a fleet in one file, so that a whole fleet saves and
 * restores at one instant. The file is an index (magic, version, count, each spacecraft's fleet
 * name and snapshot length), the spacecraft's ordinary snapshots (snap.h) back to back, and an
 * FNV-1a checksum of all that. A restore checks the index against the running fleet (same count,
 * same names in the same order), every snapshot as snap_check does and that all share one time,
 * before it changes anything; then it applies them all. docs/fleet.md describes it. */
#ifndef ARTSS_SNAP_FLEET_H
#define ARTSS_SNAP_FLEET_H

#include <stdbool.h>
#include <stddef.h>

struct sim;

#define SNAPF_VERSION   1
#define SNAPF_MAX_BYTES (1024u << 20)

/* Whether BUF starts like a fleet snapshot file. */
bool snapf_is_fleet(const unsigned char *buf, size_t len);
/* Lock held: the whole fleet as a file's bytes in a new buffer (free it). 0 or -1. */
int snapf_encode(struct sim *s, unsigned char **buf, size_t *len, char *err, size_t errlen);
/* Lock held: checks a fleet file completely, then applies it. 0, or -1 with nothing changed. */
int snapf_apply(struct sim *s, const unsigned char *buf, size_t len, const char *name, char *err,
                size_t errlen);

#endif

/* The control port's per-instance key: 32 random bytes (64 hex digits) that artss draws at start
 * and writes to a file only its user can read; a client proves it may command the simulator by
 * sending "auth KEY" first. The file's path is in the banner and in the greeting, so artss-cli and
 * the test harnesses find it themselves (docs/security.md). */
#ifndef ARTSS_CTL_KEY_H
#define ARTSS_CTL_KEY_H

#include <stddef.h>
#include <stdint.h>

#define CTL_KEY_HEX 64

/* The default key file for a control port: $ARTSS_RUN_DIR, else $XDG_RUNTIME_DIR/artss, else
 * /tmp/artss-UID, then "control-PORT.key". The folder is created (mode 0700) when missing and
 * must belong to this user and be closed to others. 0, or -1 with the reason. */
int ctl_key_default_path(uint16_t port, char *out, size_t outlen, char *err, size_t errlen);

/* Draws a new key into hex (CTL_KEY_HEX + 1 bytes) and writes it to PATH, mode 0600, replacing
 * a file of an earlier run. 0 or -1. */
int ctl_key_create(const char *path, char *hex, char *err, size_t errlen);

/* Reads the key from PATH into hex (CTL_KEY_HEX + 1 bytes). 0 or -1 with the reason. */
int ctl_key_read(const char *path, char *hex, char *err, size_t errlen);

#endif

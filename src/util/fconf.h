/* Files that a client names (save, restore, event load and its includes, record) are confined to
 * one directory: a relative name is taken inside it, an absolute one must lie inside it, no name
 * may contain a ".." component, a symbolic link may not lead out of it, and only regular files
 * are read or replaced, opened without blocking (a FIFO or a device is refused, never waited
 * on). docs/security.md describes the rules for users. */
#ifndef ARTSS_FCONF_H
#define ARTSS_FCONF_H

#include <stdbool.h>
#include <stddef.h>

#define FCONF_PATH_MAX 1024

/* Sets ROOT (made absolute, symbolic links resolved) into out. 0, or -1 with the reason. */
int fconf_root(const char *dir, char *out, size_t outlen, char *err, size_t errlen);

/* Resolves NAME inside ROOT into out (absolute). for_write: the file may be missing, its folder
 * must exist. ROOT "/" confines nothing (a batch run's own files): there a relative NAME is taken
 * from the working directory, as a shell would, and may go up with '..'. Returns 0, or -1 with the
 * reason in err (naming NAME, never the file's contents). */
int fconf_path(const char *root, const char *name, bool for_write, char *out, size_t outlen,
               char *err, size_t errlen);

/* Reads the regular file NAME (inside ROOT) of at most max bytes into a new buffer (NUL added
 * after its len bytes; free it). The resolved path goes to path when not NULL. 0 or -1. */
int fconf_read(const char *root, const char *name, size_t max, char **buf, size_t *len, char *path,
               size_t pathlen, char *err, size_t errlen);

/* Replaces (or creates) the regular file NAME inside ROOT with the len bytes of buf, atomically:
 * a temporary file in the same folder, flushed to disk and renamed over it. 0 or -1. */
int fconf_write(const char *root, const char *name, const void *buf, size_t len, char *path,
                size_t pathlen, char *err, size_t errlen);

#endif

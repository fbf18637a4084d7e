/* Finds where a value sits in a YAML file, so that checks made after loading (ranges, cross-
 * references, overlaps) can still report "file:line". libcyaml reports lines for what its schema
 * rejects; everything the code checks later uses this. */
#ifndef ARTSS_YAMLPOS_H
#define ARTSS_YAMLPOS_H

#include <stddef.h>

/* Returns the 1-based line of the node at KEYPATH in the YAML file at PATH, or 0 when the file
 * cannot be read or the path is not there. KEYPATH is mapping keys joined by dots with sequence
 * indices in brackets: "fdm.inertia", "parameters[3].word", "models[0]". */
int yamlpos_line(const char *path, const char *keypath);

/* In the YAML text BUF (LEN bytes), the byte range [*start, *end) of the scalar at KEYPATH (with
 * its quotes when quoted): what an override replaces. Returns its line, 0 when the node is a
 * mapping or a sequence, -1 when the path is not there. */
int yamlpos_scalar_span(const char *buf, size_t len, const char *keypath, size_t *start,
                        size_t *end);

#endif

/* Loading the TM and TC databases with libcyaml, and turning libcyaml's complaints into the
 * "file:line: field: reason" form the rest of the loader uses. */
#ifndef ARTSS_TMDB_YAML_H
#define ARTSS_TMDB_YAML_H

#include <cyaml/cyaml.h>
#include <stddef.h>

/* Loads PATH with SCHEMA into *out (free with tmdb_yaml_free). On a schema error returns -1 with
 * err = "PATH:LINE: FIELD: reason" built from libcyaml's message and its backtrace. */
int tmdb_yaml_load(const char *path, const cyaml_schema_value_t *schema, void **out, char *err,
                   size_t errlen);
void tmdb_yaml_free(const cyaml_schema_value_t *schema, void *data);

/* Formats "PATH:LINE: KEYPATH: why" with LINE from yamlpos_line(PATH, KEYPATH) and returns -1,
 * so checks can `return tmdb_fail(...)`. */
int tmdb_fail(char *err, size_t errlen, const char *path, const char *keypath, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

#endif

/* Loading a YAML data file (scenario, spacecraft, TM and TC databases) with libcyaml, and turning
 * libcyaml's complaints, and the checks made after loading, into one "file:line: field: reason"
 * form. */
#ifndef ARTSS_YAMLLOAD_H
#define ARTSS_YAMLLOAD_H

#include <cyaml/cyaml.h>
#include <stddef.h>

/* Loads PATH with SCHEMA into *out (free with yl_free); an empty document is an error. On a schema
 * error returns -1 with err = "PATH:LINE: FIELD: reason" built from libcyaml's message and its
 * backtrace. */
int yl_load(const char *path, const cyaml_schema_value_t *schema, void **out, char *err,
            size_t errlen);
/* The same with overrides: each replaces the value at KEYPATH (yamlpos key path, which must be a
 * scalar the file holds) by VALUE before libcyaml sees the text, so an overridden value goes
 * through exactly the schema and the checks of a value written in the file, and every error still
 * names the file's own lines. */
struct yl_override {
    const char *keypath;
    const char *value;
};
int yl_load_over(const char *path, const cyaml_schema_value_t *schema, void **out,
                 const struct yl_override *ov, int nov, char *err, size_t errlen);
void yl_free(const cyaml_schema_value_t *schema, void *data);

/* Formats "PATH:LINE: KEYPATH: why" with LINE from yamlpos_line(PATH, KEYPATH) and returns -1,
 * so checks can `return yl_fail(...)`. */
int yl_fail(char *err, size_t errlen, const char *path, const char *keypath, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

#endif

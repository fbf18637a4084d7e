/* Turns libcyaml's log messages ("Invalid INT value: 'xx'" followed by a backtrace of mapping
 * fields with line and column) into one actionable line: "file:line: field.path: reason". */
#ifndef ARTSS_CFG_ERRORS_H
#define ARTSS_CFG_ERRORS_H

#include <cyaml/cyaml.h>
#include <stdarg.h>
#include <stddef.h>

#define CFG_ERR_FIELDS 16

struct cfg_errors {
    char reason[256];                /* the first error message */
    char fields[CFG_ERR_FIELDS][64]; /* backtrace field names, innermost first */
    int nfields;
    int line;          /* line of the innermost backtrace entry, 0 if none */
    char pending[512]; /* a message split over several log calls */
};

void cfg_errors_init(struct cfg_errors *ce);
void cfg_errors_log(cyaml_log_t level, void *ctx, const char *fmt, va_list args);
void cfg_errors_format(const struct cfg_errors *ce, const char *path, const char *fallback,
                       char *err, size_t errlen);

#endif

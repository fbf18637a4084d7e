/* Collects libcyaml's error log for one load and formats it as "file:line: field: reason". */
#include "config/cfg_errors.h"

#include <stdio.h>
#include <string.h>

void cfg_errors_init(struct cfg_errors *ce)
{
    memset(ce, 0, sizeof(*ce));
}

/* Handles one complete message line. */
static void take_line(struct cfg_errors *ce, const char *msg)
{
    if (strncmp(msg, "Load: ", 6) == 0)
        msg += 6;
    while (*msg == ' ')
        msg++;
    if (strncmp(msg, "Backtrace:", 10) == 0 || *msg == '\0')
        return;
    int line = 0;
    const char *lp = strstr(msg, "(line: ");
    if (lp != NULL)
        sscanf(lp, "(line: %d", &line);
    if (strncmp(msg, "in ", 3) == 0) {
        const char *q = strchr(msg, '\'');
        if (q != NULL && ce->nfields < CFG_ERR_FIELDS) {
            const char *q2 = strchr(q + 1, '\'');
            size_t n = q2 != NULL ? (size_t)(q2 - q - 1) : strlen(q + 1);
            if (n >= sizeof(ce->fields[0]))
                n = sizeof(ce->fields[0]) - 1;
            memcpy(ce->fields[ce->nfields], q + 1, n);
            ce->fields[ce->nfields][n] = '\0';
            ce->nfields++;
        }
        if (ce->line == 0)
            ce->line = line;
        return;
    }
    if (ce->reason[0] == '\0') {
        snprintf(ce->reason, sizeof(ce->reason), "%s", msg);
        size_t n = strlen(ce->reason);
        while (n > 0 && (ce->reason[n - 1] == '\n' || ce->reason[n - 1] == '.'))
            ce->reason[--n] = '\0';
        /* libyaml syntax errors carry their own position. */
        if (ce->line == 0 && line > 0)
            ce->line = line;
    }
}

void cfg_errors_log(cyaml_log_t level, void *ctx, const char *fmt, va_list args)
{
    struct cfg_errors *ce = ctx;
    if (level < CYAML_LOG_ERROR)
        return;
    size_t used = strlen(ce->pending);
    vsnprintf(ce->pending + used, sizeof(ce->pending) - used, fmt, args);
    char *nl;
    while ((nl = strchr(ce->pending, '\n')) != NULL) {
        *nl = '\0';
        take_line(ce, ce->pending);
        memmove(ce->pending, nl + 1, strlen(nl + 1) + 1);
    }
}

void cfg_errors_format(const struct cfg_errors *ce, const char *path, const char *fallback,
                       char *err, size_t errlen)
{
    char field[256] = "";
    size_t off = 0;
    for (int i = ce->nfields - 1; i >= 0 && off < sizeof(field); i--)
        off += (size_t)snprintf(field + off, sizeof(field) - off, "%s%s", off > 0 ? "." : "",
                                ce->fields[i]);
    const char *why = ce->reason[0] != '\0' ? ce->reason : fallback;
    if (ce->line > 0 && field[0] != '\0')
        snprintf(err, errlen, "%s:%d: %s: %s", path, ce->line, field, why);
    else if (ce->line > 0)
        snprintf(err, errlen, "%s:%d: %s", path, ce->line, why);
    else
        snprintf(err, errlen, "%s: %s", path, why);
}

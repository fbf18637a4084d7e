/* A growable text buffer for replies and client output on the I/O side (never in a model step).
 * On allocation failure it stays valid and sets `oom`, so callers check once at the end. */
#ifndef ARTSS_STRBUF_H
#define ARTSS_STRBUF_H

#include <stdbool.h>
#include <stddef.h>

struct strbuf {
    char *p;
    size_t len, cap;
    bool oom;
};

void sb_init(struct strbuf *b);
void sb_free(struct strbuf *b);
void sb_clear(struct strbuf *b);
void sb_add(struct strbuf *b, const char *data, size_t n);
void sb_printf(struct strbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Drops the first n bytes (after they were written to a socket). */
void sb_consume(struct strbuf *b, size_t n);

#endif

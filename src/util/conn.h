/* A non-blocking TCP connection on the I/O loop: its socket, its peer's address and the output
 * it has not yet taken. Shared by every server of the simulator (control port, TTC link), which
 * each decide what to do with a peer that stops reading. */
#ifndef ARTSS_CONN_H
#define ARTSS_CONN_H

#include <stdbool.h>
#include <stdint.h>

#include "util/ioloop.h"
#include "util/strbuf.h"

struct conn {
    int fd;
    struct ioloop *loop;
    struct io_handler h;
    struct strbuf out; /* queued, not yet sent */
    bool writing;      /* EPOLLOUT armed */
    char peer[32];     /* "address:port" */
};

/* Accepts the next connection of listening socket lfd into c, non-blocking, registered for input
 * with handler fn(ctx, events). Returns 0, or -1 when there was none to accept. */
int conn_accept(struct conn *c, int lfd, struct ioloop *loop, void (*fn)(void *, uint32_t),
                void *ctx);
/* Sends what the socket takes now and arms EPOLLOUT for the rest. Returns -1 when the
 * connection is broken (the caller closes it). */
int conn_flush(struct conn *c);
void conn_close(struct conn *c);

#endif

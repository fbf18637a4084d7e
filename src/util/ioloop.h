/* A small epoll loop for the I/O thread: sockets register a handler; nothing here blocks on a
 * peer, so no client can hold up another or the simulation. */
#ifndef ARTSS_IOLOOP_H
#define ARTSS_IOLOOP_H

#include <stdint.h>

struct io_handler {
    void (*fn)(void *ctx, uint32_t events);
    void *ctx;
};

struct ioloop {
    int epfd;
};

int io_open(struct ioloop *l);
void io_close(struct ioloop *l);
int io_add(struct ioloop *l, int fd, uint32_t events, struct io_handler *h);
int io_mod(struct ioloop *l, int fd, uint32_t events, struct io_handler *h);
void io_del(struct ioloop *l, int fd);
/* Waits up to timeout_ms and dispatches ready handlers. Returns how many ran, -1 on error. */
int io_run_once(struct ioloop *l, int timeout_ms);

/* Opens a non-blocking TCP listening socket on host:port (port 0 picks a free one, *bound gets
 * the port used). Returns the fd, or -1 with a reason. */
int io_listen_tcp(const char *host, uint16_t port, uint16_t *bound, char *err, unsigned errlen);
int io_set_nonblock(int fd);

#endif

/* Accepting, flushing and closing non-blocking connections. */
#include "util/conn.h"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <stdio.h>
#include <string.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

int conn_accept(struct conn *c, int lfd, struct ioloop *loop, void (*fn)(void *, uint32_t),
                void *ctx)
{
    struct sockaddr_in sa;
    socklen_t len = sizeof(sa);
    int fd = accept(lfd, (struct sockaddr *)&sa, &len);
    if (fd < 0)
        return -1;
    io_set_nonblock(fd);
    memset(c, 0, sizeof(*c));
    c->fd = fd;
    c->loop = loop;
    c->h.fn = fn;
    c->h.ctx = ctx;
    char ip[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &sa.sin_addr, ip, sizeof(ip));
    snprintf(c->peer, sizeof(c->peer), "%s:%u", ip, ntohs(sa.sin_port));
    sb_init(&c->out);
    io_add(loop, fd, EPOLLIN, &c->h);
    return 0;
}

int conn_flush(struct conn *c)
{
    while (c->out.len > 0) {
        ssize_t n = send(c->fd, c->out.p, c->out.len, MSG_NOSIGNAL | MSG_DONTWAIT);
        if (n > 0) {
            sb_consume(&c->out, (size_t)n);
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
            break;
        return -1;
    }
    bool want = c->out.len > 0;
    if (want != c->writing) {
        c->writing = want;
        io_mod(c->loop, c->fd, EPOLLIN | (want ? EPOLLOUT : 0u), &c->h);
    }
    return 0;
}

void conn_close(struct conn *c)
{
    io_del(c->loop, c->fd);
    close(c->fd);
    sb_free(&c->out);
    c->fd = -1;
}

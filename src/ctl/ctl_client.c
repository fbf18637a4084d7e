/* Control-port client: a non-blocking socket driven by poll() with deadlines, so no call can hang
 * longer than the caller's timeout, and a fixed input buffer, so a misbehaving server cannot make
 * the client allocate without bound. */
#include "ctl/ctl_client.h"
#include "ctl/ctl_key.h"

#include <errno.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

static int64_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

/* Milliseconds left until deadline (negative deadline: for ever, -1 for poll). */
static int left_ms(int64_t deadline)
{
    if (deadline < 0)
        return -1;
    int64_t d = deadline - now_ms();
    if (d < 0)
        return 0;
    return d > INT32_MAX ? INT32_MAX : (int)d;
}

static int64_t deadline_of(int timeout_ms)
{
    return timeout_ms < 0 ? -1 : now_ms() + timeout_ms;
}

void ctlc_init(struct ctlc *c)
{
    c->fd = -1;
    c->len = 0;
    c->bye[0] = '\0';
}

void ctlc_close(struct ctlc *c)
{
    if (c->fd >= 0)
        close(c->fd);
    c->fd = -1;
    c->len = 0;
}

static int try_connect(const struct addrinfo *ai, int timeout_ms, int *fd_out)
{
    int fd = socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0)
        return errno;
    int r = connect(fd, ai->ai_addr, ai->ai_addrlen);
    if (r < 0 && errno != EINPROGRESS) {
        int e = errno;
        close(fd);
        return e;
    }
    if (r < 0) {
        struct pollfd p = {fd, POLLOUT, 0};
        int64_t deadline = deadline_of(timeout_ms);
        do
            r = poll(&p, 1, left_ms(deadline));
        while (r < 0 && errno == EINTR);
        if (r == 0) {
            close(fd);
            return ETIMEDOUT;
        }
        int e = 0;
        socklen_t el = sizeof(e);
        if (r < 0 || getsockopt(fd, SOL_SOCKET, SO_ERROR, &e, &el) < 0)
            e = errno;
        if (e != 0) {
            close(fd);
            return e;
        }
    }
    /* Commands are single short lines: send each at once rather than waiting to coalesce. */
    int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    *fd_out = fd;
    return 0;
}

static int tcp_connect(struct ctlc *c, const char *host, int port, int timeout_ms, char *err,
                       size_t errlen)
{
    ctlc_init(c);
    char service[16];
    snprintf(service, sizeof(service), "%d", port);
    struct addrinfo hints = {0}, *res = NULL;
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    int g = getaddrinfo(host, service, &hints, &res);
    if (g != 0) {
        snprintf(err, errlen, "cannot connect to %s:%d: %s", host, port, gai_strerror(g));
        return -1;
    }
    int e = ECONNREFUSED;
    for (struct addrinfo *ai = res; ai != NULL; ai = ai->ai_next) {
        e = try_connect(ai, timeout_ms, &c->fd);
        if (e == 0)
            break;
    }
    freeaddrinfo(res);
    if (e != 0) {
        snprintf(err, errlen, "cannot connect to %s:%d: %s", host, port,
                 e == ETIMEDOUT ? "no answer within the timeout" : strerror(e));
        c->fd = -1;
        return -1;
    }
    return 0;
}

/* The greeting names the key file when the server wants one ("... auth FILE"): the key is read
 * from $ARTSS_CONTROL_KEY_FILE when set (a client on another machine keeps its copy there), else
 * from that file, and sent as "auth KEY". The greeting stays in the buffer, so that callers see
 * it as the first asynchronous line, as before. */
static int authenticate(struct ctlc *c, int timeout_ms, char *err, size_t errlen)
{
    char hello[CTLC_LINE_MAX + 2];
    int r = ctlc_read_line(c, hello, sizeof(hello), timeout_ms, err, errlen);
    if (r <= 0)
        return r == 0 ? 0 : -1; /* no greeting: a server without authentication */
    const char *auth = strstr(hello, " auth ");
    int rc = 0;
    if (strncmp(hello, "* hello ", 8) == 0 && auth != NULL) {
        const char *env = getenv("ARTSS_CONTROL_KEY_FILE");
        const char *path = env != NULL && env[0] != '\0' ? env : auth + 6;
        char key[CTL_KEY_HEX + 1], line[CTL_KEY_HEX + 8], why[1200];
        struct ctlc_handler none = {NULL, NULL, NULL};
        if (ctl_key_read(path, key, why, sizeof(why)) != 0) {
            snprintf(err, errlen, "the control port asks for its key: %s", why);
            rc = -1;
        } else {
            snprintf(line, sizeof(line), "auth %s", key);
            r = ctlc_command(c, line, &none, timeout_ms, why, sizeof(why));
            if (r != 0) {
                snprintf(err, errlen, "the control port refused the key from %s: %s", path, why);
                rc = -1;
            }
        }
    }
    /* Put the greeting back in front of whatever else arrived. */
    size_t n = strlen(hello);
    if (rc == 0 && c->len + n + 1 <= sizeof(c->buf)) {
        memmove(c->buf + n + 1, c->buf, c->len);
        memcpy(c->buf, hello, n);
        c->buf[n] = '\n';
        c->len += n + 1;
    }
    return rc;
}

int ctlc_connect(struct ctlc *c, const char *host, int port, int timeout_ms, char *err,
                 size_t errlen)
{
    if (tcp_connect(c, host, port, timeout_ms, err, errlen) != 0)
        return -1;
    if (authenticate(c, timeout_ms, err, errlen) != 0) {
        ctlc_close(c);
        return -1;
    }
    return 0;
}

int ctlc_dial(const char *hostport, int timeout_ms, char *err, size_t errlen)
{
    char host[256];
    int port = 0;
    struct ctlc c;
    if (ctlc_parse_endpoint(hostport, host, sizeof(host), &port, err, errlen) != 0 ||
        tcp_connect(&c, host, port, timeout_ms, err, errlen) != 0)
        return -1;
    int fl = fcntl(c.fd, F_GETFL, 0);
    fcntl(c.fd, F_SETFL, fl & ~O_NONBLOCK);
    return c.fd;
}

int ctlc_send(struct ctlc *c, const char *line, int timeout_ms, char *err, size_t errlen)
{
    if (c->fd < 0) {
        snprintf(err, errlen, "not connected");
        return -1;
    }
    size_t n = strlen(line);
    char *msg = malloc(n + 1);
    if (msg == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    memcpy(msg, line, n);
    msg[n++] = '\n';
    int64_t deadline = deadline_of(timeout_ms);
    size_t done = 0;
    int rc = 0;
    while (done < n) {
        ssize_t w = send(c->fd, msg + done, n - done, MSG_NOSIGNAL);
        if (w > 0) {
            done += (size_t)w;
            continue;
        }
        if (w < 0 && errno == EINTR)
            continue;
        if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            struct pollfd p = {c->fd, POLLOUT, 0};
            int r = poll(&p, 1, left_ms(deadline));
            if (r > 0 || (r < 0 && errno == EINTR))
                continue;
            snprintf(err, errlen, "the server took no input within the timeout");
        } else {
            snprintf(err, errlen, "cannot send to the server: %s", strerror(errno));
        }
        rc = -1;
        break;
    }
    free(msg);
    return rc;
}

/* Moves a complete line out of the buffer, if there is one. */
static bool take_line(struct ctlc *c, char *line, size_t len)
{
    char *nl = memchr(c->buf, '\n', c->len);
    if (nl == NULL)
        return false;
    size_t n = (size_t)(nl - c->buf);
    size_t keep = n;
    if (keep > 0 && c->buf[keep - 1] == '\r')
        keep--;
    if (len > 0) {
        size_t k = keep < len - 1 ? keep : len - 1;
        memcpy(line, c->buf, k);
        line[k] = '\0';
    }
    c->len -= n + 1;
    memmove(c->buf, nl + 1, c->len);
    return true;
}

static void note_bye(struct ctlc *c, const char *line)
{
    if (strncmp(line, "* bye", 5) == 0 && (line[5] == ' ' || line[5] == '\0'))
        snprintf(c->bye, sizeof(c->bye), "%s", line[5] ? line + 6 : "");
}

int ctlc_read_line(struct ctlc *c, char *line, size_t len, int timeout_ms, char *err, size_t errlen)
{
    int64_t deadline = deadline_of(timeout_ms);
    for (;;) {
        if (take_line(c, line, len)) {
            if (len > 0)
                note_bye(c, line);
            return 1;
        }
        if (c->fd < 0) {
            snprintf(err, errlen, "not connected");
            return -1;
        }
        if (c->len >= sizeof(c->buf)) {
            snprintf(err, errlen, "the server sent a line longer than %d bytes", CTLC_LINE_MAX);
            return -1;
        }
        ssize_t r = recv(c->fd, c->buf + c->len, sizeof(c->buf) - c->len, 0);
        if (r > 0) {
            c->len += (size_t)r;
            continue;
        }
        if (r == 0) {
            if (c->bye[0] != '\0')
                snprintf(err, errlen, "the server closed the connection (%s)", c->bye);
            else
                snprintf(err, errlen, "the server closed the connection");
            return -1;
        }
        if (errno == EINTR)
            continue;
        if (errno != EAGAIN && errno != EWOULDBLOCK) {
            snprintf(err, errlen, "connection to the server failed: %s", strerror(errno));
            return -1;
        }
        int wait = left_ms(deadline);
        if (wait == 0)
            return 0;
        struct pollfd p = {c->fd, POLLIN, 0};
        int pr = poll(&p, 1, wait);
        if (pr == 0)
            return 0;
        if (pr < 0 && errno != EINTR) {
            snprintf(err, errlen, "poll: %s", strerror(errno));
            return -1;
        }
    }
}

/* "ok N" with N a decimal count; anything else is not a reply header. */
static bool ok_header(const char *line, long *n)
{
    if (strncmp(line, "ok ", 3) != 0)
        return false;
    const char *p = line + 3;
    if (*p < '0' || *p > '9')
        return false;
    char *end;
    long v = strtol(p, &end, 10);
    if (*end != '\0' || v < 0 || v > CTLC_DATA_MAX)
        return false;
    *n = v;
    return true;
}

int ctlc_reply(struct ctlc *c, const struct ctlc_handler *h, int timeout_ms, char *err,
               size_t errlen)
{
    int64_t deadline = deadline_of(timeout_ms);
    char *line = malloc(CTLC_LINE_MAX + 1);
    if (line == NULL) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    long expect = -1; /* data lines still to come; -1 before the header */
    int rc = -1;
    for (;;) {
        int r = ctlc_read_line(c, line, CTLC_LINE_MAX + 1, left_ms(deadline), err, errlen);
        if (r < 0)
            break;
        if (r == 0) {
            snprintf(err, errlen, "no reply from the server within the timeout");
            break;
        }
        if (expect > 0) {
            if (h != NULL && h->data != NULL)
                h->data(h->ctx, line);
            if (--expect == 0) {
                rc = 0;
                break;
            }
            continue;
        }
        if (line[0] == '*' && (line[1] == ' ' || line[1] == '\0')) {
            if (h != NULL && h->async != NULL)
                h->async(h->ctx, line);
            continue;
        }
        if (strncmp(line, "error:", 6) == 0) {
            snprintf(err, errlen, "%s", line[6] == ' ' ? line + 7 : line + 6);
            rc = 1;
            break;
        }
        if (ok_header(line, &expect)) {
            if (expect == 0) {
                rc = 0;
                break;
            }
            continue;
        }
        snprintf(err, errlen, "the server sent something that is not a reply: '%.80s'", line);
        break;
    }
    if (rc < 0 && expect > 0 && strstr(err, "closed") != NULL) {
        size_t n = strlen(err);
        snprintf(err + n, errlen > n ? errlen - n : 0, " with %ld reply lines still to come",
                 expect);
    }
    free(line);
    return rc;
}

int ctlc_command(struct ctlc *c, const char *line, const struct ctlc_handler *h, int timeout_ms,
                 char *err, size_t errlen)
{
    if (ctlc_send(c, line, timeout_ms, err, errlen) < 0)
        return -1;
    return ctlc_reply(c, h, timeout_ms, err, errlen);
}

int ctlc_parse_port(const char *s, int *port)
{
    if (*s < '0' || *s > '9')
        return -1;
    char *end;
    long v = strtol(s, &end, 10);
    if (*end != '\0' || v < 1 || v > 65535)
        return -1;
    *port = (int)v;
    return 0;
}

int ctlc_parse_endpoint(const char *s, char *host, size_t hostlen, int *port, char *err,
                        size_t errlen)
{
    const char *colon;
    const char *hs = s;
    size_t hl;
    if (s[0] == '[') {
        const char *close = strchr(s, ']');
        if (close == NULL || (close[1] != '\0' && close[1] != ':')) {
            snprintf(err, errlen, "'%s' is not HOST:PORT ([ without ])", s);
            return -1;
        }
        hs = s + 1;
        hl = (size_t)(close - hs);
        colon = close[1] == ':' ? close + 1 : NULL;
    } else {
        colon = strrchr(s, ':');
        if (colon != NULL && strchr(s, ':') != colon) {
            snprintf(err, errlen, "'%s' is not HOST:PORT (write an IPv6 address as [ADDR]:PORT)",
                     s);
            return -1;
        }
        hl = colon != NULL ? (size_t)(colon - s) : strlen(s);
    }
    if (hl >= hostlen) {
        snprintf(err, errlen, "host name in '%s' is too long", s);
        return -1;
    }
    if (colon != NULL && ctlc_parse_port(colon + 1, port) < 0) {
        snprintf(err, errlen, "'%s': the port must be a number from 1 to 65535", s);
        return -1;
    }
    if (hl > 0) {
        memcpy(host, hs, hl);
        host[hl] = '\0';
    }
    return 0;
}

/* TTC link connections: telemetry fan-out with per-client loss, telecommand framing and intake. */
#include "iface/ttc.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "config/cfg.h"
#include "tmtc/ccsds.h"
#include "tmtc/tms.h"

static void log_client(struct ttc_client *c, enum ev_severity sev, const char *what)
{
    struct sim *s = c->srv->sim;
    evlog_add(&s->log, s->core->t_ns, sev, "ttc", c->conn.peer, "%s client: %s",
              c->tm ? "telemetry" : "telecommand", what);
}

static void client_close(struct ttc_client *c, const char *why)
{
    struct ttc_server *t = c->srv;
    for (int i = 0; i < TTC_MAX_CLIENTS; i++)
        if (t->clients[i] == c)
            t->clients[i] = NULL;
    if (why != NULL) {
        char msg[200];
        snprintf(msg, sizeof(msg),
                 "disconnected: %s (%llu packets dropped, %llu TC accepted, "
                 "%llu rejected)",
                 why, (unsigned long long)c->dropped, (unsigned long long)c->accepted,
                 (unsigned long long)c->rejected);
        log_client(c, EV_INFO, msg);
    }
    if (!c->tm && c->inlen > 0) {
        /* The start of a packet whose rest never came: not executed, and said so. */
        char msg[160];
        snprintf(msg, sizeof(msg),
                 "an incomplete telecommand packet (%zu bytes) was discarded at disconnect",
                 c->inlen);
        log_client(c, EV_WARNING, msg);
    }
    conn_close(&c->conn);
    free(c);
}

static int client_flush(struct ttc_client *c)
{
    if (conn_flush(&c->conn) == 0)
        return 0;
    client_close(c, "connection lost while sending");
    return -1;
}

/* Frames telecommand packets by their primary header's length field and hands each to the
 * TM/TC service; a header that cannot start a packet of ours costs one byte of resynchronisation.
 */
static void tc_take(struct ttc_client *c)
{
    struct sim *s = c->srv->sim;
    size_t off = 0;
    while (c->inlen - off >= CCSDS_PRIMARY_LEN) {
        const uint8_t *p = c->in + off;
        size_t total = (size_t)((p[4] << 8) | p[5]) + CCSDS_PRIMARY_LEN + 1;
        size_t take = total;
        if (total > TTC_TC_MAX)
            take = 1; /* cannot be one of ours: out of sync, slide by one byte */
        else if (c->inlen - off < total)
            break; /* wait for the rest */
        sim_lock(s);
        enum tc_reject r = TC_REJ_LONG;
        struct tc_cmd cmd;
        if (s->core->tms != NULL)
            r = tms_submit(s->core->tms, s->core, s->state == SIM_RUNNING, p,
                           total > TTC_TC_MAX ? c->inlen - off : total, c->conn.peer, &s->log,
                           &cmd);
        sim_unlock(s);
        off += take;
        if (r == TC_ACCEPTED) {
            c->accepted++;
            c->bad_in_row = 0;
        } else {
            c->rejected++;
            if (++c->bad_in_row >= TTC_MAX_BAD) {
                client_close(c, "too many rejected packets in a row");
                return;
            }
        }
    }
    memmove(c->in, c->in + off, c->inlen - off);
    c->inlen -= off;
}

static void client_read(struct ttc_client *c)
{
    uint8_t buf[4096];
    ssize_t n = recv(c->conn.fd, buf, sizeof(buf), MSG_DONTWAIT);
    if (n == 0) {
        client_close(c, "closed by peer");
        return;
    }
    if (n < 0) {
        if (errno != EAGAIN && errno != EWOULDBLOCK)
            client_close(c, strerror(errno));
        return;
    }
    if (c->tm)
        return; /* a telemetry client has nothing to say: ignore */
    for (ssize_t i = 0; i < n;) {
        size_t room = sizeof(c->in) - c->inlen;
        size_t k = (size_t)(n - i) < room ? (size_t)(n - i) : room;
        memcpy(c->in + c->inlen, buf + i, k);
        c->inlen += k;
        i += (ssize_t)k;
        struct ttc_server *t = c->srv;
        int slot = -1;
        for (int j = 0; j < TTC_MAX_CLIENTS; j++)
            if (t->clients[j] == c)
                slot = j;
        tc_take(c);
        if (t->clients[slot] != c)
            return; /* disconnected */
    }
}

static void client_event(void *ctx, uint32_t events)
{
    struct ttc_client *c = ctx;
    if ((events & EPOLLOUT) && client_flush(c) != 0)
        return;
    /* Read before looking at hang-ups: a peer that sent its last line and closed is "closed by
     * peer", and the level-triggered loop brings us back for whatever is left. */
    if (events & EPOLLIN) {
        client_read(c);
        return;
    }
    if (events & (EPOLLERR | EPOLLHUP))
        client_close(c, "connection error");
}

static void accept_event(void *ctx, uint32_t events)
{
    (void)events;
    struct ttc_listener *l = ctx;
    struct ttc_server *t = l->srv;
    int slot = -1;
    for (int i = 0; i < TTC_MAX_CLIENTS && slot < 0; i++)
        if (t->clients[i] == NULL)
            slot = i;
    struct ttc_client *c = calloc(1, sizeof(*c));
    if (c == NULL || conn_accept(&c->conn, l->fd, t->loop, client_event, c) != 0) {
        free(c);
        return;
    }
    if (slot < 0) { /* full: nothing to say on a binary link, so just close */
        conn_close(&c->conn);
        free(c);
        return;
    }
    if (l->tm) {
        /* Bound what the kernel buffers for a telemetry client, so that a stalled one reaches
         * our own (counted) limit instead of hiding packets in socket memory. */
        int sndbuf = TTC_SNDBUF;
        setsockopt(c->conn.fd, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof(sndbuf));
    }
    c->srv = t;
    c->tm = l->tm;
    t->clients[slot] = c;
    log_client(c, EV_INFO, "connected");
}

static int listen_on(struct ttc_listener *l, struct ttc_server *t, const char *addr, bool tm,
                     char *err, unsigned errlen)
{
    uint16_t port;
    char why[200];
    l->srv = t;
    l->tm = tm;
    if (cfg_parse_addr(addr, l->host, sizeof(l->host), &port) != 0) {
        snprintf(err, errlen, "%s address '%s': expected HOST:PORT",
                 tm ? "telemetry" : "telecommand", addr);
        return -1;
    }
    l->fd = io_listen_tcp(l->host, port, &l->port, why, sizeof(why));
    if (l->fd < 0) {
        snprintf(err, errlen, "%s port: %s", tm ? "telemetry" : "telecommand", why);
        return -1;
    }
    l->h.fn = accept_event;
    l->h.ctx = l;
    io_add(t->loop, l->fd, EPOLLIN, &l->h);
    return 0;
}

int ttc_open(struct ttc_server *t, struct sim *sim, struct ioloop *loop, const char *tm_addr,
             const char *tc_addr, char *err, unsigned errlen)
{
    memset(t, 0, sizeof(*t));
    t->sim = sim;
    t->loop = loop;
    t->tm.fd = t->tc.fd = -1;
    sb_init(&t->batch);
    return listen_on(&t->tm, t, tm_addr, true, err, errlen) != 0 ||
                   listen_on(&t->tc, t, tc_addr, false, err, errlen) != 0
               ? -1
               : 0;
}

static void collect(void *ctx, const uint8_t *p, size_t n)
{
    sb_add(ctx, (const char *)p, n);
}

/* Appends a whole packet or nothing: a client that cannot keep up loses packets, never halves. */
static void deliver(struct ttc_server *t, const char *data, size_t len)
{
    for (int i = 0; i < TTC_MAX_CLIENTS; i++) {
        struct ttc_client *c = t->clients[i];
        if (c == NULL || !c->tm)
            continue;
        size_t off = 0;
        while (off + CCSDS_PRIMARY_LEN <= len) {
            const uint8_t *p = (const uint8_t *)data + off;
            size_t n = (size_t)((p[4] << 8) | p[5]) + CCSDS_PRIMARY_LEN + 1;
            if (c->conn.out.len + n > TTC_OUT_LIMIT)
                c->dropped++;
            else
                sb_add(&c->conn.out, data + off, n);
            off += n;
        }
        if (c->dropped > c->dropped_logged) {
            char msg[120];
            snprintf(msg, sizeof(msg), "not reading: %llu telemetry packets dropped so far",
                     (unsigned long long)c->dropped);
            log_client(c, EV_WARNING, msg);
            c->dropped_logged = c->dropped + 1000; /* log again after another thousand */
        }
        client_flush(c);
    }
}

void ttc_poll(struct ttc_server *t)
{
    struct sim *s = t->sim;
    /* Every lock taken makes the simulation thread stop between two ticks; busy sockets wake
     * this loop far more often than packets are made, so collect at most every TTC_POLL_NS. */
    int64_t now = rth_now_ns();
    if (now - t->last_poll_ns < TTC_POLL_NS)
        return;
    t->last_poll_ns = now;
    sb_clear(&t->batch);
    sim_lock(s);
    if (s->generation != t->generation) { /* init built a new instance: its packets start at 1 */
        t->generation = s->generation;
        t->last_seq = 0;
    }
    if (s->core->tms != NULL)
        t->last_seq = tms_read(s->core->tms, t->last_seq, &t->ring_lost, collect, &t->batch);
    sim_unlock(s);
    if (t->batch.len > 0)
        deliver(t, t->batch.p, t->batch.len);
}

void ttc_close(struct ttc_server *t)
{
    for (int i = 0; i < TTC_MAX_CLIENTS; i++)
        if (t->clients[i] != NULL)
            client_close(t->clients[i], "simulator stopping");
    struct ttc_listener *ls[2] = {&t->tm, &t->tc};
    for (int i = 0; i < 2; i++) {
        if (ls[i]->fd >= 0) {
            io_del(t->loop, ls[i]->fd);
            close(ls[i]->fd);
            ls[i]->fd = -1;
        }
    }
    sb_free(&t->batch);
}

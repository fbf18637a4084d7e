/* Control-port connections: line framing with a length limit, replies, events, watches. */
#include "ctl/ctl_server.h"

#include <errno.h>
#include <sodium.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "ctl/cl.h"
#include "ctl/ctl_exec.h"

static void client_event(void *ctx, uint32_t events);

static void client_close(struct ctl_client *c, const char *why)
{
    struct ctl_server *srv = c->srv;
    for (int i = 0; i < CTL_SLOTS; i++)
        if (srv->clients[i] == c)
            srv->clients[i] = NULL;
    if (why != NULL)
        evlog_add(&srv->sim->log, srv->sim->core->t_ns, EV_INFO, "ctl", c->conn.peer,
                  "control client disconnected: %s", why);
    conn_close(&c->conn);
    free(c);
}

/* Writes what the socket takes now. Returns -1 if c was closed. */
static int client_flush(struct ctl_client *c)
{
    if (conn_flush(&c->conn) == 0)
        return 0;
    client_close(c, "connection lost while sending");
    return -1;
}

/* Queues a reply; a client that is not reading loses its connection, never our time. */
static int client_send(struct ctl_client *c, const char *data, size_t n)
{
    if (c->conn.out.len + n > CTL_OUT_LIMIT) {
        char why[96];
        snprintf(why, sizeof(why), "not reading (%zu bytes unread, limit %u)", c->conn.out.len,
                 CTL_OUT_LIMIT);
        evlog_add(&c->srv->sim->log, c->srv->sim->core->t_ns, EV_WARNING, "ctl", c->conn.peer,
                  "control client dropped: %s", why);
        client_close(c, NULL);
        return -1;
    }
    sb_add(&c->conn.out, data, n);
    return client_flush(c);
}

static int client_async(struct ctl_client *c, const char *line)
{
    if (c->conn.out.len > CTL_ASYNC_LIMIT) {
        c->dropped++;
        return 0;
    }
    char buf[1200];
    int n = snprintf(buf, sizeof(buf), "* %s\n", line);
    return client_send(c, buf, (size_t)(n < (int)sizeof(buf) ? n : (int)sizeof(buf) - 1));
}

static int reply_error(struct ctl_client *c, const char *msg)
{
    char buf[700];
    int n = snprintf(buf, sizeof(buf), "error: %s\n", msg);
    return client_send(c, buf, (size_t)(n < (int)sizeof(buf) ? n : (int)sizeof(buf) - 1));
}

static int reply_ok(struct ctl_client *c, struct ctl_out *o)
{
    char head[32];
    int n = snprintf(head, sizeof(head), "ok %d\n", o->n);
    struct strbuf all;
    sb_init(&all);
    sb_add(&all, head, (size_t)n);
    if (o->sb.len > 0)
        sb_add(&all, o->sb.p, o->sb.len);
    int rc = all.oom ? reply_error(c, "out of memory formatting the reply")
                     : client_send(c, all.p, all.len);
    sb_free(&all);
    return rc;
}

/* What a watch list holds for ARG of CMD: the entry, with the spacecraft it addresses (a prefix,
 * or the connection's `sc`) in front of it. The caller found ARG in the pool, so it fits. */
static void watch_name(const struct cl_cmd *cmd, const char *arg, char *out, size_t len)
{
    if (cmd->sc[0] != '\0')
        snprintf(out, len, "%s:%.*s", cmd->sc, POOL_NAME_MAX - 1, arg);
    else
        snprintf(out, len, "%.*s", POOL_NAME_MAX - 1, arg);
}

static void watch_set(struct ctl_client *c, const struct cl_cmd *cmd, struct ctl_out *o)
{
    for (int i = 0; i < cmd->nargs; i++) {
        char name[sizeof(c->watch[0])];
        watch_name(cmd, cmd->args[i], name, sizeof(name));
        bool have = false;
        for (int k = 0; k < c->nwatch; k++)
            have |= strcmp(c->watch[k], name) == 0;
        if (!have && c->nwatch < CTL_MAX_WATCH)
            memcpy(c->watch[c->nwatch++], name, sizeof(name));
    }
    const struct cl_opt *every = cl_get_opt(cmd, "every");
    c->watch_period_ns = (int64_t)((every != NULL ? every->num : 1.0) * 1e9);
    c->watch_next_ns = rth_now_ns();
    for (int k = 0; k < c->nwatch; k++)
        ctl_out_line(o, "watching %s every %.3g s", c->watch[k], (double)c->watch_period_ns * 1e-9);
}

static void unwatch(struct ctl_client *c, const struct cl_cmd *cmd, struct ctl_out *o)
{
    if (cmd->nargs == 0) {
        c->nwatch = 0;
        ctl_out_line(o, "no watches");
        return;
    }
    for (int i = 0; i < cmd->nargs; i++)
        for (int k = 0; k < c->nwatch; k++) {
            char name[sizeof(c->watch[0])];
            watch_name(cmd, cmd->args[i], name, sizeof(name));
            if (strcmp(c->watch[k], name) == 0) {
                memmove(c->watch[k], c->watch[k + 1],
                        (size_t)(c->nwatch - k - 1) * sizeof(c->watch[0]));
                c->nwatch--;
                break;
            }
        }
    ctl_out_line(o, "%d watches left", c->nwatch);
}

static int count_authed(const struct ctl_server *srv)
{
    int n = 0;
    for (int i = 0; i < CTL_SLOTS; i++)
        n += srv->clients[i] != NULL && srv->clients[i]->authed;
    return n;
}

/* The first line: "auth KEY". Anything else, or a wrong key, ends the connection. */
static void handle_auth(struct ctl_client *c, const char *line)
{
    struct ctl_server *srv = c->srv;
    struct sim *s = srv->sim;
    const char *key = strncmp(line, "auth ", 5) == 0 ? line + 5 : NULL;
    char msg[1200];
    if (key == NULL || strlen(key) != CTL_KEY_HEX ||
        sodium_memcmp(key, srv->key, CTL_KEY_HEX) != 0) {
        snprintf(msg, sizeof(msg),
                 key == NULL ? "not authenticated: the first line must be 'auth KEY', with the "
                               "key from %s; connection closed"
                             : "auth: wrong key (the key is in %s); connection closed",
                 srv->key_path);
        evlog_add(&s->log, s->core->t_ns, EV_WARNING, "ctl", c->conn.peer,
                  "control client refused: %s", key == NULL ? "no key" : "wrong key");
        if (reply_error(c, msg) == 0)
            client_close(c, NULL);
        return;
    }
    if (count_authed(srv) >= CTL_MAX_CLIENTS) {
        snprintf(msg, sizeof(msg), "too many control clients (%d); connection closed",
                 CTL_MAX_CLIENTS);
        srv->rejected_clients++;
        evlog_add(&s->log, s->core->t_ns, EV_WARNING, "ctl", c->conn.peer,
                  "control client refused: %s", msg);
        if (reply_error(c, msg) == 0)
            client_close(c, NULL);
        return;
    }
    c->authed = true;
    struct ctl_out o;
    ctl_out_init(&o);
    reply_ok(c, &o);
    ctl_out_free(&o);
}

static void handle_line(struct ctl_client *c, const char *line)
{
    if (!c->authed) {
        handle_auth(c, line);
        return;
    }
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    if (cmd == NULL) {
        reply_error(c, "out of memory");
        return;
    }
    char err[600];
    struct ctl_out o;
    ctl_out_init(&o);
    int rc = cl_parse(line, cmd, err, sizeof(err));
    if (rc == 1) { /* blank or comment: still one reply per line, so clients stay in step */
        reply_ok(c, &o);
        free(cmd);
        return;
    }
    struct sim *s = c->srv->sim;
    if (rc == 0 && cmd->sc[0] == '\0' && (cmd->verb != CL_SC || cmd->nargs == 0))
        memcpy(cmd->sc, c->sc, sizeof(cmd->sc));
    if (rc == 0) {
        switch (cmd->verb) {
        case CL_SC:
            rc = ctl_run(s, cmd, c->conn.peer, &o, err, sizeof(err));
            if (rc == 0 && cmd->nargs > 0)
                snprintf(c->sc, sizeof(c->sc), "%.31s", cmd->args[0]);
            break;
        case CL_INIT:
            rc = ctl_init(c->srv->sim, cmd, c->conn.peer, &o, err, sizeof(err));
            break;
        case CL_SHUTDOWN:
            c->srv->shutdown = true;
            ctl_out_line(&o, "shutting down");
            evlog_add(&s->log, s->core->t_ns, EV_INFO, "kernel", c->conn.peer,
                      "shutdown requested");
            break;
        case CL_WATCH:
        case CL_UNWATCH: {
            sim_lock(s);
            int k = cmd->sc[0] != '\0' ? sim_fleet_find(s, cmd->sc) : 0;
            if (k < 0 && cmd->verb == CL_WATCH) {
                snprintf(err, sizeof(err), "watch: no spacecraft '%s' in the fleet (see 'sc')",
                         cmd->sc);
                rc = -1;
            }
            for (int i = 0; i < cmd->nargs && rc == 0; i++)
                if (cmd->verb == CL_WATCH && pool_find(&sim_sc(s, k)->pool, cmd->args[i]) < 0) {
                    snprintf(err, sizeof(err), "watch: no pool entry '%s' (see 'list')",
                             cmd->args[i]);
                    rc = -1;
                }
            sim_unlock(s);
            if (rc == 0 && cmd->verb == CL_WATCH)
                watch_set(c, cmd, &o);
            else if (rc == 0)
                unwatch(c, cmd, &o);
            break;
        }
        default:
            rc = ctl_run(s, cmd, c->conn.peer, &o, err, sizeof(err));
        }
    }
    if (rc == 0)
        reply_ok(c, &o);
    else
        reply_error(c, err);
    ctl_out_free(&o);
    free(cmd);
}

/* Splits what arrived into lines. Over-long lines are answered once and skipped. */
static void client_read(struct ctl_client *c)
{
    char buf[65536];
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
    struct ctl_server *srv = c->srv;
    for (ssize_t i = 0; i < n; i++) {
        char ch = buf[i];
        if (ch == '\n') {
            c->line_ns = 0; /* before handling: the reply may close (and free) this client */
            if (c->discarding) {
                c->discarding = false;
            } else if (c->nul) {
                /* A NUL would cut the line short: the whole line is refused, not half run. */
                c->nul = false;
                c->inlen = 0;
                if (reply_error(c, "the line holds a NUL byte; ignored") != 0)
                    return;
            } else {
                if (c->inlen > 0 && c->in[c->inlen - 1] == '\r')
                    c->inlen--;
                c->in[c->inlen] = '\0';
                c->inlen = 0;
                handle_line(c, c->in);
            }
            /* The reply may have closed this client. */
            bool alive = false;
            for (int k = 0; k < CTL_SLOTS; k++)
                alive |= srv->clients[k] == c;
            if (!alive)
                return;
            continue;
        }
        if (c->line_ns == 0)
            c->line_ns = rth_now_ns();
        if (c->discarding)
            continue;
        if (ch == '\0') {
            c->nul = true;
            continue;
        }
        if (c->inlen >= CL_LINE_MAX) {
            c->discarding = true;
            c->inlen = 0;
            char msg[96];
            snprintf(msg, sizeof(msg), "line too long (more than %d bytes); ignored", CL_LINE_MAX);
            if (reply_error(c, msg) != 0)
                return;
            continue;
        }
        c->in[c->inlen++] = ch;
    }
}

static void client_event(void *ctx, uint32_t events)
{
    struct ctl_client *c = ctx;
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
    struct ctl_server *srv = ctx;
    struct ctl_client *c = calloc(1, sizeof(*c));
    if (c == NULL || conn_accept(&c->conn, srv->lfd, srv->loop, client_event, c) != 0) {
        free(c);
        return;
    }
    /* Not yet authenticated: a place among the pending. When they are too many, the oldest is
     * told to go at the next poll (closing it here could free a client whose event is still in
     * the loop's current batch). */
    int slot = -1, pending = 0, oldest = -1;
    for (int i = 0; i < CTL_SLOTS; i++) {
        struct ctl_client *o = srv->clients[i];
        if (o == NULL && slot < 0)
            slot = i;
        if (o != NULL && !o->authed && !o->evicted) {
            pending++;
            if (oldest < 0 || o->accepted_ns < srv->clients[oldest]->accepted_ns)
                oldest = i;
        }
    }
    if (pending >= CTL_MAX_PENDING) {
        srv->clients[oldest]->evicted = true;
        srv->rejected_clients++;
    }
    if (slot < 0) {
        static const char full[] = "* bye too many connections waiting to authenticate\n";
        send(c->conn.fd, full, sizeof(full) - 1, MSG_NOSIGNAL | MSG_DONTWAIT);
        conn_close(&c->conn);
        free(c);
        srv->rejected_clients++;
        return;
    }
    c->srv = srv;
    c->accepted_ns = rth_now_ns();
    c->ev_seq = evlog_last_seq(&srv->sim->log);
    srv->clients[slot] = c;
    sim_lock(srv->sim);
    char hello[1400];
    snprintf(hello, sizeof(hello), "hello artss %s spacecraft %s scenario %s state %s auth %s",
             ARTSS_VERSION, srv->sim->core->cfg.sc->name, srv->sim->core->cfg.scen->name,
             sim_state_name(srv->sim->state), srv->key_path);
    sim_unlock(srv->sim);
    client_async(c, hello);
}

int ctl_server_open(struct ctl_server *srv, struct sim *sim, struct ioloop *loop, const char *host,
                    uint16_t port, const char *key_path, char *err, unsigned errlen)
{
    memset(srv, 0, sizeof(*srv));
    srv->sim = sim;
    srv->loop = loop;
    snprintf(srv->host, sizeof(srv->host), "%s", host);
    char why[200];
    srv->lfd = io_listen_tcp(host, port, &srv->port, why, sizeof(why));
    if (srv->lfd < 0) {
        snprintf(err, errlen, "control port: %s", why);
        return -1;
    }
    if (key_path != NULL)
        snprintf(srv->key_path, sizeof(srv->key_path), "%s", key_path);
    else if (ctl_key_default_path(srv->port, srv->key_path, sizeof(srv->key_path), why,
                                  sizeof(why)) != 0) {
        snprintf(err, errlen, "control port: %s", why);
        close(srv->lfd);
        return -1;
    }
    if (ctl_key_create(srv->key_path, srv->key, why, sizeof(why)) != 0) {
        snprintf(err, errlen, "control port: %s", why);
        close(srv->lfd);
        return -1;
    }
    srv->lh.fn = accept_event;
    srv->lh.ctx = srv;
    io_add(loop, srv->lfd, EPOLLIN, &srv->lh);
    return 0;
}

static void forward_events(struct ctl_server *srv)
{
    struct ev_entry evs[64];
    for (int i = 0; i < CTL_SLOTS; i++) {
        struct ctl_client *c = srv->clients[i];
        if (c == NULL || !c->authed)
            continue;
        int n;
        while (c != NULL && (n = evlog_since(&srv->sim->log, c->ev_seq, evs, 64)) > 0) {
            c->ev_seq = evs[n - 1].seq;
            for (int k = 0; k < n && srv->clients[i] == c; k++) {
                if (evs[k].sev < EV_INFO)
                    continue;
                char line[EVLOG_TEXT_MAX + 140], text[EVLOG_TEXT_MAX + 128];
                ev_format(&evs[k], srv->sim->log.epoch, text, sizeof(text));
                snprintf(line, sizeof(line), "event %s", text);
                client_async(c, line);
            }
            c = srv->clients[i];
        }
    }
}

static void send_watches(struct ctl_server *srv)
{
    int64_t now = rth_now_ns();
    for (int i = 0; i < CTL_SLOTS; i++) {
        struct ctl_client *c = srv->clients[i];
        if (c == NULL || c->nwatch == 0 || now < c->watch_next_ns)
            continue;
        c->watch_next_ns += c->watch_period_ns;
        if (c->watch_next_ns < now)
            c->watch_next_ns = now + c->watch_period_ns;
        char line[4096];
        struct sim *s = srv->sim;
        sim_lock(s);
        int off = snprintf(line, sizeof(line), "watch ");
        simtime_format_utc(&s->core->epoch, s->core->t_ns, line + off, sizeof(line) - (size_t)off);
        for (int k = 0; k < c->nwatch; k++) {
            size_t used = strlen(line);
            /* NAME:ENTRY reads spacecraft NAME of the fleet; a plain ENTRY the first. */
            char sc[CL_SC_MAX] = "";
            const char *entry = c->watch[k], *colon = strchr(entry, ':');
            if (colon != NULL) {
                snprintf(sc, sizeof(sc), "%.*s", (int)(colon - entry), entry);
                entry = colon + 1;
            }
            int f = sc[0] != '\0' ? sim_fleet_find(s, sc) : 0;
            const struct pool *pool = f >= 0 ? &sim_sc(s, f)->pool : NULL;
            pool_id id = pool != NULL ? pool_find(pool, entry) : -1;
            if (id < 0) /* gone after an init with another spacecraft or fleet */
                snprintf(line + used, sizeof(line) - used, " %s=?", c->watch[k]);
            else
                snprintf(line + used, sizeof(line) - used, " %s=%.10g %s", c->watch[k],
                         pool_reported(pool, id), pool->e[id].unit[0] ? pool->e[id].unit : "-");
        }
        sim_unlock(s);
        client_async(c, line);
    }
}

/* A connection that has not authenticated in time, or left a line unfinished, is closed: nobody
 * can hold a place with a half-sent line. */
static void enforce_deadlines(struct ctl_server *srv)
{
    int64_t now = rth_now_ns();
    for (int i = 0; i < CTL_SLOTS; i++) {
        struct ctl_client *c = srv->clients[i];
        if (c == NULL)
            continue;
        const char *why = NULL;
        if (c->evicted)
            why = "did not authenticate before newer connections arrived";
        else if (!c->authed && now - c->accepted_ns > CTL_AUTH_NS)
            why = "did not authenticate within 5 s";
        else if (c->line_ns != 0 && now - c->line_ns > CTL_LINE_NS)
            why = "left a line unfinished for 10 s";
        if (why == NULL)
            continue;
        char bye[80];
        snprintf(bye, sizeof(bye), "bye %s", why);
        evlog_add(&srv->sim->log, srv->sim->core->t_ns, EV_WARNING, "ctl", c->conn.peer,
                  "control client dropped: %s", why);
        if (client_async(c, bye) == 0 && srv->clients[i] == c)
            client_close(c, NULL);
    }
}

void ctl_server_poll(struct ctl_server *srv)
{
    enforce_deadlines(srv);
    forward_events(srv);
    send_watches(srv);
}

void ctl_server_close(struct ctl_server *srv, const char *reason)
{
    char bye[200];
    snprintf(bye, sizeof(bye), "bye %s", reason);
    for (int i = 0; i < CTL_SLOTS; i++) {
        struct ctl_client *c = srv->clients[i];
        if (c == NULL)
            continue;
        if (client_async(c, bye) == 0 && srv->clients[i] == c)
            client_close(c, NULL);
    }
    if (srv->key_path[0] != '\0')
        unlink(srv->key_path); /* the key dies with the instance */
    if (srv->lfd >= 0) {
        io_del(srv->loop, srv->lfd);
        close(srv->lfd);
    }
    srv->lfd = -1;
}

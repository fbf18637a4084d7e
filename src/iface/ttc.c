/* TTC link transports: telemetry fan-out with per-client loss, telecommand intake over TCP and
 * UDP with packet synchronisation or CLTU reception, and flow control instead of loss. */
#include "iface/ttc.h"

#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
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
    evlog_add(&s->log, sim_sc(s, c->srv->sc)->t_ns, sev, "ttc", c->conn.peer, "%s client: %s",
              c->tm ? "telemetry" : "telecommand", what);
}

static struct ttc_client **table(struct ttc_server *t, bool tm, int *n)
{
    *n = tm ? TTC_MAX_TM_CLIENTS : TTC_MAX_TC_CLIENTS;
    return tm ? t->tm_clients : t->tc_clients;
}

/* Spacecraft J of those the link serves. */
static struct sim_core *member(const struct ttc_server *t, int j)
{
    return sim_sc(t->sim, t->scs[j]);
}

/* Room in the command queues: the least of the spacecraft served, so that a stream whose next
 * telecommand is for any of them is never refused for want of room (lock held). */
static int port_room(const struct ttc_server *t)
{
    int room = TMS_QUEUE;
    for (int j = 0; j < t->nsc; j++) {
        const struct tms *tms = member(t, j)->tms;
        /* A halted spacecraft executes nothing: its queue must not hold up the others. */
        int r =
            tms != NULL && (t->nsc == 1 || !member(t, j)->halted) ? tms_queue_room(tms) : TMS_QUEUE;
        room = r < room ? r : room;
    }
    return room;
}

/* The spacecraft a telecommand packet of APID (packet profile) or a TC frame of spacecraft id
 * SCID (ccsds) is for, or -1. */
static int by_id(const struct ttc_server *t, bool framed, unsigned id)
{
    for (int j = 0; j < t->nsc; j++) {
        const struct tms *tms = member(t, j)->tms;
        if (tms != NULL && (framed ? tms->link.prof.scid : tms->tcdb->apid) == id)
            return j;
    }
    return -1;
}

static void refuse_unknown(struct ttc_server *t, const char *peer, bool framed, unsigned id)
{
    struct sim *s = t->sim;
    t->unknown++;
    evlog_add(&s->log, sim_sc(s, t->sc)->t_ns, EV_WARNING, "ttc", peer,
              "telecommand %s for %s %u (0x%03X): no spacecraft on this port has it; refused",
              framed ? "CLTU" : "packet", framed ? "spacecraft id" : "APID", id, id);
}

/* The spacecraft a CLTU's information is for: the spacecraft id of its first TC frame on a shared
 * port (a CLTU too short to hold one goes to the first, which rejects it), or NULL. */
static struct sim_core *cltu_target(struct ttc_server *t, const uint8_t *info, size_t n,
                                    const char *peer)
{
    if (t->nsc == 1 || n < 2)
        return member(t, 0);
    unsigned scid = ccsds_get16(info) & 0x3FFu;
    int j = by_id(t, true, scid);
    if (j < 0) {
        refuse_unknown(t, peer, true, scid);
        return NULL;
    }
    return member(t, j);
}

/* Input that arrived but never made a whole packet or CLTU. */
static size_t partial_octets(const struct ttc_client *c)
{
    return c->inlen + (c->rx.in_cltu ? c->rx.ninfo + c->rx.nblk + 2u : 0u);
}

static void client_close(struct ttc_client *c, const char *why)
{
    struct ttc_server *t = c->srv;
    int n;
    struct ttc_client **tab = table(t, c->tm, &n);
    for (int i = 0; i < n; i++)
        if (tab[i] == c)
            tab[i] = NULL;
    if (why != NULL) {
        char msg[240], part[80] = "";
        if (!c->tm && partial_octets(c) > 0)
            snprintf(part, sizeof(part), ", %zu octets of an incomplete %s discarded",
                     partial_octets(c), t->framed ? "CLTU" : "packet");
        if (c->tm)
            snprintf(msg, sizeof(msg), "disconnected: %s (%llu units dropped)", why,
                     (unsigned long long)c->dropped);
        else
            snprintf(msg, sizeof(msg), "disconnected: %s (%llu %s received%s)", why,
                     (unsigned long long)(t->framed ? c->cltus : c->packets),
                     t->framed ? "CLTUs" : "packets", part);
        log_client(c, part[0] ? EV_WARNING : EV_INFO, msg);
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

/* Stops (or resumes) reading a telecommand client: the kernel's buffers and then TCP's window
 * hold the rest, so nothing is refused for want of queue room. */
static void hold(struct ttc_client *c, bool on)
{
    c->held = on;
    io_mod(c->conn.loop, c->conn.fd, (on ? 0u : EPOLLIN) | (c->conn.writing ? EPOLLOUT : 0u),
           &c->conn.h);
}

/* A well-framed telecommand packet (a telecommand's length and a correct CRC). */
static bool whole_tc(const uint8_t *b, size_t len)
{
    struct ccsds_hdr h;
    ccsds_hdr_get(b, &h);
    size_t total = ccsds_total_len(&h);
    return total == len && total == (h.sec_hdr ? TC_PKT_LEN : TC_PKT_LEN_NOSEC) &&
           ccsds_crc16(b, total - 2, 0xFFFF) == ccsds_get16(b + total - 2);
}

/* Packet profile: synchronise on packets and submit each to the spacecraft of its APID. Lock
 * held. */
static size_t take_packets(struct ttc_client *c, bool running)
{
    struct ttc_server *t = c->srv;
    struct sim *s = t->sim;
    struct sim_core *first = member(t, 0);
    size_t off = 0, len = 0;
    uint64_t skipped0 = c->ps.skipped;
    while (!c->held) {
        if (port_room(t) == 0) {
            hold(c, true);
            break;
        }
        bool hunting = c->ps.hunting;
        uint64_t hunted = c->ps.hunt_skipped;
        enum lk_ps_ev ev = lk_pktsync_next(&c->ps, c->in + off, c->inlen - off, &len);
        if (ev == LK_PS_NEED)
            break;
        if (ev == LK_PS_SKIP) {
            off += len;
            continue;
        }
        if (hunting)
            evlog_add(&s->log, first->t_ns, EV_INFO, "ttc", c->conn.peer,
                      "telecommand stream back in step after %llu skipped octets",
                      (unsigned long long)hunted);
        struct tc_cmd cmd;
        c->packets++;
        struct sim_core *core = first;
        enum tc_reject r = TC_REJ_LENGTH;
        if (t->nsc > 1) {
            struct ccsds_hdr h;
            ccsds_hdr_get(c->in + off, &h);
            int j = by_id(t, false, h.apid);
            core = j >= 0 ? member(t, j) : NULL;
            if (core == NULL && whole_tc(c->in + off, len)) {
                refuse_unknown(t, c->conn.peer, false, h.apid);
                off += len;
                continue;
            }
        }
        if (core != NULL)
            r = tms_submit(core->tms, core, running, c->in + off, len, c->conn.peer, &s->log, &cmd);
        if (r == TC_REJ_SHORT || r == TC_REJ_LENGTH || r == TC_REJ_LONG || r == TC_REJ_CRC) {
            /* The framing was wrong: the next packet may start anywhere inside this one. */
            lk_pktsync_lost(&c->ps);
            evlog_add(&s->log, first->t_ns, EV_WARNING, "ttc", c->conn.peer,
                      "telecommand stream out of step (%s): looking for the next valid packet",
                      tc_reject_name(r));
            off += 1;
        } else {
            off += len;
        }
    }
    if (c->ps.skipped > skipped0) /* before any spacecraft id: the port's first counts them */
        tms_link_skipped(first->tms, first, c->ps.skipped - skipped0);
    return off;
}

/* ccsds profile: receive CLTUs and submit their frames to the spacecraft they are for. Lock
 * held. */
static size_t take_cltus(struct ttc_client *c, bool running)
{
    struct ttc_server *t = c->srv;
    struct sim *s = t->sim;
    struct sim_core *first = member(t, 0);
    size_t off = 0;
    uint64_t skipped0 = c->rx.skipped;
    while (off < c->inlen && !c->held) {
        if (port_room(t) == 0) {
            hold(c, true);
            break;
        }
        enum lk_cltu_ev ev;
        off += lk_cltu_rx_feed(&c->rx, &t->prof, c->in + off, c->inlen - off, &ev);
        if (ev == LK_CLTU_DONE) {
            c->cltus++;
            struct sim_core *core = cltu_target(t, c->rx.info, c->rx.ninfo, c->conn.peer);
            if (core != NULL)
                tms_submit_cltu(core->tms, core, running, c->rx.info, c->rx.ninfo, c->conn.peer,
                                &s->log);
        } else if (ev != LK_CLTU_MORE) {
            c->cltus++; /* no frame, so no spacecraft id: the port's first counts it */
            tms_link_cltu_lost(first->tms, first, (int)ev, c->conn.peer, &s->log);
        }
    }
    if (c->rx.skipped > skipped0)
        tms_link_skipped(first->tms, first, c->rx.skipped - skipped0);
    return off;
}

static void tc_take(struct ttc_client *c)
{
    struct sim *s = c->srv->sim;
    sim_lock(s);
    struct tms *tms = member(c->srv, 0)->tms;
    size_t off = c->inlen;
    if (tms != NULL)
        off = c->srv->framed ? take_cltus(c, s->state == SIM_RUNNING)
                             : take_packets(c, s->state == SIM_RUNNING);
    sim_unlock(s);
    memmove(c->in, c->in + off, c->inlen - off);
    c->inlen -= off;
}

static void client_read(struct ttc_client *c)
{
    uint8_t buf[TTC_IN_MAX];
    size_t want = c->tm ? sizeof(buf) : sizeof(c->in) - c->inlen;
    if (want == 0)
        return;
    ssize_t n = recv(c->conn.fd, c->tm ? buf : c->in + c->inlen, want, MSG_DONTWAIT);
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
    c->inlen += (size_t)n;
    tc_take(c);
}

static void client_event(void *ctx, uint32_t events)
{
    struct ttc_client *c = ctx;
    if ((events & EPOLLOUT) && client_flush(c) != 0)
        return;
    /* Read before looking at hang-ups: a peer that sent its last packet and closed is "closed by
     * peer", and the level-triggered loop brings us back for whatever is left. */
    if ((events & EPOLLIN) && !c->held) {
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
    int n, slot = -1;
    struct ttc_client **tab = table(t, l->tm, &n);
    for (int i = 0; i < l->max_clients && slot < 0; i++)
        if (tab[i] == NULL)
            slot = i;
    struct ttc_client *c = calloc(1, sizeof(*c));
    if (c == NULL || conn_accept(&c->conn, l->fd, t->loop, client_event, c) != 0) {
        free(c);
        return;
    }
    c->srv = t;
    c->tm = l->tm;
    if (slot < 0) {
        /* A binary link has no error reply, so the refusal is one line of text the client can
         * show, and the log names who was turned away. */
        char msg[160];
        snprintf(msg, sizeof(msg),
                 "ARTSS: %s port full (%d clients connected): connection refused\n",
                 l->tm ? "telemetry" : "telecommand", l->max_clients);
        ssize_t w = send(c->conn.fd, msg, strlen(msg), MSG_NOSIGNAL | MSG_DONTWAIT);
        (void)w;
        snprintf(msg, sizeof(msg), "refused: the port has its %d clients", l->max_clients);
        log_client(c, EV_WARNING, msg);
        conn_close(&c->conn);
        free(c);
        return;
    }
    if (l->tm) {
        /* Bound what the kernel buffers for a telemetry client, so that a stalled one reaches
         * our own (counted) limit instead of hiding units in socket memory. */
        int sndbuf = TTC_SNDBUF;
        setsockopt(c->conn.fd, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof(sndbuf));
    } else {
        struct sim *s = t->sim;
        sim_lock(s);
        lk_pktsync_init(&c->ps, member(t, 0)->tms != NULL ? member(t, 0)->tms->tcdb->apid : 0);
        for (int j = 1; j < t->nsc; j++)
            if (member(t, j)->tms != NULL)
                lk_pktsync_add(&c->ps, member(t, j)->tms->tcdb->apid);
        sim_unlock(s);
        lk_cltu_rx_init(&c->rx);
    }
    tab[slot] = c;
    log_client(c, EV_INFO, "connected");
}

/* A telecommand datagram: one packet, or one CLTU. */
static void udp_tc_event(void *ctx, uint32_t events)
{
    (void)events;
    struct ttc_listener *l = ctx;
    struct ttc_server *t = l->srv;
    struct sim *s = t->sim;
    uint8_t buf[LK_CLTU_MAX + 64];
    struct sockaddr_in sa;
    socklen_t salen = sizeof(sa);
    ssize_t n = recvfrom(l->fd, buf, sizeof(buf), MSG_DONTWAIT, (struct sockaddr *)&sa, &salen);
    if (n <= 0)
        return;
    char peer[48], ip[INET_ADDRSTRLEN] = "?";
    inet_ntop(AF_INET, &sa.sin_addr, ip, sizeof(ip));
    snprintf(peer, sizeof(peer), "udp %s:%u", ip, ntohs(sa.sin_port));
    sim_lock(s);
    struct sim_core *first = member(t, 0);
    struct tms *tms = first->tms;
    bool running = s->state == SIM_RUNNING;
    if (tms != NULL && !t->framed) {
        struct tc_cmd cmd;
        struct sim_core *core = first;
        if (t->nsc > 1 && n >= CCSDS_PRIMARY_LEN) {
            struct ccsds_hdr h;
            ccsds_hdr_get(buf, &h);
            int j = by_id(t, false, h.apid);
            core = j >= 0 ? member(t, j) : NULL;
            if (core == NULL)
                refuse_unknown(t, peer, false, h.apid);
        }
        if (core != NULL)
            tms_submit(core->tms, core, running, buf, (size_t)n, peer, &s->log, &cmd);
    } else if (tms != NULL) {
        struct lk_cltu_rx *rx = &t->udp_rx;
        lk_cltu_rx_init(rx);
        enum lk_cltu_ev ev;
        size_t k = lk_cltu_rx_feed(rx, &t->prof, buf, (size_t)n, &ev);
        struct sim_core *core = NULL;
        if (ev == LK_CLTU_DONE && (core = cltu_target(t, rx->info, rx->ninfo, peer)) != NULL)
            tms_submit_cltu(core->tms, core, running, rx->info, rx->ninfo, peer, &s->log);
        else if (ev != LK_CLTU_DONE) /* a datagram is one CLTU: one that does not end is lost */
            tms_link_cltu_lost(tms, first, ev == LK_CLTU_MORE ? LK_CLTU_BCH : (int)ev, peer,
                               &s->log);
        if (rx->skipped + ((size_t)n - k) > 0)
            tms_link_skipped(tms, first, rx->skipped + ((size_t)n - k));
    }
    sim_unlock(s);
}

static int open_udp(struct ttc_listener *l, char *why, size_t whylen)
{
    struct sockaddr_in sa;
    memset(&sa, 0, sizeof(sa));
    sa.sin_family = AF_INET;
    sa.sin_port = htons(l->port);
    const char *h = strcmp(l->host, "localhost") == 0 ? "127.0.0.1" : l->host;
    if (inet_pton(AF_INET, h, &sa.sin_addr) != 1) {
        snprintf(why, whylen, "'%s' is not an IPv4 address", l->host);
        return -1;
    }
    l->fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    /* Telemetry is sent to the address; telecommands are received on it. */
    if (l->fd < 0 || (l->tm ? connect(l->fd, (struct sockaddr *)&sa, sizeof(sa))
                            : bind(l->fd, (struct sockaddr *)&sa, sizeof(sa))) != 0) {
        snprintf(why, whylen, "udp %s:%u: %s", l->host, l->port, strerror(errno));
        if (l->fd >= 0)
            close(l->fd);
        l->fd = -1;
        return -1;
    }
    socklen_t len = sizeof(sa);
    if (!l->tm && getsockname(l->fd, (struct sockaddr *)&sa, &len) == 0)
        l->port = ntohs(sa.sin_port);
    return 0;
}

static int listen_on(struct ttc_listener *l, struct ttc_server *t, const char *addr, bool tm,
                     char *err, unsigned errlen)
{
    char why[200];
    const char *what = tm ? "telemetry" : "telecommand";
    l->srv = t;
    l->tm = tm;
    l->max_clients = tm ? TTC_MAX_TM_CLIENTS : TTC_MAX_TC_CLIENTS;
    if (cfg_parse_link_addr(addr, &l->udp, l->host, sizeof(l->host), &l->port) != 0) {
        snprintf(err, errlen, "%s address '%s': expected [tcp:|udp:]HOST:PORT", what, addr);
        return -1;
    }
    if (l->udp) {
        if (tm && l->port == 0) {
            snprintf(err, errlen, "%s address '%s': UDP telemetry needs the ground's port", what,
                     addr);
            return -1;
        }
        if (open_udp(l, why, sizeof(why)) != 0) {
            snprintf(err, errlen, "%s port: %s", what, why);
            return -1;
        }
        if (tm)
            return 0; /* nothing to wait for */
        l->h.fn = udp_tc_event;
    } else {
        l->fd = io_listen_tcp(l->host, l->port, &l->port, why, sizeof(why));
        if (l->fd < 0) {
            snprintf(err, errlen, "%s port: %s", what, why);
            return -1;
        }
        l->h.fn = accept_event;
    }
    l->h.ctx = l;
    io_add(t->loop, l->fd, EPOLLIN, &l->h);
    return 0;
}

int ttc_open(struct ttc_server *t, struct sim *sim, struct ioloop *loop, const char *tm_addr,
             const char *tc_addr, char *err, unsigned errlen)
{
    return ttc_open_sc(t, sim, 0, loop, tm_addr, tc_addr, err, errlen);
}

int ttc_open_sc(struct ttc_server *t, struct sim *sim, int sc, struct ioloop *loop,
                const char *tm_addr, const char *tc_addr, char *err, unsigned errlen)
{
    return ttc_open_shared(t, sim, &sc, 1, loop, tm_addr, tc_addr, err, errlen);
}

int ttc_open_shared(struct ttc_server *t, struct sim *sim, const int *scs, int n,
                    struct ioloop *loop, const char *tm_addr, const char *tc_addr, char *err,
                    unsigned errlen)
{
    memset(t, 0, sizeof(*t));
    t->sim = sim;
    t->sc = scs[0];
    t->loop = loop;
    t->tm.fd = t->tc.fd = -1;
    sb_init(&t->batch);
    t->scs = malloc((size_t)n * sizeof(*t->scs));
    t->last_seq = calloc((size_t)n, sizeof(*t->last_seq));
    if (t->scs == NULL || t->last_seq == NULL) {
        snprintf(err, errlen, "out of memory for a link of %d spacecraft", n);
        return -1;
    }
    memcpy(t->scs, scs, (size_t)n * sizeof(*t->scs));
    t->nsc = n;
    sim_lock(sim);
    lk_profile_default(&t->prof);
    if (sim_sc(sim, t->sc)->tms != NULL)
        t->prof = sim_sc(sim, t->sc)->tms->link.prof;
    sim_unlock(sim);
    t->framed = t->prof.kind == LK_PROFILE_CCSDS;
    return listen_on(&t->tm, t, tm_addr, true, err, errlen) != 0 ||
                   listen_on(&t->tc, t, tc_addr, false, err, errlen) != 0
               ? -1
               : 0;
}

static void collect(void *ctx, const uint8_t *p, size_t n)
{
    uint8_t len[2];
    ccsds_put16(len, (uint16_t)n);
    sb_add(ctx, (const char *)len, 2);
    sb_add(ctx, (const char *)p, n);
}

/* Every unit to every client: a whole unit or nothing, so a client that cannot keep up loses
 * units, never halves. On TCP a frame goes behind its sync marker, randomised once for all. */
static void deliver(struct ttc_server *t, const uint8_t *data, size_t len)
{
    uint8_t wrapped[LK_CADU_MAX];
    for (size_t off = 0; off + 2 <= len;) {
        size_t n = ccsds_get16(data + off);
        const uint8_t *u = data + off + 2;
        off += 2 + n;
        if (t->tm.udp) { /* one unit per datagram, without the marker: the datagram delimits it */
            if (send(t->tm.fd, u, n, MSG_DONTWAIT) < 0)
                t->udp_errors++;
            continue;
        }
        if (t->framed) {
            n = lk_link_wrap(&t->prof, u, n, wrapped);
            u = wrapped;
        }
        for (int i = 0; i < TTC_MAX_TM_CLIENTS; i++) {
            struct ttc_client *c = t->tm_clients[i];
            if (c == NULL)
                continue;
            if (c->conn.out.len + n > TTC_OUT_LIMIT)
                c->dropped++;
            else
                sb_add(&c->conn.out, (const char *)u, n);
        }
    }
    for (int i = 0; i < TTC_MAX_TM_CLIENTS; i++) {
        struct ttc_client *c = t->tm_clients[i];
        if (c == NULL)
            continue;
        if (c->dropped > c->dropped_logged) {
            char msg[120];
            snprintf(msg, sizeof(msg), "not reading: %llu telemetry %s dropped so far",
                     (unsigned long long)c->dropped, t->framed ? "frames" : "packets");
            log_client(c, EV_WARNING, msg);
            c->dropped_logged = c->dropped + 1000; /* log again after another thousand */
        }
        client_flush(c);
    }
}

/* Held telecommand clients whose queue has room again take their input. */
static void resume_held(struct ttc_server *t)
{
    for (int i = 0; i < TTC_MAX_TC_CLIENTS; i++) {
        struct ttc_client *c = t->tc_clients[i];
        if (c == NULL || !c->held)
            continue;
        struct sim *s = t->sim;
        sim_lock(s);
        bool room = port_room(t) > 0;
        sim_unlock(s);
        if (room) {
            hold(c, false);
            tc_take(c);
        }
    }
}

void ttc_poll(struct ttc_server *t)
{
    struct sim *s = t->sim;
    /* Every lock taken makes the simulation thread stop between two ticks; busy sockets wake
     * this loop far more often than units are made, so collect at most every TTC_POLL_NS. */
    int64_t now = rth_now_ns();
    if (now - t->last_poll_ns < TTC_POLL_NS)
        return;
    t->last_poll_ns = now;
    resume_held(t);
    sb_clear(&t->batch);
    sim_lock(s);
    if (s->generation != t->generation) { /* init built a new instance: its units start at 1 */
        t->generation = s->generation;
        memset(t->last_seq, 0, (size_t)t->nsc * sizeof(*t->last_seq));
    }
    /* A shared port: each spacecraft's new units in turn, whole, each with its own id. */
    for (int j = 0; j < t->nsc; j++) {
        const struct tms *tms = member(t, j)->tms;
        uint64_t *seq = &t->last_seq[j];
        if (tms != NULL)
            *seq = t->framed ? tms_read_frames(tms, *seq, &t->ring_lost, collect, &t->batch)
                             : tms_read(tms, *seq, &t->ring_lost, collect, &t->batch);
    }
    sim_unlock(s);
    if (t->batch.len > 0)
        deliver(t, (const uint8_t *)t->batch.p, t->batch.len);
}

void ttc_close(struct ttc_server *t)
{
    for (int i = 0; i < TTC_MAX_TM_CLIENTS; i++)
        if (t->tm_clients[i] != NULL)
            client_close(t->tm_clients[i], "simulator stopping");
    for (int i = 0; i < TTC_MAX_TC_CLIENTS; i++)
        if (t->tc_clients[i] != NULL)
            client_close(t->tc_clients[i], "simulator stopping");
    struct ttc_listener *ls[2] = {&t->tm, &t->tc};
    for (int i = 0; i < 2; i++) {
        if (ls[i]->fd >= 0) {
            io_del(t->loop, ls[i]->fd);
            close(ls[i]->fd);
            ls[i]->fd = -1;
        }
    }
    sb_free(&t->batch);
    free(t->scs);
    free(t->last_seq);
    t->scs = NULL;
    t->last_seq = NULL;
}

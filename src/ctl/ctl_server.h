/* The control port: a TCP line protocol (default 127.0.0.1:5100) speaking the control language.
 * Each command line gets one reply: "ok N" and N data lines, or "error: message". Lines starting
 * "* " are asynchronous (greeting, events, watch values, bye) and never fall inside a reply.
 * The first line of a connection must be "auth KEY" (ctl_key.h): until then nothing else is
 * answered, and no events or watch values are sent.
 * Runs on the I/O thread; commands run under the simulator lock between two ticks. */
#ifndef ARTSS_CTL_SERVER_H
#define ARTSS_CTL_SERVER_H

#include <stdbool.h>
#include <stdint.h>

#include "ctl/ctl_key.h"
#include "ctl/cl.h"
#include "kernel/sim.h"
#include "util/conn.h"
#include "util/ioloop.h"

#define CTL_MAX_CLIENTS 32 /* authenticated clients */
/* Connections that have not sent the key yet: a separate, smaller table with a deadline, so that
 * stalled or hostile connections can never take the operator's places. When it is full, the
 * oldest of them makes room for the newcomer. */
#define CTL_MAX_PENDING 16
#define CTL_SLOTS       (CTL_MAX_CLIENTS + CTL_MAX_PENDING)
#define CTL_AUTH_NS     (5LL * 1000000000LL)  /* to send "auth KEY" after connecting */
#define CTL_LINE_NS     (10LL * 1000000000LL) /* to finish a line once it has started */
/* A client that leaves more than this unread is disconnected: it cannot make us buffer forever. */
#define CTL_OUT_LIMIT (8u << 20)
/* Above this, asynchronous lines (events, watch values) to a client are dropped and counted. */
#define CTL_ASYNC_LIMIT (256u << 10)
#define CTL_MAX_WATCH   32

struct ctl_server;

struct ctl_client {
    struct ctl_server *srv;
    struct conn conn;
    char in[4096 + 2];
    size_t inlen;
    bool discarding; /* inside an over-long line: skip to its end */
    uint64_t ev_seq;
    uint64_t dropped;
    bool nul;     /* the line being read holds a NUL byte */
    bool authed;  /* sent the right key */
    bool evicted; /* pending, and made room for a newer connection: closed at the next poll */
    int64_t accepted_ns, line_ns; /* CLOCK_MONOTONIC: connected, first byte of the open line */
    char watch[CTL_MAX_WATCH][CL_SC_MAX + POOL_NAME_MAX]; /* ENTRY, or NAME:ENTRY in a fleet */
    int nwatch;
    int64_t watch_period_ns, watch_next_ns;
    char sc[CL_SC_MAX]; /* the current spacecraft of a fleet (`sc NAME`); "" = the first */
};

struct ctl_server {
    struct sim *sim;
    struct ioloop *loop;
    int lfd;
    struct io_handler lh;
    char host[64];
    uint16_t port;
    struct ctl_client *clients[CTL_SLOTS];
    bool shutdown; /* a client asked for it */
    uint64_t rejected_clients;
    char key[CTL_KEY_HEX + 1];
    char key_path[1024];
};

/* Listens on HOST:PORT and writes the instance's key to key_path (NULL: the default path for the
 * port, ctl_key.h). */
int ctl_server_open(struct ctl_server *srv, struct sim *sim, struct ioloop *loop, const char *host,
                    uint16_t port, const char *key_path, char *err, unsigned errlen);
/* Forwards new log events and due watch values; call every loop iteration. */
void ctl_server_poll(struct ctl_server *srv);
/* Says "* bye REASON" to every client, flushes what it can, closes everything. */
void ctl_server_close(struct ctl_server *srv, const char *reason);

#endif

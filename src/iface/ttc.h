/* The TTC link (the paper's TTCIU): telemetry out and telecommands in over TCP, the way a ground
 * station connects to a spacecraft's baseband. Telemetry clients (default 127.0.0.1:5101) each get
 * the stream of CCSDS TM packets the simulator produces; telecommand clients (default
 * 127.0.0.1:5102) send CCSDS TC packets back to back. A client that does not read loses its own
 * packets (counted, logged); one that sends garbage has its bad packets rejected and counted and
 * is disconnected after TTC_MAX_BAD rejections in a row. Runs on the I/O thread. */
#ifndef ARTSS_TTC_H
#define ARTSS_TTC_H

#include <stdbool.h>
#include <stdint.h>

#include "kernel/sim.h"
#include "util/conn.h"
#include "util/ioloop.h"
#include "util/strbuf.h"

#define TTC_MAX_CLIENTS 16
#define TTC_OUT_LIMIT   (1u << 20) /* unread telemetry kept per client: about an hour of frames */
#define TTC_MAX_BAD     32         /* rejected telecommand packets in a row before disconnecting */
#define TTC_TC_MAX      256        /* largest telecommand packet accepted on the link, bytes */
#define TTC_SNDBUF      (64 << 10) /* kernel send buffer of a telemetry client */
#define TTC_POLL_NS     5000000LL  /* collect new packets at most this often (5 ms) */

struct ttc_server;

struct ttc_client {
    struct ttc_server *srv;
    struct conn conn;
    bool tm; /* a telemetry client (else telecommand) */
    uint64_t dropped, dropped_logged;
    uint8_t in[TTC_TC_MAX * 2];
    size_t inlen;
    int bad_in_row;
    uint64_t accepted, rejected;
};

struct ttc_listener {
    struct ttc_server *srv;
    struct io_handler h;
    int fd;
    bool tm;
    char host[64];
    uint16_t port;
};

struct ttc_server {
    struct sim *sim;
    struct ioloop *loop;
    struct ttc_listener tm, tc;
    struct ttc_client *clients[TTC_MAX_CLIENTS];
    uint64_t generation; /* of the core whose packets last_seq counts */
    uint64_t last_seq;
    uint64_t ring_lost;
    int64_t last_poll_ns;
    struct strbuf batch;
};

/* Opens both listeners. Returns 0, or -1 with a reason (address in use ...). */
int ttc_open(struct ttc_server *t, struct sim *sim, struct ioloop *loop, const char *tm_addr,
             const char *tc_addr, char *err, unsigned errlen);
/* Sends new telemetry packets to every telemetry client; call every loop iteration. */
void ttc_poll(struct ttc_server *t);
void ttc_close(struct ttc_server *t);

#endif

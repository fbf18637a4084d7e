/* The TTC link's transports (the paper's TTCIU): telemetry out and telecommands in, over TCP (a
 * stream, as a ground station's baseband delivers it) or UDP (one unit per datagram), per port.
 * What travels is the spacecraft's link profile (src/link/): space packets (profile `packet`), or
 * TM transfer frames behind the attached sync marker and CLTUs (profile `ccsds`). Telemetry
 * clients each get the same stream; a client that does not read loses its own units (counted,
 * logged). Telecommand input is never dropped: while the command queue of the next subsystem tick
 * is full, a TCP client's input is held back (TCP flow control) until there is room. A shared port
 * serves several spacecraft of a fleet (ttc_open_shared). Each port has
 * its own client limit; a client beyond it gets a one-line refusal and is closed, and the log says
 * so. Runs on the I/O thread. docs/tmtc.md section 9, docs/link.md. */
#ifndef ARTSS_TTC_H
#define ARTSS_TTC_H

#include <stdbool.h>
#include <stdint.h>

#include "kernel/sim.h"
#include "link/lk_cltu.h"
#include "link/lk_pktsync.h"
#include "util/conn.h"
#include "util/ioloop.h"
#include "util/strbuf.h"

#define TTC_MAX_TM_CLIENTS 16
#define TTC_MAX_TC_CLIENTS 16
#define TTC_OUT_LIMIT      (1u << 20) /* unread telemetry kept per client: about an hour of frames */
#define TTC_IN_MAX         4096       /* telecommand octets read at a time */
#define TTC_SNDBUF         (64 << 10) /* kernel send buffer of a telemetry client */
#define TTC_POLL_NS        5000000LL  /* collect new telemetry at most this often (5 ms) */

struct ttc_server;

struct ttc_client {
    struct ttc_server *srv;
    struct conn conn;
    bool tm; /* a telemetry client (else telecommand) */
    uint64_t dropped, dropped_logged;
    /* Telecommand input: what arrived and is not yet taken. */
    uint8_t in[TTC_IN_MAX];
    size_t inlen;
    bool held; /* input held back until the command queue has room */
    struct lk_pktsync ps;
    struct lk_cltu_rx rx;
    uint64_t packets, cltus;
};

struct ttc_listener {
    struct ttc_server *srv;
    struct io_handler h;
    int fd;
    bool tm, udp;
    int max_clients;
    char host[64];
    uint16_t port; /* TCP and UDP telecommands: bound here; UDP telemetry: sent there */
};

struct ttc_server {
    struct sim *sim;
    int sc;   /* the fleet index of the spacecraft this link serves (0: the first, or the only) */
    int nsc;  /* spacecraft served: 1, or every spacecraft of a shared port */
    int *scs; /* their fleet indices, scs[0] == sc */
    struct ioloop *loop;
    struct ttc_listener tm, tc;
    bool framed; /* profile ccsds: frames out, CLTUs in */
    struct lk_profile prof;
    struct ttc_client *tm_clients[TTC_MAX_TM_CLIENTS];
    struct ttc_client *tc_clients[TTC_MAX_TC_CLIENTS];
    uint64_t generation; /* of the cores whose units last_seq counts */
    uint64_t *last_seq;  /* per spacecraft served */
    uint64_t ring_lost, udp_errors;
    uint64_t unknown; /* telecommands refused on a shared port: no spacecraft of it has their id */
    int64_t last_poll_ns;
    struct strbuf batch;      /* units collected under the lock: 2-octet length, then the unit */
    struct lk_cltu_rx udp_rx; /* a UDP datagram's CLTU */
};

/* Opens both ports ("HOST:PORT", "tcp:HOST:PORT" or "udp:HOST:PORT"). Returns 0, or -1 with a
 * reason (address in use ...). */
int ttc_open(struct ttc_server *t, struct sim *sim, struct ioloop *loop, const char *tm_addr,
             const char *tc_addr, char *err, unsigned errlen);
/* The same for spacecraft SC of a fleet (sim->fleet_min keeps init from removing it). */
int ttc_open_sc(struct ttc_server *t, struct sim *sim, int sc, struct ioloop *loop,
                const char *tm_addr, const char *tc_addr, char *err, unsigned errlen);
/* The same for the N spacecraft SCS (fleet indices) of a shared port: their telemetry is
 * multiplexed on the TM port, unit by unit, and each telecommand goes to the spacecraft whose
 * spacecraft id (ccsds profile: the first TC frame of a CLTU) or APID (packet profile) it
 * carries; one for none is refused and logged. sim_share_check has checked the spacecraft. */
int ttc_open_shared(struct ttc_server *t, struct sim *sim, const int *scs, int n,
                    struct ioloop *loop, const char *tm_addr, const char *tc_addr, char *err,
                    unsigned errlen);
/* Sends new telemetry to every client and resumes held telecommand input; call every loop
 * iteration. */
void ttc_poll(struct ttc_server *t);
void ttc_close(struct ttc_server *t);

#endif

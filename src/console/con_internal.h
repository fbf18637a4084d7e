/* What the console's HTTP side (con_server.c) and WebSocket side (con_ws.c) share. */
#ifndef ARTSS_CON_INTERNAL_H
#define ARTSS_CON_INTERNAL_H

#include <libwebsockets.h>
#include <pthread.h>
#include <stdatomic.h>

#include "console/con_server.h"
#include "console/con_util.h"
#include "ctl/cl.h"
#include "kernel/sim.h"
#include "tmtc/tmdb.h"
#include "util/strbuf.h"

#define CON_PATH_MAX     1024
#define CON_COOKIE       "artss_session"
#define CON_MAX_SUB      256    /* values one client may subscribe to */
#define CON_QUEUE        64     /* messages waiting to be sent to one client */
#define CON_LIVE_SKIP    2      /* with this many messages waiting, live updates are dropped */
#define CON_LIVE_US      200000 /* live update period: 5 Hz */
#define CON_RX_PAUSE     48     /* with this many messages waiting, stop reading requests */
#define CON_MAX_WS       128    /* open WebSockets the server tracks (for logout) */
#define CON_IN_MAX       (300 * 1024)   /* an Open MCT object of up to CON_OBJ_MAX, and its key */
#define CON_HEADER_MAX   (256u * 1024u) /* HTTP header block libwebsockets accepts */
#define CON_OBJ_MAX      (256 * 1024)   /* one stored Open MCT object (con_store.c) */
#define CON_HIST_SAMPLES 6000           /* rows of the history ring: 20 min at 5 Hz (con_hist.c) */
#define CON_HIST_US      200000
#define CON_SUB_NAME_MAX (CL_SC_MAX + POOL_NAME_MAX) /* SC:ENTRY, con_sc_name */

/* One copy of every pool value, shared by all clients: whatever the number of clients, the
 * console takes the simulator lock for it at most once per CON_SNAP_NS. In a fleet it holds each
 * spacecraft's pool: always for the first CON_SNAP_ALWAYS (their history ring needs them), and
 * for a further one while some client's subscription names it (within CON_SNAP_WANT_NS), so a
 * fleet of a thousand costs what the spacecraft on screen cost. */
#define CON_SNAP_NS      (150LL * 1000000LL)
#define CON_SNAP_ALWAYS  8
#define CON_SNAP_WANT_NS (2000LL * 1000000LL)
struct con_snap_entry {
    double eng;
    int64_t raw;
    bool valid, raw_valid, forced;
};
struct con_snap_sc {
    int count, cap;    /* entries copied (0: not copied this time), entries allocated */
    int64_t wanted_ns; /* CLOCK_MONOTONIC of the last live update that read it */
    struct con_snap_entry *e;
};
struct con_snap {
    int64_t taken_ns; /* CLOCK_MONOTONIC; 0 = never */
    uint64_t gen;
    double sim_s, speed;
    double utc_ms; /* simulation time as UTC, ms since 1970 */
    char utc[48], state[16];
    int nsc; /* spacecraft of the fleet */
    struct con_snap_sc *sc;
};
void con_snap_free(struct con_snap *sn);

/* The fleet feed (con_feed.c): every spacecraft's name, position, modes, halted state, alarms,
 * anomalies and forced entries in one message per CON_FEED_NS, for the clients that asked. */
#define CON_FEED_NS   (1000LL * 1000000LL)
#define CON_FEED_NVAL 8
struct con_feed;
void con_feed_free(struct con_feed *f);

struct con_server {
    struct sim *sim;
    struct lws_context *ctx;
    pthread_t th;
    atomic_bool stop, shutdown_req;
    char host[64];
    uint16_t port;
    char users_path[CON_PATH_MAX], web_dir[CON_PATH_MAX], state_dir[CON_PATH_MAX];
    struct lws_http_mount mount_api, mount_files;
    struct lws_protocols protocols[5];
    struct con_sessions sessions;
    struct con_ratelimit rl;
    int nclients;
    struct con_ws *ws[CON_MAX_WS]; /* the open WebSockets, so a logout can close its session's */
    bool page_missing;
    struct con_snap *snap;
    struct con_hist *hist;
    int snap_misses;       /* refreshes skipped in a row because the lock was busy */
    struct con_feed *feed; /* made when a client first asks for it */
};

/* A subscribed parameter's limits and the pool entries their context reads (tm_limits.when). */
struct con_lim {
    struct tm_limits lim;
    pool_id ctx[TM_LIM_WHEN_MAX];
};

/* One WebSocket client. */
struct con_ws {
    struct con_server *srv;
    struct lws *wsi;
    char user[CON_USER_MAX];
    enum con_role role;
    char sid[CON_SESSION_ID_HEX + 1]; /* the session it was opened with */
    bool ended;                       /* the session ended: close at the next writeable */
    bool rx_paused;                   /* not reading requests until the queue drains */
    char peer[48];
    char *in; /* a message arriving in fragments */
    size_t inlen;
    bool in_overflow;
    struct strbuf q[CON_QUEUE]; /* each starts with LWS_PRE bytes of headroom */
    int qhead, qn;
    uint64_t dropped;
    uint64_t ev_seq;
    int nsub;
    char (*sub)[CON_SUB_NAME_MAX]; /* as the client wrote it: ENTRY or SC:ENTRY */
    int *sub_sc;                   /* the fleet index it names, -1 for none */
    pool_id *sub_id;
    int *sub_tm;                /* index of the TM parameter whose source it is, -1 for none */
    struct con_lim *sub_lim;    /* its limits, copied at subscription */
    struct tm_param *sub_param; /* the whole TM parameter, for its raw counts */
    uint64_t sub_gen;
    long sub_seq; /* the client's id of its current subscription, echoed in every live update */
    char sc[CL_SC_MAX]; /* the connection's current spacecraft (`sc NAME`); "" = the first */
    bool feed;          /* asked for the fleet feed (`feed ID`) */
    uint64_t feed_seq;  /* the last feed message sent to it */
};

/* A pool name a client may give: ENTRY (the first spacecraft's) or SC:ENTRY (a fleet member's).
 * con_sc_name splits it: the fleet index (-1 when SC names none) and ENTRY. Lock held. */
int con_sc_name(const struct sim *s, const char *name, const char **entry);

int con_ws_callback(struct lws *wsi, enum lws_callback_reasons reason, void *user, void *in,
                    size_t len);
int con_api_callback(struct lws *wsi, enum lws_callback_reasons reason, void *user, void *in,
                     size_t len);
/* Static files of the web directory, gzip copies when the browser takes them (con_static.c). */
int con_static_callback(struct lws *wsi, enum lws_callback_reasons reason, void *user, void *in,
                        size_t len);
/* 1 when REL (a path below the web directory) has only safe characters and no "." component. */
int con_static_path_ok(const char *rel);

/* Messages to one client (con_ws.c): a new one with the headroom lws needs, queue it (a live
 * update is dropped when the client is behind), or queue an error answer to request ID. */
void con_ws_msg_new(struct strbuf *b);
void con_ws_push(struct con_ws *w, struct strbuf *b, bool live);
void con_ws_error(struct con_ws *w, const char *type, long id, const char *msg);
/* Refreshes the shared snapshot when it is older than CON_SNAP_NS (con_ws.c). MAY_WAIT: after a
 * few busy tries, queue for the lock (live updates must progress); otherwise only ever try, so
 * that the history ring never makes the simulation thread hand the lock over. */
void con_snap_refresh(struct con_server *srv, bool may_wait);

/* Requests of the Open MCT console (con_dict.c, con_hist.c, con_store.c). */
bool con_ext_request(struct con_ws *w, const char *verb, long id, char *rest);
void con_dict_send(struct con_ws *w, long id, const char *sc);
struct con_hist *con_hist_start(struct con_server *srv);
void con_hist_free(struct con_hist *h);
void con_hist_request(struct con_ws *w, long id, const char *args);
void con_hist_recordings(struct con_ws *w, long id);
/* `feed ID`: from now on the client gets the fleet feed; con_feed_send at each live timer. */
void con_feed_request(struct con_ws *w, long id);
void con_feed_send(struct con_ws *w);
bool con_store_request(struct con_ws *w, const char *verb, long id, char *rest);
double con_utc_ms(const struct simtime_epoch *ep, int64_t t_ns);

/* Closes every WebSocket opened with session SID (logout, or the session is gone). */
void con_ws_end_session(struct con_server *srv, const char *sid);

/* The session of the request's cookie, or NULL. */
struct con_session *con_request_session(struct con_server *srv, struct lws *wsi);
int64_t con_now_ns(void);
/* Adds a console event to the log, stamped with the current simulation time. */
void con_log(struct con_server *srv, enum ev_severity sev, const char *user, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif

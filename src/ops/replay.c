/* The replay server: one thread, poll(), non-blocking clients with their own output queues. The
 * clock starts when the first ground station connects, so that it receives the whole stream;
 * stations that connect later get it from where it stands, as from the live simulator. */
#include <errno.h>
#include <poll.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "ops/rec_export.h"
#include "ops/replay.h"
#include "util/exitcode.h"
#include "util/ioloop.h"
#include "util/strbuf.h"

#define REPLAY_CLIENTS   16
#define REPLAY_OUT_LIMIT (4u << 20) /* unread bytes kept for a client before it is cut off */

struct rclient {
    int fd;
    struct strbuf out;
};

struct rserver {
    int lfd;
    int n;
    struct rclient c[REPLAY_CLIENTS];
    long dropped_clients;
};

static int64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static void drop(struct rserver *s, int i, const char *why)
{
    fprintf(stderr, "artss replay: ground station %d disconnected: %s\n", i, why);
    close(s->c[i].fd);
    sb_free(&s->c[i].out);
    s->c[i] = s->c[--s->n];
}

static void flush_client(struct rserver *s, int i)
{
    struct rclient *c = &s->c[i];
    while (c->out.len > 0) {
        ssize_t w = send(c->fd, c->out.p, c->out.len, MSG_NOSIGNAL);
        if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
            return;
        if (w <= 0) {
            drop(s, i, "connection lost");
            return;
        }
        sb_consume(&c->out, (size_t)w);
    }
}

/* Waits until DEADLINE (or for one event when it is 0), accepting and flushing meanwhile. */
static void serve(struct rserver *s, int64_t deadline)
{
    do {
        struct pollfd p[REPLAY_CLIENTS + 1];
        p[0] = (struct pollfd){.fd = s->lfd, .events = POLLIN};
        for (int i = 0; i < s->n; i++)
            p[i + 1] = (struct pollfd){.fd = s->c[i].fd,
                                       .events = (short)(POLLIN | (s->c[i].out.len ? POLLOUT : 0))};
        int64_t left = deadline > 0 ? deadline - mono_ns() : 1000000000LL;
        int timeout = left > 0 ? (int)((left + 999999) / 1000000) : 0;
        if (poll(p, (nfds_t)s->n + 1, timeout) < 0 && errno != EINTR)
            return;
        if (p[0].revents & POLLIN) {
            int fd = accept(s->lfd, NULL, NULL);
            if (fd >= 0 && (s->n == REPLAY_CLIENTS || io_set_nonblock(fd) != 0)) {
                close(fd);
            } else if (fd >= 0) {
                s->c[s->n].fd = fd;
                sb_init(&s->c[s->n].out);
                fprintf(stderr, "artss replay: ground station %d connected\n", s->n);
                s->n++;
            }
        }
        for (int i = s->n - 1; i >= 0; i--) {
            if (p[i + 1].revents & (POLLHUP | POLLERR)) {
                drop(s, i, "connection closed");
                continue;
            }
            if (p[i + 1].revents & POLLIN) {
                char sink[256]; /* a TM port takes nothing in; what a client says is ignored */
                if (recv(s->c[i].fd, sink, sizeof(sink), 0) == 0) {
                    drop(s, i, "connection closed");
                    continue;
                }
            }
            if (p[i + 1].revents & POLLOUT)
                flush_client(s, i);
        }
        if (deadline == 0)
            return;
    } while (mono_ns() < deadline);
}

static void send_all(struct rserver *s, const void *data, size_t len)
{
    for (int i = s->n - 1; i >= 0; i--) {
        sb_add(&s->c[i].out, data, len);
        if (s->c[i].out.len > REPLAY_OUT_LIMIT || s->c[i].out.oom) {
            s->dropped_clients++;
            drop(s, i, "it does not read its telemetry");
            continue;
        }
        flush_client(s, i);
    }
}

int replay_run(const struct replay_opts *o)
{
    char err[600];
    sqlite3 *db = rec_open_read(o->db, err, sizeof(err));
    if (db == NULL) {
        fprintf(stderr, "artss replay: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    }
    sqlite3_stmt *q = NULL, *cnt = NULL;
    const char *range = "FROM tm WHERE t_ns >= ?1 AND t_ns <= ?2";
    char sql[200];
    snprintf(sql, sizeof(sql), "SELECT t_ns, data %s ORDER BY seq", range);
    char csql[200];
    snprintf(csql, sizeof(csql), "SELECT count(*), min(t_ns), max(t_ns) %s", range);
    if (sqlite3_prepare_v2(db, sql, -1, &q, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(db, csql, -1, &cnt, NULL) != SQLITE_OK) {
        fprintf(stderr, "artss replay: %s: %s\n", o->db, sqlite3_errmsg(db));
        sqlite3_finalize(q);
        sqlite3_close(db);
        return ARTSS_EXIT_TROUBLE;
    }
    sqlite3_bind_int64(q, 1, o->from_ns);
    sqlite3_bind_int64(q, 2, o->to_ns);
    sqlite3_bind_int64(cnt, 1, o->from_ns);
    sqlite3_bind_int64(cnt, 2, o->to_ns);
    sqlite3_step(cnt);
    long total = sqlite3_column_int64(cnt, 0);
    double t_first = (double)sqlite3_column_int64(cnt, 1) * 1e-9;
    double t_last = (double)sqlite3_column_int64(cnt, 2) * 1e-9;
    sqlite3_finalize(cnt);
    /* The units as the TM port sent them: packets, or frames behind their marker (meta). */
    char ubuf[64];
    const char *units =
        strcmp(rec_meta(db, "tm_unit", ubuf, sizeof(ubuf)), "ccsds-tm-frame-asm") == 0
            ? "TM frames"
            : "TM packets";
    struct rserver s = {.lfd = -1};
    uint16_t bound = 0;
    s.lfd = io_listen_tcp(o->host, o->port, &bound, err, sizeof(err));
    if (s.lfd < 0) {
        fprintf(stderr, "artss replay: %s\n", err);
        sqlite3_finalize(q);
        sqlite3_close(db);
        return ARTSS_EXIT_TROUBLE;
    }
    printf("artss replay: %s: %ld %s from t=%.3f s to t=%.3f s\n"
           "  telemetry      %s:%u   (waiting for the first ground station)\n",
           o->db, total, units, t_first, t_last, o->host, bound);
    if (o->speed > 0)
        printf("  speed          %gx\n", o->speed);
    else
        printf("  speed          as fast as the ground stations take it\n");
    fflush(stdout);
    while (s.n == 0)
        serve(&s, 0);
    int64_t wall0 = mono_ns(), t0 = INT64_MIN;
    long sent = 0;
    int step;
    while ((step = sqlite3_step(q)) == SQLITE_ROW && s.n > 0) {
        int64_t t = sqlite3_column_int64(q, 0);
        if (t0 == INT64_MIN)
            t0 = t;
        if (o->speed > 0)
            serve(&s, wall0 + (int64_t)((double)(t - t0) / o->speed));
        send_all(&s, sqlite3_column_blob(q, 1), (size_t)sqlite3_column_bytes(q, 1));
        sent++;
    }
    /* Let the last packets reach the stations before closing (at most 10 s). */
    int64_t end = mono_ns() + 10000000000LL;
    for (bool pending = true; pending && mono_ns() < end;) {
        pending = false;
        for (int i = 0; i < s.n; i++)
            pending = pending || s.c[i].out.len > 0;
        if (pending)
            serve(&s, mono_ns() + 20000000);
    }
    printf("artss replay: sent %ld of %ld %s%s\n", sent, total, units,
           s.n == 0 && sent < total ? " (every ground station left)" : "");
    for (int i = s.n - 1; i >= 0; i--) {
        shutdown(s.c[i].fd, SHUT_WR);
        drop(&s, i, "end of the recording");
    }
    close(s.lfd);
    sqlite3_finalize(q);
    sqlite3_close(db);
    return step == SQLITE_ROW || step == SQLITE_DONE ? ARTSS_EXIT_OK : ARTSS_EXIT_TROUBLE;
}

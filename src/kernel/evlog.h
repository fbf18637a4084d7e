/* The event log: every significant event (start, pause, speed change, command accepted or
 * rejected, anomaly, limit violation, error) time-tagged in simulation and wall time with a
 * severity. A bounded ring in memory serves the control port and the console; the log file is
 * written from that ring by the I/O side, so the real-time loop never waits for the disk. */
#ifndef ARTSS_EVLOG_H
#define ARTSS_EVLOG_H

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

struct simtime_epoch;

#define EVLOG_RING     4096 /* entries kept in memory */
#define EVLOG_TEXT_MAX 200
#define EVLOG_SRC_MAX  16
#define EVLOG_ADD_MAX  16384 /* longest text one evlog_add takes whole (continued over entries) */

enum ev_severity { EV_DEBUG, EV_INFO, EV_WARNING, EV_ERROR };

struct ev_entry {
    uint64_t seq;    /* 1, 2, 3 ... never reused */
    int64_t sim_ns;  /* simulation time from the epoch */
    int64_t wall_ns; /* CLOCK_REALTIME */
    enum ev_severity sev;
    char source[EVLOG_SRC_MAX]; /* "kernel", "ctl", a model name ... */
    char user[EVLOG_SRC_MAX];   /* who asked for it, "" for the simulator itself */
    char text[EVLOG_TEXT_MAX];
};

struct evlog {
    pthread_mutex_t mu;
    uint64_t next_seq;
    struct ev_entry ring[EVLOG_RING];
    FILE *file; /* may be NULL */
    char path[1024];
    long file_max; /* past this many bytes the file is renamed to PATH.1 and started anew */
    uint64_t rotations;
    uint64_t file_seq;                 /* entries up to this seq are in the file */
    uint64_t file_lost;                /* entries overwritten before they reached the file */
    const struct simtime_epoch *epoch; /* for UTC in the file; may be NULL */
    /* Called with every new entry, in seq order, under mu (so from one thread at a time): the
     * recorder copies events into its crash journal as they happen (ops/rec.c). */
    void (*tap)(void *ctx, const struct ev_entry *e);
    void *tap_ctx;
};

/* The default cap of the log file: with the one older file kept, the log takes at most twice
 * this on disk however long the simulator runs (at maximum speed it writes some 5 MB a minute). */
#define EVLOG_FILE_MAX (16L << 20)

int evlog_init(struct evlog *l, const char *path, char *err, size_t errlen);
void evlog_close(struct evlog *l);

void evlog_add(struct evlog *l, int64_t sim_ns, enum ev_severity sev, const char *source,
               const char *user, const char *fmt, ...) __attribute__((format(printf, 6, 7)));
/* The same for spacecraft SC of a fleet: the text starts with "SC: " (SC NULL or "": as
 * evlog_add), so that every line of a model or TM/TC service names its spacecraft. */
void evlog_add_sc(struct evlog *l, const char *sc, int64_t sim_ns, enum ev_severity sev,
                  const char *source, const char *user, const char *fmt, ...)
    __attribute__((format(printf, 7, 8)));

/* Copies entries with seq > after (at most max, oldest first) into out; returns how many. */
int evlog_since(struct evlog *l, uint64_t after, struct ev_entry *out, int max);
uint64_t evlog_last_seq(struct evlog *l);
/* Sets (FN non-NULL) or clears the tap; returns the last seq before it, under the same lock, so
 * that the caller knows which entries the tap saw. FN must not log. */
uint64_t evlog_set_tap(struct evlog *l, void (*fn)(void *ctx, const struct ev_entry *e), void *ctx);

/* Appends new entries to the log file (I/O side; cheap when nothing is new). */
void evlog_flush_file(struct evlog *l);

const char *ev_severity_name(enum ev_severity s);
int ev_severity_parse(const char *s, enum ev_severity *out);

/* One line: "<utc> <sim-seconds> <severity> <source> [user] text". */
void ev_format(const struct ev_entry *e, const struct simtime_epoch *ep, char *buf, size_t len);

#endif

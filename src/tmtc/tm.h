/* The telemetry formatter (the paper's TLMHU): builds the 256-word minor frame every 2 s from the
 * data pool, the dwell packets every 0.25 s, wraps both as CCSDS TM Space Packets, and checks
 * limits on the telemetered values. Layout and packet formats: docs/tmtc.md.
 *
 * struct tm_state is plain data (no pointers): save and restore it as bytes. struct tm_fmt is the
 * constant binding of the database to pool ids, made once at start-up. Nothing here allocates. */
#ifndef ARTSS_TM_H
#define ARTSS_TM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "kernel/pool.h"
#include "tmtc/ccsds.h"
#include "tmtc/tmdb.h"

#define TM_APID_FRAME    100
#define TM_APID_DWELL    101
#define TM_DWELL_MAX     4
#define TM_PERIOD_NS     2000000000LL /* one minor frame */
#define TM_DWELL_NS      250000000LL  /* one dwell packet */
#define TM_PKT_HDR_LEN   (CCSDS_PRIMARY_LEN + CCSDS_CUC_LEN)
#define TM_PKT_FRAME_LEN (TM_PKT_HDR_LEN + TM_FRAME_WORDS + 2)
#define TM_DWELL_ENTRY   6 /* parameter number (16 bits) + raw bits (32 bits) */
#define TM_PKT_DWELL_MAX (TM_PKT_HDR_LEN + 2 + TM_DWELL_MAX * TM_DWELL_ENTRY + 2)

enum tm_mode { TM_MODE_NORMAL = 0, TM_MODE_DWELL = 1 };

enum tm_level {
    TM_LIM_NOMINAL,
    TM_LIM_SOFT_LOW,
    TM_LIM_SOFT_HIGH,
    TM_LIM_HARD_LOW,
    TM_LIM_HARD_HIGH
};

struct tm_sample {
    uint32_t bits; /* what went into the frame */
    bool valid;    /* the pool entry was valid when sampled */
    bool fresh;    /* sampled since the last limit check */
};

struct tm_state {
    uint8_t minor_id;     /* ID of the next minor frame, 0..24 */
    uint16_t frame_count; /* counter of the next minor frame (wraps at 65536) */
    uint16_t seq[2];      /* CCSDS sequence counts of APID 100 and 101 */
    uint8_t mode;         /* enum tm_mode */
    uint8_t ndwell;       /* dwell selection */
    uint16_t dwell[TM_DWELL_MAX];
    uint32_t frames_sent, dwell_sent;
    uint8_t level[TMDB_MAX_PARAMS]; /* enum tm_level of each parameter */
    struct tm_sample s[TMDB_MAX_PARAMS];
};

/* The database bound to pool ids. */
struct tm_fmt {
    const struct tmdb *db;
    pool_id src[TMDB_MAX_PARAMS];
    uint16_t apid_frame, apid_dwell; /* TM_APID_FRAME, TM_APID_DWELL unless a fleet moves them */
};

/* A limit transition, for the event log. */
struct tm_limit_event {
    int param;
    enum tm_level from, to;
    double eng;
    bool unchecked; /* to nominal because the limits' context ended, not by the value */
};

/* Binds every parameter's source (the pool must hold them: see tmdb_check_pool). */
int tm_fmt_init(struct tm_fmt *f, const struct tmdb *db, const struct pool *pool, char *err,
                size_t errlen);
void tm_state_init(struct tm_state *st);

/* Samples the pool (pool_reported: telemetry modification applied) and writes the next minor
 * frame: header words, then every parameter of this minor frame converted by its inverse
 * calibration. An invalid pool entry is sent as raw 0 (all its bits clear) and is not limit
 * checked. Advances the minor frame ID and frame counter. Returns the frame's minor ID. */
int tm_build_minor(const struct tm_fmt *f, struct tm_state *st, const struct pool *pool,
                   uint8_t frame[TM_FRAME_WORDS]);

/* tm_build_minor wrapped in a TM packet (APID 100) time-tagged t. out must hold
 * TM_PKT_FRAME_LEN bytes; returns the length. */
size_t tm_build_frame_packet(const struct tm_fmt *f, struct tm_state *st, const struct pool *pool,
                             struct ccsds_cuc t, uint8_t *out);

/* The dwell packet (APID 101) of the current selection, or 0 when the mode is not DWELL or the
 * selection is empty. out must hold TM_PKT_DWELL_MAX bytes; returns the length. */
size_t tm_build_dwell(const struct tm_fmt *f, struct tm_state *st, const struct pool *pool,
                      struct ccsds_cuc t, uint8_t *out);

/* Compares every freshly sampled parameter with limits against them and records up to max
 * transitions in ev. Returns the number of transitions (all are applied to the state, even those
 * beyond max). */
int tm_limits_check(const struct tmdb *db, struct tm_state *st, struct tm_limit_event *ev, int max);
enum tm_level tm_limit_level(const struct tm_limits *l, double eng);
/* Whether A OP B; false when either is NaN (an invalid value satisfies no context). */
bool tm_cmp_holds(enum tm_cmp op, double a, double b);
/* Whether L's context holds on the last sampled values of ST (true without a context). */
bool tm_limits_apply(const struct tmdb *db, const struct tm_limits *l, const struct tm_state *st);
const char *tm_level_name(enum tm_level l);

/* Dwell selection. Add returns -1 with a reason for a bad parameter number or a full list. */
int tm_dwell_add(struct tm_state *st, const struct tmdb *db, int param, char *why, size_t len);
void tm_dwell_clear(struct tm_state *st);

/* Bits of a field in a frame, and writing them (word, first bit with 0 = MSB, length 1..32). */
uint32_t tm_frame_get(const uint8_t *frame, int word, int bit, int bits);
void tm_frame_put(uint8_t *frame, int word, int bit, int bits, uint32_t v);

/* A telemetry packet as received. */
struct tm_packet {
    struct ccsds_hdr h;
    struct ccsds_cuc t;
    const uint8_t *data; /* after the secondary header, without the CRC */
    size_t data_len;
};
enum tm_pkt_error { TM_PKT_OK, TM_PKT_SHORT, TM_PKT_LENGTH, TM_PKT_HEADER, TM_PKT_CRC };
/* Checks header fields (version 0, type TM, secondary header), length and CRC. */
enum tm_pkt_error tm_packet_parse(const uint8_t *buf, size_t len, struct tm_packet *out);
const char *tm_pkt_error_name(enum tm_pkt_error e);

/* Data-pool entries the formatter itself publishes (TM.MODE, TM.DWELL_PARAM, TM.FRAME_COUNT). */
struct tm_pool_ids {
    pool_id mode, dwell_param, frame_count;
};
int tm_pool_define(struct pool *pool, struct tm_pool_ids *ids, char *err, size_t errlen);
void tm_publish(const struct tm_state *st, struct pool *pool, const struct tm_pool_ids *ids,
                int64_t t_ns);

#endif

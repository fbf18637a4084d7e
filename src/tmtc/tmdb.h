/* The telemetry database: every parameter of the spacecraft's telemetry format, where it sits in
 * the 256-word minor frame, in which minor frames it appears, how its raw bits convert to an
 * engineering value and what its limits are. Loaded from <spacecraft>/tm.yaml (docs/tmtc.md) into
 * fixed-size plain arrays, so the formatter never allocates and never follows a pointer. */
#ifndef ARTSS_TMDB_H
#define ARTSS_TMDB_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "kernel/pool.h"

#define TM_FRAME_WORDS    256
#define TM_MINOR_FRAMES   25
#define TM_HEADER_WORDS   6 /* sync (3), minor frame ID (1), frame counter (2) */
#define TM_SYNC0          0xFA
#define TM_SYNC1          0xF3
#define TM_SYNC2          0x20
#define TM_ALL_FRAMES     ((1u << TM_MINOR_FRAMES) - 1u)
#define TMDB_MAX_PARAMS   512
#define TMDB_NAME_MAX     POOL_NAME_MAX
#define TMDB_DESC_MAX     96
#define TMDB_UNIT_MAX     POOL_UNIT_MAX
#define TMDB_PATH_MAX     512
#define TM_CAL_MAX_POLY   6
#define TM_CAL_MAX_POINTS 32
#define TM_CAL_MAX_STATES 32
#define TM_STATE_NAME_MAX 24

enum tm_raw_type { TM_RAW_UNSIGNED, TM_RAW_SIGNED, TM_RAW_FLOAT32 };
enum tm_cal_kind { TM_CAL_POLY, TM_CAL_TABLE, TM_CAL_STATES };

struct tm_state_def {
    int64_t raw;
    char name[TM_STATE_NAME_MAX];
};

/* Raw to engineering. POLY: eng = sum c[i] raw^i (monotonic over the raw range). TABLE: linear
 * interpolation between points strictly increasing in raw and strictly monotonic in eng, clamped
 * to the end points. STATES: eng is the raw value itself, each value named. */
struct tm_calib {
    enum tm_cal_kind kind;
    int n;
    double poly[TM_CAL_MAX_POLY];
    double t_raw[TM_CAL_MAX_POINTS], t_eng[TM_CAL_MAX_POINTS];
    struct tm_state_def states[TM_CAL_MAX_STATES];
};

#define TM_LIM_WHEN_MAX 4
enum tm_cmp { TM_CMP_EQ, TM_CMP_NE, TM_CMP_LT, TM_CMP_LE, TM_CMP_GT, TM_CMP_GE };

/* One comparison of a limit's context: parameter PARAM's engineering value OP VALUE. */
struct tm_lim_when {
    char name[TMDB_NAME_MAX]; /* as written; tmdb_check resolves it into param */
    int param;
    enum tm_cmp op;
    double value;
};

/* Limits on the engineering value: hard_lo <= soft_lo < soft_hi <= hard_hi. With nwhen > 0 they
 * apply only while every comparison of `when` holds (a context: attitude limits in the modes
 * that hold attitude); outside it the parameter is not checked. */
struct tm_limits {
    bool has_soft, has_hard;
    double soft_lo, soft_hi, hard_lo, hard_hi;
    int nwhen;
    struct tm_lim_when when[TM_LIM_WHEN_MAX];
};

struct tm_param {
    char name[TMDB_NAME_MAX];   /* telemetry mnemonic, e.g. "FDM_ROLL" */
    char source[TMDB_NAME_MAX]; /* data-pool entry, e.g. "FDM.ROLL" */
    char desc[TMDB_DESC_MAX];
    char unit[TMDB_UNIT_MAX];
    int word, bit, bits; /* first word, first bit (0 = MSB), length in bits (1..32) */
    enum tm_raw_type type;
    bool prime;       /* in every minor frame */
    uint32_t frames;  /* bit k set: appears in minor frame k */
    int every, start; /* subcommutation as written (0 when given as a list or prime) */
    struct tm_calib cal;
    struct tm_limits lim;
    int64_t raw_min, raw_max; /* integer raw range from type and bits (float32: unused) */
};

struct tmdb {
    char path[TMDB_PATH_MAX]; /* the file it came from, for messages */
    char spacecraft[TMDB_NAME_MAX];
    int nparams;
    struct tm_param p[TMDB_MAX_PARAMS];
};

/* Loads and checks PATH into db (the caller's memory: struct tmdb is large, allocate it). Checks
 * made here: schema and types (libcyaml), positions inside the frame and off the header words,
 * overlaps within any minor frame, duplicate names, calibrations present, complete and monotonic,
 * limits in order. Returns 0, or -1 with err = "file:line: field: reason". */
int tmdb_load(const char *path, struct tmdb *db, char *err, size_t errlen);

/* Tells whether the data pool has an entry NAME (the lead passes one that looks in the real pool
 * after every model has set up; tests pass their own). */
typedef bool (*tmdb_have_fn)(void *ctx, const char *name);

/* Checks every parameter's source against have(). Returns 0, or -1 with "file:line: ..." for the
 * first unknown entry. */
int tmdb_check_sources(const struct tmdb *db, tmdb_have_fn have, void *ctx, char *err,
                       size_t errlen);
/* The same against a struct pool (a convenience around tmdb_check_sources). */
int tmdb_check_pool(const struct tmdb *db, const struct pool *pool, char *err, size_t errlen);

/* Index of the parameter called NAME, or -1. Start-up and command time only. */
int tmdb_find(const struct tmdb *db, const char *name);

/* Whether parameter p is in minor frame k. */
static inline bool tm_param_in_frame(const struct tm_param *p, int k)
{
    return (p->frames >> k) & 1u;
}

#endif

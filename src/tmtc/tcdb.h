/* The telecommand database: every command the spacecraft accepts, by mnemonic and opcode, what
 * its 32-bit data word means, which model handler executes it, whether it is critical (needs an
 * ARM first), and how its execution shows in telemetry. Loaded from <spacecraft>/tc.yaml
 * (docs/tmtc.md) into fixed plain arrays. */
#ifndef ARTSS_TCDB_H
#define ARTSS_TCDB_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "tmtc/tmdb.h"

#define TCDB_MAX_CMDS    256
#define TCDB_TARGET_MAX  24
#define TCDB_HANDLER_MAX 32
#define TC_MAX_STATES    16

/* The target that names the TM/TC handling itself (ARM, NOOP, dwell, telemetry mode). */
#define TC_TARGET_LOCAL "tmtc"

enum tc_data_kind { TC_DATA_NONE, TC_DATA_STATES, TC_DATA_RANGE };
enum tc_verify_kind {
    TC_VERIFY_NONE,
    TC_VERIFY_VALUE,
    TC_VERIFY_STATE,
    TC_VERIFY_DATA,
    TC_VERIFY_INCREMENT
};

struct tc_def {
    char mnemonic[TMDB_NAME_MAX];
    char desc[TMDB_DESC_MAX];
    uint16_t opcode;
    enum tc_data_kind data;
    /* TC_DATA_STATES: the data word must be one of these. */
    int nstates;
    struct tm_state_def states[TC_MAX_STATES];
    /* TC_DATA_RANGE: value = c0 + c1 * raw, and min <= value <= max (engineering units). */
    double min, max, c0, c1;
    char unit[TMDB_UNIT_MAX];
    char target[TCDB_TARGET_MAX];   /* model name, or "tmtc" */
    char handler[TCDB_HANDLER_MAX]; /* one of the target's command handlers */
    bool critical;
    double arm_window_s; /* critical only: the ARM must be at most this old */
    /* Verification: the TM parameter that shows execution and what it should show. */
    enum tc_verify_kind verify;
    char verify_param[TMDB_NAME_MAX];
    double verify_value;
    char verify_state[TM_STATE_NAME_MAX];
};

struct tcdb {
    char path[TMDB_PATH_MAX];
    char spacecraft[TMDB_NAME_MAX];
    uint16_t apid; /* the spacecraft's telecommand APID */
    int ncmds;
    struct tc_def c[TCDB_MAX_CMDS];
};

/* Loads and checks PATH (schema, duplicate mnemonics and opcodes, data word definitions,
 * criticality, verification syntax, handlers of the "tmtc" target). Returns 0, or -1 with
 * err = "file:line: field: reason". */
int tcdb_load(const char *path, struct tcdb *db, char *err, size_t errlen);

/* Checks that every verification names a parameter of tm (and, for a state, one of its states).
 * Call after both databases loaded. */
int tcdb_check_tm(const struct tcdb *db, const struct tmdb *tm, char *err, size_t errlen);

/* Checks every command's target and handler with have() (the lead passes one that looks in the
 * model registry; targets "tmtc" are checked at load already and are not passed). */
typedef bool (*tcdb_handler_fn)(void *ctx, const char *target, const char *handler);
int tcdb_check_handlers(const struct tcdb *db, tcdb_handler_fn have, void *ctx, char *err,
                        size_t errlen);

int tcdb_find(const struct tcdb *db, const char *mnemonic);
int tcdb_find_opcode(const struct tcdb *db, uint16_t opcode);

/* Raw data word for a value written as text: a state name, or a number in engineering units
 * (range) that is converted and checked. Returns 0 or -1 with a reason. */
int tcdb_encode_value(const struct tc_def *c, const char *text, uint32_t *raw, char *err,
                      size_t errlen);
/* Checks a raw data word against the definition and gives the calibrated value. Returns 0 or -1
 * when out of range / not a state. */
int tcdb_decode_value(const struct tc_def *c, uint32_t raw, double *value);

#endif

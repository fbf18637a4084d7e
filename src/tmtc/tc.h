/* Telecommand handling (the paper's TCMHU and the validation half of CMDEU): decodes CCSDS TC
 * Space Packets, validates them against the TC database and the arming state, counts accepted and
 * rejected commands, and turns an accepted packet into a plain command for the model it targets.
 * Also builds packets by mnemonic (ground tools and the control language's `tc` use the same
 * path as the link). Packet format: docs/tmtc.md.
 *
 * struct tc_state is plain data: save and restore it as bytes. */
#ifndef ARTSS_TC_H
#define ARTSS_TC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "kernel/pool.h"
#include "tmtc/tcdb.h"

#define TC_PKT_LEN       19 /* primary header 6 + PUS-C header 5 + opcode 2 + data 4 + CRC 2 */
#define TC_PKT_LEN_NOSEC 14 /* without the secondary header */
#define TC_PUS_VERSION   2
#define TC_PUS_SERVICE   8 /* function management */
#define TC_PUS_SUBTYPE   1 /* perform a function */
#define TC_SOURCE_GROUND 1 /* source ID written by tc_build_packet */

/* Reject reasons: their codes are telemetered in TC.LAST_REJECT, so never renumber them. */
enum tc_reject {
    TC_ACCEPTED = 0,
    TC_REJ_SHORT = 1,        /* fewer bytes than the smallest packet */
    TC_REJ_LENGTH = 2,       /* packet length field disagrees with what arrived */
    TC_REJ_LONG = 3,         /* more bytes than the largest packet */
    TC_REJ_CRC = 4,          /* packet error control wrong */
    TC_REJ_VERSION = 5,      /* version not 0, type not TC, or sequence flags not 11 */
    TC_REJ_APID = 6,         /* not the spacecraft's TC APID */
    TC_REJ_SECHDR = 7,       /* PUS header not version 2, service 8, subtype 1 */
    TC_REJ_OPCODE = 8,       /* opcode not in the database */
    TC_REJ_DATA = 9,         /* data word out of range or not a defined state */
    TC_REJ_NOT_ARMED = 10,   /* critical command without an ARM for it */
    TC_REJ_ARM_EXPIRED = 11, /* the ARM for it is older than its window */
    TC_REJ_SIM_STATE = 12,   /* the simulator cannot execute commands now */
    TC_REJ_QUEUE_FULL = 13,  /* the commands of this subsystem tick fill the queue */
    TC_REJ_COUNT
};
const char *tc_reject_name(enum tc_reject r);

struct tc_state {
    uint32_t accepted, rejected;
    uint32_t by_reason[TC_REJ_COUNT];
    uint16_t last_opcode;
    uint32_t last_data;
    uint8_t last_reject; /* reason of the latest rejection; 0 until the first */
    uint16_t armed;      /* opcode an ARM made ready, 0 for none */
    int64_t arm_t_ns;    /* when */
};

/* What the caller knows about the simulator when a packet arrives. */
struct tc_env {
    int64_t t_ns;
    bool running;    /* false: every valid command is rejected with TC_REJ_SIM_STATE */
    bool queue_full; /* true: every valid command is rejected with TC_REJ_QUEUE_FULL */
    bool pus;        /* PUS services on: TC[17,1] is a command too (handler are_you_alive) */
};

/* An accepted command, for routing: target "tmtc" goes to tc_execute_local(), any other target to
 * that model's command() with handler resolved by name (kernel/model.h struct model_cmd: handler
 * index, value, raw, mnemonic). */
struct tc_cmd {
    int def; /* index in the TC database */
    char mnemonic[TMDB_NAME_MAX];
    char target[TCDB_TARGET_MAX];
    char handler[TCDB_HANDLER_MAX];
    uint16_t opcode;
    uint16_t seq;
    uint32_t raw;
    double value; /* calibrated data word */
    bool critical;
    uint8_t ack;       /* PUS acknowledgement flags asked for (0 without a secondary header) */
    uint8_t req_id[4]; /* the request ID of its service 1 reports: packet ID, sequence control */
};

void tc_state_init(struct tc_state *st);

/* Decodes and validates one packet of len bytes. Returns TC_ACCEPTED with *out filled, or the
 * reject reason; either way the counters and the last-command fields are updated. An ARM that is
 * accepted arms its target at once (it needs no execution). */
enum tc_reject tc_process(struct tc_state *st, const struct tcdb *db, const uint8_t *buf,
                          size_t len, const struct tc_env *env, struct tc_cmd *out);

/* Raw packet encoding: returns the length (TC_PKT_LEN, or TC_PKT_LEN_NOSEC without the PUS
 * header) or 0 when outlen is too small. */
size_t tc_encode(uint16_t apid, uint16_t seq, bool pus, uint16_t opcode, uint32_t data,
                 uint8_t *out, size_t outlen);

/* Builds the packet for MNEMONIC with VALUE (a state name, a number in engineering units, or
 * NULL/"" for none). Returns its length, or 0 with a reason in err. */
size_t tc_build_packet(const struct tcdb *db, const char *mnemonic, const char *value, uint16_t seq,
                       uint8_t *out, size_t outlen, char *err, size_t errlen);

#define TC_MNEMONIC_17_1 "PUS_ARE_YOU_ALIVE" /* the TC[17,1] of a spacecraft with PUS services */

/* The handlers of target "tmtc" (for the loader) and their execution. */
bool tc_local_handler_known(const char *handler);
const char *tc_local_handler_list(void);
struct tm_state;
/* Executes an accepted command of target "tmtc": noop, arm (already done at acceptance),
 * dwell_on (data = parameter number), dwell_off, tm_mode (0 normal, 1 dwell), cnt_reset (TC
 * counters), frame_reset (minor frame ID and frame counter). Returns 0, or -1 with why. */
int tc_execute_local(struct tc_state *tc, struct tm_state *tm, const struct tmdb *tmdb,
                     const struct tc_cmd *cmd, char *why, size_t whylen);

/* Pool entries of the verification points: TC.ACC_COUNT, TC.REJ_COUNT, TC.LAST_OPCODE,
 * TC.LAST_DATA, TC.LAST_REJECT, TC.ARMED. */
struct tc_pool_ids {
    pool_id acc, rej, last_opcode, last_data, last_reject, armed;
};
int tc_pool_define(struct pool *pool, struct tc_pool_ids *ids, char *err, size_t errlen);
void tc_publish(const struct tc_state *st, struct pool *pool, const struct tc_pool_ids *ids,
                int64_t t_ns);

#endif

/* The Packet Utilisation Standard services a spacecraft offers when its link profile says
 * `pus: true` (ECSS-E-ST-70-41C, the PUS-C packet formats): the TM secondary header, and the
 * reports of service 1 (request verification), 3 (housekeeping), 5 (event reporting),
 * 9 (time management) and 17 (test). The reports travel on the telecommand APID, the application
 * process that executes the requests. Pure packet building; the state is plain data.
 * Formats and codes: docs/link.md section 5. */
#ifndef ARTSS_LK_PUS_H
#define ARTSS_LK_PUS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "tmtc/ccsds.h"

#define LK_PUS_TM_SEC                                                                              \
    13 /* version/time status, type, subtype, message counter, destination,                        \
          CUC time (4 + 2) */
#define LK_PUS_TM_HDR     (CCSDS_PRIMARY_LEN + LK_PUS_TM_SEC)
#define LK_PUS_TM_MAX     1024
#define LK_PUS_DEST       1 /* destination ID of every report: the ground (source ID 1) */
#define LK_PUS_REQ_ID_LEN 4 /* a request's packet ID and sequence control */
/* Service 5 event IDs: below this, a limit transition (the TM parameter number); from it, one of
 * the spacecraft's own events (this plus the model's place in the spacecraft's models: list). */
#define LK_PUS_EVENT_MODEL    0x8000u
#define LK_PUS_EVENT_TEXT_MAX 199 /* octets of such an event's text, after its length octet */

/* Failure codes of TM[1,2] are the telecommand reject reasons (docs/tmtc.md); of TM[1,8]: */
#define LK_PUS_FAIL_EXECUTION 100 /* the target refused to execute (see the event log) */

/* Acknowledgement flags of a TC secondary header (PUS-C: bit 3 acceptance ... bit 0 completion). */
#define LK_PUS_ACK_ACCEPT   8u
#define LK_PUS_ACK_START    4u
#define LK_PUS_ACK_PROGRESS 2u
#define LK_PUS_ACK_COMPLETE 1u

enum lk_pus_kind {
    LK_PUS_1_1,
    LK_PUS_1_2,
    LK_PUS_1_3,
    LK_PUS_1_4,
    LK_PUS_1_5,
    LK_PUS_1_6,
    LK_PUS_1_7,
    LK_PUS_1_8,
    LK_PUS_3_25,
    LK_PUS_5_1,
    LK_PUS_5_2,
    LK_PUS_5_3,
    LK_PUS_9_2,
    LK_PUS_17_2,
    LK_PUS_KINDS
};

struct lk_pus {
    uint16_t apid;
    uint16_t seq;                   /* source sequence count of the APID */
    uint16_t counter[LK_PUS_KINDS]; /* message type counters (one destination) */
    uint64_t sent[LK_PUS_KINDS];
};

void lk_pus_init(struct lk_pus *p, uint16_t apid);
void lk_pus_kind(enum lk_pus_kind k, uint8_t *service, uint8_t *subtype);
/* A report of kind k time-tagged t with n octets of data. Returns its length, or 0 when it does
 * not fit out (LK_PUS_TM_MAX always does for the reports built here). */
size_t lk_pus_report(struct lk_pus *p, enum lk_pus_kind k, struct ccsds_cuc t, const uint8_t *data,
                     size_t n, uint8_t *out, size_t outlen);
/* Service 1 data: the request ID (first 4 octets of the TC), then for failures the 16-bit code,
 * for progress the step number (8 bits). */
size_t lk_pus_verification(uint8_t *out, const uint8_t req_id[LK_PUS_REQ_ID_LEN], bool failure,
                           uint16_t code, bool progress, uint8_t step);

/* TC[17,1] are-you-alive: 6 + 5 + 2 octets, no application data. */
#define LK_PUS_TC_17_1_LEN 13

#endif

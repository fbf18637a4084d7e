/* The TM/TC service of a spacecraft instance: loads the spacecraft's databases, binds them to the
 * pool, and on the simulation thread builds a minor frame every 2 s and dwell packets every 0.25 s
 * into an outgoing packet ring, checks limits, and executes accepted telecommands on the next
 * 250 ms subsystem tick by routing them to the model that owns them. The ring is read by the TTC
 * link on the I/O thread; packets from the link and from `tc` in the control language enter
 * through tms_submit(), the same path for both. All calls with the simulator lock held. */
#ifndef ARTSS_TMS_H
#define ARTSS_TMS_H

#include <stdbool.h>
#include <stdint.h>

#include "link/lk_link.h"
#include "link/lk_pus.h"
#include "tmtc/tc.h"
#include "tmtc/tcdb.h"
#include "tmtc/tm.h"
#include "tmtc/tmdb.h"

struct sim_core;
struct evlog;
struct model_setup;

#define TMS_RING    1024        /* packets kept for the link: 34 minutes of frames in real time */
#define TMS_QUEUE   64          /* accepted commands waiting for the next subsystem tick */
#define TMS_EXEC_NS 250000000LL /* queued commands execute on these boundaries (250 ms) */
#define TMS_PKT_MAX TM_PKT_FRAME_LEN
#define TMS_FRING   512 /* TM transfer frames kept for the link (ccsds profile) */

struct tms_packet {
    uint64_t seq; /* 1, 2, 3 ... over the life of the instance */
    uint16_t len;
    uint8_t data[TMS_PKT_MAX];
};

/* A tagged command (tms_tag_last) that was accepted but not executed. */
struct tms_refusal {
    uint32_t tag;
    char why[200];
};

struct tms_frame {
    uint64_t seq;
    uint16_t len;
    uint8_t data[LK_TMF_MAX];
};

/* Pool entries of the link counters (LINK.*). */
struct tms_link_ids {
    pool_id cltu_ok, cltu_rej, frame_ok, frame_rej, last_reject, farm_state, farm_vr, skipped;
};

struct tms {
    struct tmdb *tmdb; /* constant after start-up */
    struct tcdb *tcdb;
    struct tm_fmt fmt;
    struct tm_pool_ids tmi;
    struct tc_pool_ids tci;
    struct tms_link_ids lki;
    pool_id anom[4];     /* LINK.ANOM_* of the link model, -1 without it */
    int64_t tai_1958_ns; /* TAI nanoseconds from 1958-01-01 to the scenario epoch (CUC time) */
    /* State (plain data). */
    struct lk_link link; /* the profile, and in the ccsds profile the spacecraft's link end */
    struct lk_pus pus;   /* PUS report counters (profile option pus) */
    struct tm_state tm;
    struct tc_state tc;
    int nqueue;
    struct tc_cmd queue[TMS_QUEUE];
    char queue_user[TMS_QUEUE][16];
    /* Tags of the queued commands (0: none) and the refusals of tagged ones not yet taken: how
     * an event file learns that a command it sent was refused by its target. Not in snapshots
     * (a restore forgets them: tms_forget_tags). */
    uint32_t queue_tag[TMS_QUEUE];
    int nrefused;
    struct tms_refusal refused[TMS_QUEUE];
    uint64_t next_seq;
    uint64_t ev_seen; /* the last event-log entry looked at for service 5 (not in snapshots) */
    /* A spacecraft restarted alone (`init NAME:`) is brought up to the fleet's time before it
     * joins: the packets and frames it made meanwhile (up to these sequence numbers) are past
     * and never read by a link. 0: none. */
    uint64_t floor_seq, floor_fseq;
    struct tms_packet ring[TMS_RING];
    /* ccsds profile: frames for the link, and whether any went out this subsystem tick. */
    struct tms_frame *fring;
    uint64_t next_fseq;
    uint64_t fseq_at_subtick;
    bool put_this_tick[LK_VC_N]; /* by VCID */
    double anom_taken[4];
    uint16_t apid_offset; /* a fleet member's (tms_identity); constant after start-up */
};

/* Loads <spacecraft_dir>/tm.yaml, tc.yaml and the link profile (link.yaml, or link-VARIANT.yaml;
 * lk_profile_load). Returns 0 with *out NULL when the spacecraft has neither database (no
 * telemetry link), 0 with *out set, or -1 with "file:line: field: reason". */
int tms_load(const char *spacecraft_dir, const char *link_variant, struct tms **out, char *err,
             size_t errlen);
void tms_free(struct tms *t);
/* A fleet member's identity on the link, by which a shared TTC port tells it apart: its own
 * spacecraft id in place of the link profile's (when has_scid), and an offset added to every APID
 * it uses (TM minor frames, dwell, telecommands and PUS reports). Between tms_load and tms_bind.
 * 0, or -1 when an APID would leave its 11 bits. */
int tms_identity(struct tms *t, bool has_scid, uint16_t scid, uint16_t apid_offset, char *err,
                 size_t errlen);
/* The APIDs the spacecraft's packets carry, into out; returns how many (2 or 3). */
int tms_apids(const struct tms *t, uint16_t out[3]);
/* Declares the TM.* and TC.* pool entries (during model setup, before inputs are bound). */
int tms_define(struct tms *t, struct model_setup *s);
/* Checks the databases against the finished pool and the models' command handlers, binds. */
int tms_bind(struct tms *t, const struct sim_core *c, char *err, size_t errlen);

/* Per tick, after the models: executes queued commands at 250 ms boundaries, emits packets. */
void tms_tick(struct tms *t, struct sim_core *c, struct evlog *log);

/* A telecommand packet from the link or the control language. Returns the reject reason
 * (TC_ACCEPTED = queued for the next subsystem tick); *cmd gets the decoded command. */
enum tc_reject tms_submit(struct tms *t, struct sim_core *c, bool running, const uint8_t *pkt,
                          size_t len, const char *user, struct evlog *log, struct tc_cmd *cmd);

/* The CUC time code of simulation time t_ns: integer arithmetic from the epoch, fine part
 * rounded down. */
struct ccsds_cuc tms_cuc(const struct tms *t, int64_t t_ns);

/* Free places in the queue of the next subsystem tick: a link that can hold its input back (TCP)
 * waits while this is 0 rather than have commands refused. */
int tms_queue_room(const struct tms *t);

/* TM parameters out of their limits now (soft or hard): the spacecraft's alarms (`status`, `sc`
 * and the console's fleet feed count them the same way). */
int tms_alarms(const struct tms *t);
/* After a restart (`init NAME:`): what was made so far is never read (floor_seq, floor_fseq). */
void tms_restart_floor(struct tms *t);

/* ccsds profile: the information octets of one CLTU (lk_cltu_rx) from the link. Every TC frame
 * in it is checked, goes through the FARM, and each packet of an accepted frame through
 * tms_submit. Refusals are counted in LINK.* and logged with their reason. */
void tms_submit_cltu(struct tms *t, struct sim_core *c, bool running, const uint8_t *info, size_t n,
                     const char *user, struct evlog *log);
/* A CLTU the link receiver abandoned (ev: lk_cltu_ev), and octets a TC stream skipped while
 * hunting: counted and logged. */
void tms_link_cltu_lost(struct tms *t, struct sim_core *c, int ev, const char *user,
                        struct evlog *log);
void tms_link_skipped(struct tms *t, struct sim_core *c, uint64_t n);

/* `tc MNEMONIC [VALUE]`: builds the packet from the database and submits it like one from the
 * link. Returns the reject reason; err explains a packet that could not even be built (-1). */
int tms_tc_by_name(struct tms *t, struct sim_core *c, bool running, const char *mnemonic,
                   const char *value, const char *user, struct evlog *log, struct tc_cmd *cmd,
                   char *err, size_t errlen);
/* Tags the command queued last (after tms_submit or tms_tc_by_name accepted it). */
void tms_tag_last(struct tms *t, uint32_t tag);
/* Moves the refusals of tagged commands since the last call into out (room for TMS_QUEUE);
 * returns how many. */
int tms_take_refusals(struct tms *t, struct tms_refusal *out);
void tms_forget_tags(struct tms *t);
/* `dwell PARAM...|off`: replaces the dwell selection (an instructor action, not a telecommand). */
int tms_dwell_select(struct tms *t, const char *const *names, int n, char *err, size_t errlen);

/* Copies packets with seq > after into the caller's hands: calls fn for each, oldest first, and
 * returns the last seq given (or after). *lost counts packets already overwritten. */
uint64_t tms_read(const struct tms *t, uint64_t after, uint64_t *lost,
                  void (*fn)(void *ctx, const uint8_t *p, size_t n), void *ctx);
/* The same for the TM transfer frames of the ccsds profile (none in the packet profile). */
uint64_t tms_read_frames(const struct tms *t, uint64_t after, uint64_t *lost,
                         void (*fn)(void *ctx, const uint8_t *p, size_t n), void *ctx);

#endif

/* The recorder's journal: the sample and packet rings and the last events, memory-mapped from a
 * file beside the database (FILE.ring, MAP_SHARED), so that what the simulation thread has copied
 * survives a kill -9 of the process in the kernel's page cache. The writer keeps a durable position
 * per ring: everything before it is committed in the database; crash recovery (rec_recover) takes
 * what lies between the durable position and the head, and the events the database lacks. While a
 * recording runs its process holds a write lock on the file, which ends with the process however it
 * ends. */
#ifndef ARTSS_REC_JOURNAL_H
#define ARTSS_REC_JOURNAL_H

#include <stdatomic.h>
#include <stddef.h>
#include <stdint.h>

#include "kernel/evlog.h"
#include "tmtc/tms.h"

#define REC_JMAGIC "ARTSSJNL"
#define REC_JVERSION                                                                               \
    3u /* 2: units up to REC_UNIT_MAX (TM frames behind their marker); 3: events                   \
        */
#define REC_SAMPLES                                                                                \
    (1u << 18) /* 6 MB: about 46 s of every entry of the default pool at its rate                  \
                */
#define REC_PACKETS 1024u
/* The last events, overwritten in turn (no durable position: the writer commits events from the
 * log itself at every pass, at most REC_PASS_NS + REC_PACE_NS of wall time apart, and recovery
 * takes those above the database's last seq). 4096 is the log's own ring (EVLOG_RING). */
#define REC_EVENTS_KEPT 4096u
/* The longest TM unit the link sends: a minor frame packet, or in the ccsds profile a CADU as the
 * TCP port sends it (sync marker, longest frame, Reed-Solomon check symbols). */
#define REC_UNIT_MAX LK_CADU_MAX

struct rec_jsample {
    int64_t t_ns;
    int32_t param;
    int32_t valid;
    double eng;
};

struct rec_jpacket {
    int64_t t_ns;
    uint64_t seq;
    uint32_t len;
    uint8_t data[REC_UNIT_MAX];
};

/* An event as the log has it. seq is stored last (release) and is 0 while the slot is written:
 * a slot a kill interrupted reads as empty or as its previous event, which the database has. */
struct rec_jevent {
    _Atomic uint64_t seq;
    int64_t sim_ns, wall_ns;
    int32_t sev;
    char source[EVLOG_SRC_MAX], user[EVLOG_SRC_MAX], text[EVLOG_TEXT_MAX];
};

/* At the start of the file; the rings follow at the offsets given. */
struct rec_jhdr {
    char magic[8];
    uint32_t version, nparams;
    uint64_t s_cap, p_cap, s_off, p_off, file_bytes;
    uint32_t sample_bytes, packet_bytes;
    uint64_t e_cap, e_off;
    uint32_t event_bytes;
    /* The producer's heads and the writer's durable positions, each pair on its own cache line
     * (sharing one would bounce it between the cores on every tick). */
    _Alignas(64) _Atomic uint64_t s_head, p_head;
    _Alignas(64) _Atomic uint64_t s_dur, p_dur;
};

struct rec_journal {
    char path[1100];
    int fd;
    size_t bytes;
    struct rec_jhdr *hdr;
    struct rec_jsample *samples;
    struct rec_jpacket *packets;
    struct rec_jevent *events;
};

/* Creates DB_PATH.ring (which must not exist), maps and locks it. */
int rec_journal_create(struct rec_journal *j, const char *db_path, int32_t nparams, char *err,
                       size_t errlen);
/* Opens an existing journal of DB_PATH after a crash: 0 with it mapped, 1 when there is none,
 * -1 with the reason (locked by a running recording, damaged). */
int rec_journal_open(struct rec_journal *j, const char *db_path, char *err, size_t errlen);
void rec_journal_close(struct rec_journal *j);
/* Removes the file, then closes. */
void rec_journal_remove(struct rec_journal *j);
/* Copies E into the event ring (the log's tap: under the log's lock, one writer at a time). */
void rec_journal_event(struct rec_journal *j, const struct ev_entry *e);

#endif

/* artss-tmdump's decoder: consumes a byte stream of TM packets, checks every header, CRC, sync
 * word, frame ID, counter and sequence count, and prints engineering values. */
#ifndef ARTSS_TMDUMP_DUMP_H
#define ARTSS_TMDUMP_DUMP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "tmtc/tm.h"
#include "tmtc/tmdb.h"

#define DUMP_BUF 8192

struct dump {
    const struct tmdb *db;
    FILE *out;
    bool major;                      /* print whole major frames instead of every minor frame */
    bool raw;                        /* print raw counts beside engineering values */
    bool quiet;                      /* only problems and the summary */
    int pus_apid;                    /* APID of the PUS reports (link profile pus), -1 none */
    uint16_t apid_frame, apid_dwell; /* this spacecraft's (a fleet member's apid_offset added) */
    bool shared; /* a shared port: well-formed packets of other APIDs are other spacecraft's */
    uint8_t buf[DUMP_BUF];
    size_t len;      /* bytes in buf */
    uint64_t offset; /* stream offset of buf[0] */
    /* Continuity. */
    bool have_seq[2], have_frame;
    uint16_t last_seq[2], last_counter;
    uint8_t last_id;
    /* Major frame assembly: frames 0..k of the current major frame, contiguous. */
    uint8_t frames[TM_MINOR_FRAMES][TM_FRAME_WORDS];
    int next_major_id; /* the ID expected next in the major frame being assembled, -1 none */
    double major_t;
    /* Counts for the summary. */
    uint64_t packets, frame_pkts, dwell_pkts, pus_pkts, bad, gaps, missing, skipped_bytes, majors;
    uint64_t other_pkts; /* shared port: packets of other spacecraft, skipped */
};

void dump_init(struct dump *d, const struct tmdb *db, FILE *out);
/* Feeds n bytes; decodes every complete packet. */
void dump_feed(struct dump *d, const uint8_t *data, size_t n);
/* End of stream: reports a trailing partial packet. */
void dump_finish(struct dump *d);
void dump_summary(const struct dump *d);

#endif

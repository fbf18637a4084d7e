/* The link profile of a spacecraft (data/spacecraft/<name>/link.yaml, or link-<variant>.yaml when
 * the scenario names a variant): which link the TTC ports speak and its parameters. Profile
 * `packet` is the paper's: CCSDS space packets back to back, one minor frame each; profile `ccsds`
 * carries them in TM transfer frames (CCSDS 132.0-B) behind the attached sync marker, and takes
 * telecommands as CLTUs holding TC transfer frames under COP-1 (CCSDS 231.0-B, 232.0-B, 232.1-B).
 * Format: docs/link.md. */
#ifndef ARTSS_LK_PROFILE_H
#define ARTSS_LK_PROFILE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

enum lk_kind { LK_PROFILE_PACKET = 0, LK_PROFILE_CCSDS = 1 };

#define LK_TMF_MIN     32   /* shortest TM frame the profile accepts, octets */
#define LK_TMF_MAX     2048 /* CCSDS 132.0-B maximum */
#define LK_TCF_MAX     1024 /* CCSDS 232.0-B maximum */
#define LK_VARIANT_MAX 32

struct lk_profile {
    enum lk_kind kind;
    char path[700]; /* the file it came from, "" for the built-in packet profile */
    uint16_t scid;  /* spacecraft identifier, 10 bits, TM and TC */
    /* TM transfer frames. */
    uint16_t tm_frame_len; /* octets, header to FECF */
    bool tm_ocf;           /* operational control field carrying the CLCW */
    bool tm_fecf;          /* frame error control field (CRC-16) */
    bool tm_randomise;     /* on the TCP stream (131.0-B pseudo-randomiser) */
    uint16_t tm_rs_depth; /* Reed-Solomon (255,223) interleaving depth on the TCP stream, 0: none */
    uint8_t vc_hk, vc_dwell, vc_pus, vc_idle; /* minor frames, dwell, PUS reports, idle */
    uint16_t idle_ms; /* an idle frame when no other frame went out for this long (250 ms steps) */
    /* TC transfer frames and COP-1. */
    uint8_t tc_vc; /* the virtual channel the FARM serves */
    bool tc_segment_header;
    bool tc_fecf;
    bool tc_randomise;     /* CLTU information randomised (231.0-B) */
    uint16_t tc_frame_max; /* longest TC frame accepted, octets */
    uint8_t farm_window;   /* FARM-1 sliding window width W, even, 2..254 */
    /* PUS services 1, 3, 5, 9 and 17 (either profile). */
    bool pus;
    uint16_t pus_time_every; /* a TM[9,2] time report every this many minor frames */
};

/* The built-in packet profile (what a spacecraft without link.yaml gets). */
void lk_profile_default(struct lk_profile *p);

/* Loads <dir>/link.yaml, or <dir>/link-<variant>.yaml when variant is neither NULL nor "". A
 * missing link.yaml gives the packet profile; a missing variant file is an error. Returns 0, or -1
 * with "file:line: field: reason". */
int lk_profile_load(const char *dir, const char *variant, struct lk_profile *p, char *err,
                    size_t errlen);

/* Octets of packet data a TM frame of this profile carries. */
size_t lk_profile_tm_data_len(const struct lk_profile *p);
const char *lk_kind_name(enum lk_kind k);

#endif

/* Finding telecommand packets in a byte stream (the packet profile's TC port): in step, each packet
 * is framed by its primary header's length field; once a packet proves the framing wrong (its
 * length or CRC does not check), the stream is out of step and the synchroniser hunts, one octet
 * at a time, for the next octets that form a whole valid packet of this spacecraft, or of one
 * sharing the port (plausible header and a correct CRC), and is in step again from there.
 * docs/tmtc.md section 9. */
#ifndef ARTSS_LK_PKTSYNC_H
#define ARTSS_LK_PKTSYNC_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

struct lk_pktsync {
    uint16_t apid;     /* the spacecraft's TC APID */
    uint8_t more[256]; /* further APIDs (bit set) of the spacecraft sharing the port */
    bool hunting;
    uint64_t skipped;      /* octets skipped while hunting, in total */
    uint64_t hunt_skipped; /* in the current hunt */
};

enum lk_ps_ev {
    LK_PS_NEED,   /* wait for more octets */
    LK_PS_PACKET, /* *len octets at the head are a packet: submit them */
    LK_PS_SKIP,   /* hunting: drop *len octets */
};

void lk_pktsync_init(struct lk_pktsync *s, uint16_t apid);
/* A shared port: packets of APID are telecommands of another spacecraft on it, and as good a
 * place to be in step again. */
void lk_pktsync_add(struct lk_pktsync *s, uint16_t apid);
/* Looks at the n octets at the head of the stream. */
enum lk_ps_ev lk_pktsync_next(struct lk_pktsync *s, const uint8_t *b, size_t n, size_t *len);
/* The packet just given was rejected for its framing (length or CRC): start hunting at its next
 * octet; the caller drops one octet instead of the packet. */
void lk_pktsync_lost(struct lk_pktsync *s);

#endif

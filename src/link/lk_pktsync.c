/* TC packet stream synchronisation (see lk_pktsync.h). */
#include "link/lk_pktsync.h"

#include "tmtc/ccsds.h"
#include "tmtc/tc.h"

void lk_pktsync_init(struct lk_pktsync *s, uint16_t apid)
{
    *s = (struct lk_pktsync){.apid = apid};
}

void lk_pktsync_add(struct lk_pktsync *s, uint16_t apid)
{
    s->more[(apid & 0x7FFu) >> 3] = (uint8_t)(s->more[(apid & 0x7FFu) >> 3] | (1u << (apid & 7u)));
}

static bool known(const struct lk_pktsync *s, uint16_t apid)
{
    return apid == s->apid || (s->more[(apid & 0x7FFu) >> 3] & (1u << (apid & 7u))) != 0;
}

/* A header that could start one of this spacecraft's telecommands. */
static bool plausible(const struct lk_pktsync *s, const struct ccsds_hdr *h)
{
    size_t total = ccsds_total_len(h);
    return h->version == 0 && h->type == 1 && known(s, h->apid) && h->seq_flags == 3 &&
           total == (h->sec_hdr ? TC_PKT_LEN : TC_PKT_LEN_NOSEC);
}

enum lk_ps_ev lk_pktsync_next(struct lk_pktsync *s, const uint8_t *b, size_t n, size_t *len)
{
    if (n < CCSDS_PRIMARY_LEN)
        return LK_PS_NEED;
    struct ccsds_hdr h;
    ccsds_hdr_get(b, &h);
    size_t total = ccsds_total_len(&h);
    if (!s->hunting) {
        /* A length no telecommand has is still handed over (at most a longest packet's worth),
         * so that it is counted and rejected with its reason; the caller then hunts. */
        size_t want = total < TC_PKT_LEN ? total : TC_PKT_LEN;
        if (n < want)
            return LK_PS_NEED;
        *len = want;
        return LK_PS_PACKET;
    }
    if (plausible(s, &h)) {
        if (n < total)
            return LK_PS_NEED;
        if (ccsds_crc16(b, total - 2, 0xFFFF) == ccsds_get16(b + total - 2)) {
            s->hunting = false;
            *len = total;
            return LK_PS_PACKET;
        }
    }
    *len = 1;
    s->skipped++;
    s->hunt_skipped++;
    return LK_PS_SKIP;
}

void lk_pktsync_lost(struct lk_pktsync *s)
{
    s->hunting = true;
    s->hunt_skipped = 0;
}

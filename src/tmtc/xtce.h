/* XTCE 1.2 export of the TM and TC databases (OMG XTCE, namespace
 * http://www.omg.org/spec/XTCE/20180204), so that a ground system such as Yamcs can decode the
 * simulator's telemetry and build its telecommands. What maps to what: docs/tmtc.md. */
#ifndef ARTSS_XTCE_H
#define ARTSS_XTCE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "link/lk_profile.h"
#include "tmtc/tcdb.h"
#include "tmtc/tmdb.h"

/* A fleet member the document is for (docs/fleet.md): its name and the offset of its APIDs. Its
 * own spacecraft id is the link profile's scid and its telecommand APID the tcdb's apid, as
 * tms_identity sets them; the export moves the TM frame and dwell APIDs by the offset. */
struct xtce_member {
    const char *name;
    uint16_t apid_offset;
};

/* Writes one SpaceSystem document to out. tc may be NULL (telemetry only); link, when given, adds
 * the link profile's settings as AncillaryData; member, when given, names the fleet member and
 * moves its APIDs (NULL: the spacecraft data as shipped). Returns 0, or -1 with a reason when
 * writing fails. */
int xtce_export(const struct tmdb *tm, const struct tcdb *tc, const struct lk_profile *link,
                const struct xtce_member *member, FILE *out, char *err, size_t errlen);
int xtce_export_file(const struct tmdb *tm, const struct tcdb *tc, const struct lk_profile *link,
                     const struct xtce_member *member, const char *path, char *err, size_t errlen);

#endif

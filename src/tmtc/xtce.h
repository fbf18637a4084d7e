/* XTCE 1.2 export of the TM and TC databases (OMG XTCE, namespace
 * http://www.omg.org/spec/XTCE/20180204), so that a ground system such as Yamcs can decode the
 * simulator's telemetry and build its telecommands. What maps to what: docs/tmtc.md. */
#ifndef ARTSS_XTCE_H
#define ARTSS_XTCE_H

#include <stddef.h>
#include <stdio.h>

#include "link/lk_profile.h"
#include "tmtc/tcdb.h"
#include "tmtc/tmdb.h"

/* Writes one SpaceSystem document to out. tc may be NULL (telemetry only); link, when given, adds
 * the link profile's settings as AncillaryData. Returns 0, or -1 with a reason when writing
 * fails. */
int xtce_export(const struct tmdb *tm, const struct tcdb *tc, const struct lk_profile *link,
                FILE *out, char *err, size_t errlen);
int xtce_export_file(const struct tmdb *tm, const struct tcdb *tc, const struct lk_profile *link,
                     const char *path, char *err, size_t errlen);

#endif

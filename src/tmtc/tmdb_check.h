/* Internal to the TM database loader: the semantic checks that run after conversion. */
#ifndef ARTSS_TMDB_CHECK_H
#define ARTSS_TMDB_CHECK_H

#include <stddef.h>

#include "tmtc/tmdb.h"

/* Names, positions, overlaps, calibrations and limits of a converted database (tmdb.h). */
int tmdb_check(const struct tmdb *db, char *err, size_t errlen);

#endif

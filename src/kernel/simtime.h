/* Simulation time. The kernel counts integer nanoseconds of SI time from the scenario epoch, so
 * rates never drift; this module turns that count into the astronomical time scales with ERFA:
 * TAI (the count is TAI-uniform), UTC (leap seconds included), TT, and UT1 (from UT1-UTC). */
#ifndef ARTSS_SIMTIME_H
#define ARTSS_SIMTIME_H

#include <stddef.h>
#include <stdint.h>

struct simtime_epoch {
    double tai1, tai2; /* the epoch in TAI as a two-part Julian date (tai1 holds the whole days) */
    double dut1_s;     /* UT1-UTC in seconds, from the scenario */
};

/* Parses an ISO 8601 UTC date-time ("2027-03-20T12:00:00Z", fractional seconds allowed, a
 * second of 60 allowed on a leap-second day) and sets the epoch. Returns 0, or -1 with a reason. */
int simtime_parse_utc(const char *iso, double dut1_s, struct simtime_epoch *ep, char *err,
                      size_t errlen);

/* The time scales at t_ns after the epoch, as two-part Julian dates. */
void simtime_tai(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2);
void simtime_tt(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2);
int simtime_utc(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2);
int simtime_ut1(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2);

/* Writes t_ns as ISO 8601 UTC with milliseconds ("2027-03-20T12:00:00.000Z"). Returns 0 or -1. */
int simtime_format_utc(const struct simtime_epoch *ep, int64_t t_ns, char *buf, size_t len);

/* Simulation time (ns from epoch) of an ISO 8601 UTC instant, for absolute time tags. */
int simtime_from_utc(const struct simtime_epoch *ep, const char *iso, int64_t *t_ns, char *err,
                     size_t errlen);

/* TAI-UTC in seconds at t_ns (ERFA's leap-second table). */
double simtime_tai_utc(const struct simtime_epoch *ep, int64_t t_ns);

#endif

/* Simulation time scales through ERFA: parsing and formatting UTC, and TAI/TT/UT1 from the count.
 */
#include "kernel/simtime.h"

#include <erfa.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define NS_PER_DAY 86400e9

/* Reads "YYYY-MM-DDThh:mm:ss[.fff][Z]" into calendar fields. */
static int parse_iso(const char *iso, int *y, int *mo, int *d, int *h, int *mi, double *s)
{
    int n = 0;
    if (sscanf(iso, "%4d-%2d-%2dT%2d:%2d:%lf%n", y, mo, d, h, mi, s, &n) != 6)
        return -1;
    const char *rest = iso + n;
    if (strcmp(rest, "Z") != 0 && strcmp(rest, "") != 0 && strcmp(rest, "+00:00") != 0)
        return -1;
    return 0;
}

static int utc_to_tai(const char *iso, double *tai1, double *tai2, char *err, size_t errlen)
{
    int y, mo, d, h, mi;
    double s, u1, u2;
    if (parse_iso(iso, &y, &mo, &d, &h, &mi, &s) != 0) {
        snprintf(err, errlen, "'%s' is not an ISO 8601 UTC time like 2027-03-20T12:00:00Z", iso);
        return -1;
    }
    int st = eraDtf2d("UTC", y, mo, d, h, mi, s, &u1, &u2);
    if (st >= 2) { /* ERFA: the time is past the end of that (non-leap-second) day */
        snprintf(err, errlen, "'%s': that day has no leap second, so its last second is 59", iso);
        return -1;
    }
    if (st < 0) {
        snprintf(err, errlen, "'%s' is not a valid UTC date and time (%s)", iso,
                 st == -1   ? "bad year"
                 : st == -2 ? "bad month"
                 : st == -3 ? "bad day"
                 : st == -4 ? "bad hour"
                 : st == -5 ? "bad minute"
                            : "bad second");
        return -1;
    }
    if (eraUtctai(u1, u2, tai1, tai2) < 0) {
        snprintf(err, errlen, "'%s': cannot convert to TAI", iso);
        return -1;
    }
    return 0;
}

int simtime_parse_utc(const char *iso, double dut1_s, struct simtime_epoch *ep, char *err,
                      size_t errlen)
{
    double a, b;
    if (utc_to_tai(iso, &a, &b, err, errlen) != 0)
        return -1;
    /* Keep whole days in tai1 so that adding small offsets to tai2 keeps full precision. */
    double whole = floor(a + b);
    ep->tai1 = whole;
    ep->tai2 = (a - whole) + b;
    ep->dut1_s = dut1_s;
    return 0;
}

void simtime_tai(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2)
{
    int64_t days = t_ns / (int64_t)NS_PER_DAY;
    int64_t rem = t_ns % (int64_t)NS_PER_DAY;
    *d1 = ep->tai1 + (double)days;
    *d2 = ep->tai2 + (double)rem / NS_PER_DAY;
}

void simtime_tt(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2)
{
    double a, b;
    simtime_tai(ep, t_ns, &a, &b);
    eraTaitt(a, b, d1, d2);
}

int simtime_utc(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2)
{
    double a, b;
    simtime_tai(ep, t_ns, &a, &b);
    return eraTaiutc(a, b, d1, d2) < 0 ? -1 : 0;
}

int simtime_ut1(const struct simtime_epoch *ep, int64_t t_ns, double *d1, double *d2)
{
    double u1, u2;
    if (simtime_utc(ep, t_ns, &u1, &u2) != 0)
        return -1;
    return eraUtcut1(u1, u2, ep->dut1_s, d1, d2) < 0 ? -1 : 0;
}

int simtime_format_utc(const struct simtime_epoch *ep, int64_t t_ns, char *buf, size_t len)
{
    double u1, u2;
    int ihmsf[4], y, mo, d;
    if (simtime_utc(ep, t_ns, &u1, &u2) != 0 ||
        eraD2dtf("UTC", 3, u1, u2, &y, &mo, &d, ihmsf) < 0) {
        snprintf(buf, len, "(time out of range)");
        return -1;
    }
    snprintf(buf, len, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", y, mo, d, ihmsf[0], ihmsf[1],
             ihmsf[2], ihmsf[3]);
    return 0;
}

int simtime_from_utc(const struct simtime_epoch *ep, const char *iso, int64_t *t_ns, char *err,
                     size_t errlen)
{
    double a, b;
    if (utc_to_tai(iso, &a, &b, err, errlen) != 0)
        return -1;
    double days = (a - ep->tai1) + (b - ep->tai2);
    *t_ns = (int64_t)llround(days * NS_PER_DAY);
    return 0;
}

double simtime_tai_utc(const struct simtime_epoch *ep, int64_t t_ns)
{
    /* From the calendar date, because a UTC Julian date is stretched on a leap-second day. */
    double u1, u2, dat;
    int y, mo, d, ihmsf[4];
    if (simtime_utc(ep, t_ns, &u1, &u2) != 0 || eraD2dtf("UTC", 9, u1, u2, &y, &mo, &d, ihmsf) < 0)
        return 0.0;
    double fd = (ihmsf[0] * 3600.0 + ihmsf[1] * 60.0 + ihmsf[2] + ihmsf[3] * 1e-9) / 86400.0;
    if (eraDat(y, mo, d, fd > 1.0 ? 1.0 : fd, &dat) < 0)
        return 0.0;
    return dat;
}

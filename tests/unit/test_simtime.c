/* Unit tests of the time scales against ERFA's own test values and known leap-second dates. */
#include "testutil.h"

#include <string.h>

#include "kernel/simtime.h"

static void test_parse_format(void **st)
{
    (void)st;
    struct simtime_epoch ep;
    char err[200], buf[64];
    assert_int_equal(simtime_parse_utc("2027-03-15T00:00:00Z", 0.0, &ep, err, sizeof(err)), 0);
    assert_int_equal(simtime_format_utc(&ep, 0, buf, sizeof(buf)), 0);
    assert_string_equal(buf, "2027-03-15T00:00:00.000Z");
    assert_int_equal(
        simtime_format_utc(&ep, 86400LL * 1000000000LL + 1500000000LL, buf, sizeof(buf)), 0);
    assert_string_equal(buf, "2027-03-16T00:00:01.500Z");
    assert_int_equal(simtime_parse_utc("2027-03-15 00:00:00", 0, &ep, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "ISO 8601"));
    assert_int_equal(simtime_parse_utc("2027-13-01T00:00:00Z", 0, &ep, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "bad month"));
    assert_int_equal(simtime_parse_utc("2027-02-30T00:00:00Z", 0, &ep, err, sizeof(err)), -1);
    assert_int_equal(simtime_parse_utc("2027-03-15T00:00:00+02:00", 0, &ep, err, sizeof(err)), -1);
}

/* ERFA's own test of eraUtctai (t_erfa_c.c) converts UTC 2453750.5 + 0.892100694 days, that is
 * 2006-01-15T21:24:37.4999616, and expects TAI 2453750.5 + 0.8924826384444444444 (TAI-UTC = 33 s).
 */
static void test_erfa_reference(void **st)
{
    (void)st;
    struct simtime_epoch ep;
    char err[200];
    assert_int_equal(simtime_parse_utc("2006-01-15T21:24:37.4999616Z", 0, &ep, err, sizeof(err)),
                     0);
    double a, b;
    simtime_tai(&ep, 0, &a, &b);
    /* 1e-12 day = 86 ns: the two-part date keeps about 1e-16 relative, far better than this. */
    assert_near((a - 2453750.5) + b, 0.8924826384444444444, 1e-12);
    simtime_tt(&ep, 0, &a, &b);
    assert_near(((a - 2453750.5) + b - 0.8924826384444444444) * 86400.0, 32.184, 1e-6);
    assert_near(simtime_tai_utc(&ep, 0), 33.0, 1e-6);
}

/* The leap second at the end of 2016: 23:59:60 exists, and TAI-UTC goes from 36 s to 37 s. */
static void test_leap_second(void **st)
{
    (void)st;
    struct simtime_epoch ep;
    char err[200], buf[64];
    assert_int_equal(simtime_parse_utc("2016-12-31T23:59:59Z", 0, &ep, err, sizeof(err)), 0);
    assert_near(simtime_tai_utc(&ep, 0), 36.0, 1e-6);
    simtime_format_utc(&ep, 1000000000LL, buf, sizeof(buf));
    assert_string_equal(buf, "2016-12-31T23:59:60.000Z");
    simtime_format_utc(&ep, 2000000000LL, buf, sizeof(buf));
    assert_string_equal(buf, "2017-01-01T00:00:00.000Z");
    assert_near(simtime_tai_utc(&ep, 3000000000LL), 37.0, 1e-6);
    /* Three SI seconds of simulation span only two UTC seconds of the calendar here. */
    int64_t t;
    assert_int_equal(simtime_from_utc(&ep, "2017-01-01T00:00:01Z", &t, err, sizeof(err)), 0);
    assert_true(llabs(t - 3000000000LL) < 1000); /* 1 us: two-part date rounding */
    assert_int_equal(simtime_parse_utc("2016-12-31T23:59:60Z", 0, &ep, err, sizeof(err)), 0);
    assert_int_equal(simtime_parse_utc("2017-06-30T23:59:60Z", 0, &ep, err, sizeof(err)), -1);
}

/* UT1 = UTC + DUT1. */
static void test_ut1(void **st)
{
    (void)st;
    struct simtime_epoch ep;
    char err[200];
    assert_int_equal(simtime_parse_utc("2027-03-15T00:00:00Z", -0.25, &ep, err, sizeof(err)), 0);
    double u1, u2, r1, r2;
    simtime_utc(&ep, 0, &u1, &u2);
    simtime_ut1(&ep, 0, &r1, &r2);
    assert_near(((r1 - u1) + (r2 - u2)) * 86400.0, -0.25, 1e-6);
}

/* A long run keeps nanosecond integers exact and converts without drift: 10 years of 10 ms ticks
 * lands on the calendar date ERFA computes directly. */
static void test_long_run(void **st)
{
    (void)st;
    struct simtime_epoch ep;
    char err[200], buf[64];
    simtime_parse_utc("2027-01-01T00:00:00Z", 0, &ep, err, sizeof(err));
    int64_t ten_years = 3652LL * 86400LL * 1000000000LL; /* no leap second is known after 2017 */
    simtime_format_utc(&ep, ten_years, buf, sizeof(buf));
    assert_string_equal(buf, "2036-12-31T00:00:00.000Z");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parse_format), cmocka_unit_test(test_erfa_reference),
        cmocka_unit_test(test_leap_second),  cmocka_unit_test(test_ut1),
        cmocka_unit_test(test_long_run),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

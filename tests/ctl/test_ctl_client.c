/* Unit tests of the control-port client against the scripted server of fake_server.c: replies
 * with N data lines, "ok 0", error replies, asynchronous lines before a reply, replies split
 * across reads, CRLF, the server closing mid-reply or after "* bye", garbage, timeouts, a refused
 * connection, and the HOST:PORT parser. */
#include "testutil.h"

#include <string.h>

#include "ctl/ctl_client.h"
#include "fake_server.h"

#define GREETING "* hello artss 0.1.0 control\n"
#define TIMEOUT  3000 /* ms; generous for a loaded CI machine, never reached when things work */

struct seen {
    char async[8][128];
    int nasync;
    char data[8][128];
    int ndata;
};

static void on_async(void *ctx, const char *line)
{
    struct seen *s = ctx;
    if (s->nasync < 8)
        snprintf(s->async[s->nasync], sizeof(s->async[0]), "%s", line);
    s->nasync++;
}

static void on_data(void *ctx, const char *line)
{
    struct seen *s = ctx;
    if (s->ndata < 8)
        snprintf(s->data[s->ndata], sizeof(s->data[0]), "%s", line);
    s->ndata++;
}

/* One command against a scripted server; returns ctlc_command's value. */
static int exchange(const struct fake_step *steps, int n, const char *line, struct seen *seen,
                    char *err, size_t errlen, int timeout_ms)
{
    struct fake_server f;
    struct ctlc c;
    assert_int_equal(fake_start(&f, GREETING, steps, n), 0);
    char cerr[256];
    if (ctlc_connect(&c, "127.0.0.1", f.port, TIMEOUT, cerr, sizeof(cerr)) != 0)
        fail_msg("connect: %s", cerr);
    memset(seen, 0, sizeof(*seen));
    struct ctlc_handler h = {on_async, on_data, seen};
    int r = ctlc_command(&c, line, &h, timeout_ms, err, errlen);
    ctlc_close(&c);
    fake_join(&f);
    assert_int_equal(f.mismatches, 0);
    return r;
}

static void test_ok_with_data(void **st)
{
    (void)st;
    const struct fake_step steps[] = {{"status", "ok 3\nstate running\nspeed 1\nforced 0\n", 0, 0}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "status", &s, err, sizeof(err), TIMEOUT), 0);
    assert_int_equal(s.ndata, 3);
    assert_string_equal(s.data[0], "state running");
    assert_string_equal(s.data[2], "forced 0");
    assert_int_equal(s.nasync, 1); /* the greeting */
    assert_string_equal(s.async[0], "* hello artss 0.1.0 control");
}

static void test_ok_zero(void **st)
{
    (void)st;
    const struct fake_step steps[] = {{"pause", "ok 0\n", 0, 0}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "pause", &s, err, sizeof(err), TIMEOUT), 0);
    assert_int_equal(s.ndata, 0);
}

static void test_error_reply(void **st)
{
    (void)st;
    const struct fake_step steps[] = {
        {"start", "error: start: no scenario loaded (use init)\n", 0, 0}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "start", &s, err, sizeof(err), TIMEOUT), 1);
    assert_string_equal(err, "start: no scenario loaded (use init)");
    assert_int_equal(s.ndata, 0);
}

static void test_async_before_reply(void **st)
{
    (void)st;
    /* Asynchronous lines before the header; data lines that look asynchronous are still data,
     * because the protocol puts no async line inside the N data lines. CRLF is accepted. */
    const struct fake_step steps[] = {{"log --last 2",
                                       "* event 2026-12-13T10:00:00Z 12.5 info kernel started\r\n"
                                       "* watch 2026-12-13T10:00:01Z A.B=1 deg\n"
                                       "ok 2\r\n* not async: data\nsecond\n",
                                       0, 0}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "log --last 2", &s, err, sizeof(err), TIMEOUT), 0);
    assert_int_equal(s.nasync, 3);
    assert_string_equal(s.async[1], "* event 2026-12-13T10:00:00Z 12.5 info kernel started");
    assert_string_equal(s.async[2], "* watch 2026-12-13T10:00:01Z A.B=1 deg");
    assert_int_equal(s.ndata, 2);
    assert_string_equal(s.data[0], "* not async: data");
    assert_string_equal(s.data[1], "second");
}

static void test_split_reply(void **st)
{
    (void)st;
    const struct fake_step steps[] = {
        {"get A.B C.D", "ok 2\nA.B 1.", 0, 0},
        {NULL, "5 deg\nC.D", 60, 0},
        {NULL, " 2 V\n", 60, 0},
    };
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 3, "get A.B C.D", &s, err, sizeof(err), TIMEOUT), 0);
    assert_int_equal(s.ndata, 2);
    assert_string_equal(s.data[0], "A.B 1.5 deg");
    assert_string_equal(s.data[1], "C.D 2 V");
}

static void test_close_mid_reply(void **st)
{
    (void)st;
    const struct fake_step steps[] = {{"list", "ok 3\nA.B deg\n", 0, true}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "list", &s, err, sizeof(err), TIMEOUT), -1);
    assert_string_equal(err, "the server closed the connection with 2 reply lines still to come");
    assert_int_equal(s.ndata, 1);
}

static void test_close_after_bye(void **st)
{
    (void)st;
    const struct fake_step steps[] = {{"status", "* bye shutdown\n", 0, true}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "status", &s, err, sizeof(err), TIMEOUT), -1);
    assert_string_equal(err, "the server closed the connection (shutdown)");
    assert_int_equal(s.nasync, 2);
}

static void test_not_a_reply(void **st)
{
    (void)st;
    const struct fake_step steps[] = {{"status", "hello there\n", 0, 0}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "status", &s, err, sizeof(err), TIMEOUT), -1);
    assert_string_equal(err, "the server sent something that is not a reply: 'hello there'");
    const struct fake_step bad_n[] = {{"status", "ok -1\n", 0, 0}};
    assert_int_equal(exchange(bad_n, 1, "status", &s, err, sizeof(err), TIMEOUT), -1);
    assert_non_null(strstr(err, "not a reply: 'ok -1'"));
}

static void test_timeout(void **st)
{
    (void)st;
    const struct fake_step steps[] = {{"status", "", 0, 0}}; /* reads, never answers */
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 1, "status", &s, err, sizeof(err), 200), -1);
    assert_string_equal(err, "no reply from the server within the timeout");
}

static void test_overlong_line(void **st)
{
    (void)st;
    char big[CTLC_LINE_MAX + 100];
    memset(big, 'A', sizeof(big) - 1);
    big[sizeof(big) - 1] = '\0';
    const struct fake_step steps[] = {{"status", "ok 1\n", 0, 0}, {NULL, big, 0, 0}};
    struct seen s;
    char err[256];
    assert_int_equal(exchange(steps, 2, "status", &s, err, sizeof(err), TIMEOUT), -1);
    assert_string_equal(err, "the server sent a line longer than 16384 bytes");
}

static void test_two_commands(void **st)
{
    (void)st;
    struct fake_server f;
    struct ctlc c;
    const struct fake_step steps[] = {{"speed 2", "ok 0\n", 0, 0},
                                      {"get A.B", "* event x\nok 1\nA.B 3 deg\n", 0, 0}};
    assert_int_equal(fake_start(&f, GREETING, steps, 2), 0);
    char err[256];
    assert_int_equal(ctlc_connect(&c, "localhost", f.port, TIMEOUT, err, sizeof(err)), 0);
    struct seen s = {0};
    struct ctlc_handler h = {on_async, on_data, &s};
    assert_int_equal(ctlc_command(&c, "speed 2", &h, TIMEOUT, err, sizeof(err)), 0);
    assert_int_equal(ctlc_command(&c, "get A.B", &h, TIMEOUT, err, sizeof(err)), 0);
    assert_int_equal(s.ndata, 1);
    assert_string_equal(s.data[0], "A.B 3 deg");
    assert_int_equal(s.nasync, 2);
    ctlc_close(&c);
    fake_join(&f);
    assert_int_equal(f.ngot, 2);
    assert_string_equal(f.got[1], "get A.B");
    assert_int_equal(f.mismatches, 0);
}

static void test_refused(void **st)
{
    (void)st;
    struct ctlc c;
    char err[256];
    int port = fake_closed_port();
    assert_int_equal(ctlc_connect(&c, "127.0.0.1", port, TIMEOUT, err, sizeof(err)), -1);
    char want[128];
    snprintf(want, sizeof(want), "cannot connect to 127.0.0.1:%d: Connection refused", port);
    assert_string_equal(err, want);
    assert_int_equal(c.fd, -1);
    assert_int_equal(ctlc_send(&c, "status", TIMEOUT, err, sizeof(err)), -1);
    assert_string_equal(err, "not connected");
    assert_int_equal(ctlc_connect(&c, "no-such-host.invalid", 5100, TIMEOUT, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "cannot connect to no-such-host.invalid:5100: "));
}

static void test_endpoint(void **st)
{
    (void)st;
    char host[64] = "127.0.0.1", err[128];
    int port = 5100;
    assert_int_equal(ctlc_parse_endpoint("sim1:6000", host, sizeof(host), &port, err, 128), 0);
    assert_string_equal(host, "sim1");
    assert_int_equal(port, 6000);
    assert_int_equal(ctlc_parse_endpoint("other", host, sizeof(host), &port, err, 128), 0);
    assert_string_equal(host, "other");
    assert_int_equal(port, 6000);
    assert_int_equal(ctlc_parse_endpoint(":7000", host, sizeof(host), &port, err, 128), 0);
    assert_string_equal(host, "other");
    assert_int_equal(port, 7000);
    assert_int_equal(ctlc_parse_endpoint("[::1]:5101", host, sizeof(host), &port, err, 128), 0);
    assert_string_equal(host, "::1");
    assert_int_equal(port, 5101);
    assert_int_equal(ctlc_parse_endpoint("h:0", host, sizeof(host), &port, err, 128), -1);
    assert_string_equal(err, "'h:0': the port must be a number from 1 to 65535");
    assert_int_equal(ctlc_parse_endpoint("h:65536", host, sizeof(host), &port, err, 128), -1);
    assert_int_equal(ctlc_parse_endpoint("h:50x", host, sizeof(host), &port, err, 128), -1);
    assert_int_equal(ctlc_parse_endpoint("::1:5100", host, sizeof(host), &port, err, 128), -1);
    assert_non_null(strstr(err, "[ADDR]:PORT"));
    assert_int_equal(ctlc_parse_endpoint("[::1", host, sizeof(host), &port, err, 128), -1);
    assert_int_equal(port, 5101); /* unchanged by the failures */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ok_with_data),    cmocka_unit_test(test_ok_zero),
        cmocka_unit_test(test_error_reply),     cmocka_unit_test(test_async_before_reply),
        cmocka_unit_test(test_split_reply),     cmocka_unit_test(test_close_mid_reply),
        cmocka_unit_test(test_close_after_bye), cmocka_unit_test(test_not_a_reply),
        cmocka_unit_test(test_timeout),         cmocka_unit_test(test_overlong_line),
        cmocka_unit_test(test_two_commands),    cmocka_unit_test(test_refused),
        cmocka_unit_test(test_endpoint),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

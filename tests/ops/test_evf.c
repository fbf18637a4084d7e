/* Unit tests of event files on the probe test models: conditions (precedence, invalid entries),
 * durations, malformed files refused with file:line and reason before anything runs, and a run
 * in which commands, a scheduled anomaly, waits and expectations happen at their exact
 * simulation times. */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "kernel/sim.h"
#include "ops/evf.h"
#include "ops/ops.h"
#include "probe_model.h"

static char dir[] = "/tmp/artss-evf-XXXXXX";

static const char *write_file(const char *name, const char *text)
{
    static char path[4][300];
    static int k;
    char *p = path[k++ % 4];
    snprintf(p, 300, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    fputs(text, f);
    fclose(f);
    return p;
}

static void test_duration(void **st)
{
    (void)st;
    int64_t ns;
    assert_int_equal(evf_parse_duration("10", &ns), 0);
    assert_true(ns == 10000000000LL);
    assert_int_equal(evf_parse_duration("0.25", &ns), 0);
    assert_true(ns == 250000000LL);
    assert_int_equal(evf_parse_duration("01:02:03.5", &ns), 0);
    assert_true(ns == 3723500000000LL);
    assert_int_equal(evf_parse_duration("02:30", &ns), 0);
    assert_true(ns == 150000000000LL);
    assert_int_equal(evf_parse_duration("5s", &ns), 0);
    assert_int_equal(evf_parse_duration("00:61", &ns), -1);
    assert_int_equal(evf_parse_duration("-1", &ns), -1);
    assert_int_equal(evf_parse_duration("abc", &ns), -1);
    assert_int_equal(evf_parse_duration("", &ns), -1);
    assert_int_equal(evf_parse_duration("1:2:3:4", &ns), -1);
}

static void test_conditions(void **st)
{
    (void)st;
    struct sim *s = probe_sim(true);
    struct pool *p = &s->core->pool;
    struct evf_cond c;
    char why[200];
    /* Before the first step the entries are invalid: no comparison holds, not even != . */
    assert_int_equal(evf_cond_parse("PROBE.LEVEL != 5", p, NULL, &c, NULL, why, sizeof(why)), 0);
    assert_false(evf_cond_eval(&c, p, NULL));
    probe_ticks(s, 50); /* PROBE.LEVEL = 0.5, PROBE2.LEVEL = 0.5 (it runs every 50 ms) */
    assert_true(evf_cond_eval(&c, p, NULL));
    struct {
        const char *text;
        bool want;
    } cases[] = {
        {"PROBE.LEVEL > 0.4 and PROBE.LEVEL < 0.6", true},
        {"PROBE.LEVEL > 0.6 or PROBE.BIAS == 0", true},
        /* and binds tighter than or: false or (true and true) */
        {"PROBE.LEVEL > 1 or PROBE.LEVEL > 0 and PROBE.BIAS == 0", true},
        {"(PROBE.LEVEL > 1 or PROBE.LEVEL > 0) and PROBE.BIAS == 1", false},
        {"not PROBE.LEVEL > 1", true},
        {"!(PROBE.LEVEL >= 0.5)", false},
        {"PROBE.BIAS <= PROBE2.BIAS && PROBE.BIAS >= PROBE2.BIAS", true},
        {"0.5 == PROBE.LEVEL || 1 == 2", false}, /* 0.01 * 50 is not exactly 0.5 in binary */
        {"1e-3 < PROBE.LEVEL", true},
    };
    for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        if (evf_cond_parse(cases[i].text, p, NULL, &c, NULL, why, sizeof(why)) != 0)
            fail_msg("'%s': %s", cases[i].text, why);
        if (evf_cond_eval(&c, p, NULL) != cases[i].want)
            fail_msg("'%s' is %d, expected %d", cases[i].text, !cases[i].want, cases[i].want);
    }
    const char *bad[][2] = {
        {"PROBE.LEVL > 1", "no pool entry 'PROBE.LEVL'"},
        {"PROBE.LEVEL = 1", "expected a comparison"},
        {"PROBE.LEVEL > 1 and", "expected a pool entry name or a number"},
        {"(PROBE.LEVEL > 1", "expected ')'"},
        {"PROBE.LEVEL > 1 junk", "unexpected 'junk'"},
        {"", "expected a pool entry name or a number"},
    };
    for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        assert_int_equal(evf_cond_parse(bad[i][0], p, NULL, &c, NULL, why, sizeof(why)), -1);
        if (strstr(why, bad[i][1]) == NULL)
            fail_msg("'%s': got '%s', expected '%s'", bad[i][0], why, bad[i][1]);
    }
    probe_sim_free(s);
}

static void test_malformed_refused(void **st)
{
    (void)st;
    struct sim *s = probe_sim(true);
    write_file("inc_bad.evt", "# included\n\nexpect PROBE.NOPE > 0\n");
    write_file("loop.evt", "include loop.evt\n");
    const char *cases[][2] = {
        {"+1 tc\n", "bad1.evt:1: tc: "},
        {"# ok\n+5 status\n+x status\n", "bad2.evt:3: time tag '+x'"},
        {"@2027-13-01T00:00:00Z status\n", "bad3.evt:1: time tag '@2027-13-01T00:00:00Z'"},
        {"status\n  shutdown\n", "bad4.evt:2: 'shutdown' cannot run from an event file"},
        {"event load x.evt\n", "bad5.evt:1: 'event' cannot run from an event file (use include)"},
        {"wait PROBE.LEVEL > 1\n", "bad6.evt:1: expected 'wait until CONDITION"},
        {"wait until PROBE.LEVEL > 1 timeout soon\n", "bad7.evt:1: timeout: expected seconds"},
        {"status\ninclude inc_bad.evt\n", "inc_bad.evt:3: expect: no pool entry 'PROBE.NOPE'"},
        {"include missing.evt\n", "bad9.evt:1: include: cannot open"},
        {"include loop.evt\n", "loop.evt:1: include: '"},
        {"+2\n", "bad11.evt:1: time tag '+2' without a command"},
        {"frobnicate\n", "bad12.evt:1: "},
    };
    for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        char name[32], line[400], reply[1000];
        snprintf(name, sizeof(name), "bad%zu.evt", i + 1);
        const char *path = write_file(name, cases[i][0]);
        snprintf(line, sizeof(line), "event load %s", path);
        assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), -1);
        if (strstr(reply, cases[i][1]) == NULL)
            fail_msg("case %zu: got '%s', expected '%s'", i + 1, reply, cases[i][1]);
        /* Nothing ran and nothing is loaded. */
        assert_null(s->ops->evf.prog);
    }
    probe_sim_free(s);
}

static void test_run_timing(void **st)
{
    (void)st;
    struct sim *s = probe_sim(true);
    probe_ticks(s, 100); /* the file starts at t = 1 s */
    const char *path =
        write_file("proc.evt", "# a procedure\n"
                               "T+0.5 anomaly inject probe.bias offset=2\n"
                               "expect PROBE.BIAS == 2 within 0.05 # at once\n"
                               "wait until PROBE.LEVEL > 3.5 timeout 10\n"
                               "+00:00:01 anomaly inject probe.stuck\n"
                               "+0.2 expect PROBE.LEVEL > 4.5 and PROBE.LEVEL < 4.52\n"
                               "wait until PROBE.LEVEL > 100 timeout 0.3\n"
                               "@2027-03-15T00:00:10Z anomaly clear probe.stuck\n"
                               "expect PROBE.LEVEL > 100 within 1\n");
    char line[400], reply[1000];
    snprintf(line, sizeof(line), "event load %s", path);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), 0);
    assert_non_null(strstr(reply, ": 8 lines from 1 files"));
    struct evf_run *r = &s->ops->evf;
    /* The anomaly is injected on the tick that ends at t = 1.5 s exactly, not before. */
    probe_ticks(s, 49);
    assert_int_equal(ops_anom(s)->n, 0);
    probe_ticks(s, 1);
    assert_int_equal(ops_anom(s)->n, 1);
    assert_true(ops_anom(s)->a[0].t_ns == 1500000000LL);
    /* The expectation holds on the next step (the model applies the bias in its step). */
    probe_ticks(s, 1);
    assert_int_equal(r->prog->line[1].result, EVF_PASS);
    assert_true(r->prog->line[1].t_done_ns == 1510000000LL);
    /* PROBE.LEVEL = t + 2 > 3.5 first at t = 1.51 s already: the wait ends at once. */
    assert_int_equal(r->prog->line[2].result, EVF_PASS);
    /* +1 s after the wait ended: stuck at 2.51 s. */
    probe_ticks(s, 99);
    assert_int_equal(ops_anom(s)->n, 1);
    probe_ticks(s, 1);
    assert_int_equal(ops_anom(s)->n, 2);
    probe_ticks(s, 20);
    /* Frozen since the step at 2.51 s: 2.51 + bias 2. */
    assert_int_equal(r->prog->line[4].result, EVF_PASS);
    assert_true(r->prog->line[4].t_done_ns == 2710000000LL);
    /* The wait for > 100 times out 0.3 s later and counts as a failure. */
    probe_ticks(s, 30);
    assert_int_equal(r->prog->line[5].result, EVF_FAIL);
    assert_non_null(strstr(r->prog->line[5].msg, "timed out: PROBE.LEVEL="));
    /* The absolute time tag: t = 10 s. */
    while (s->core->t_ns < 10000000000LL - MODEL_TICK_NS)
        probe_ticks(s, 1);
    assert_int_equal(ops_anom(s)->n, 2);
    probe_ticks(s, 1);
    assert_int_equal(ops_anom(s)->n, 1);
    probe_ticks(s, 100);
    assert_int_equal(r->prog->line[7].result, EVF_FAIL);
    assert_non_null(strstr(r->prog->line[7].msg, "not met within the window"));
    assert_true(r->done);
    assert_int_equal(r->passed, 3);
    assert_int_equal(r->failed, 2);
    assert_int_equal(r->cmd_errors, 0);
    probe_sim_free(s);
}

static int setup(void **st)
{
    (void)st;
    return mkdtemp(dir) == NULL ? -1 : 0;
}

static int teardown(void **st)
{
    (void)st;
    char cmd[400];
    snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_duration),
        cmocka_unit_test(test_conditions),
        cmocka_unit_test(test_malformed_refused),
        cmocka_unit_test(test_run_timing),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}

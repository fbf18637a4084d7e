/* Unit tests of artss-cli's pure parts: flags with their defaults, ARTSS_CONTROL, where the
 * command words start, flag errors, and joining words into one quoted command line that the
 * parser reads back as the same words. */
#include "testutil.h"

#include <string.h>

#include "app/cli/cli_opts.h"
#include "ctl/cl.h"

static int parse(int argc, char **argv, const char *env, struct cli_opts *o, char *err)
{
    return cli_parse_args(argc, argv, env, o, err, 256);
}

static void test_defaults(void **st)
{
    (void)st;
    char *argv[] = {"artss-cli", NULL};
    struct cli_opts o;
    char err[256];
    assert_int_equal(parse(1, argv, NULL, &o, err), 0);
    assert_string_equal(o.host, "127.0.0.1");
    assert_int_equal(o.port, 5100);
    assert_near(o.timeout_s, 5.0, 0);
    assert_int_equal(o.count, 0);
    assert_int_equal(o.cmd, 1);
    assert_false(o.help);
}

static void test_flags_and_command(void **st)
{
    (void)st;
    char *argv[] = {"artss-cli", "--host", "sim2",  "--port=6001", "--timeout", "0.5",
                    "--count",   "3",      "watch", "A.B",         "--every",   "2"};
    struct cli_opts o;
    char err[256];
    assert_int_equal(parse(12, argv, "other:7000", &o, err), 0);
    assert_string_equal(o.host, "sim2"); /* the flag wins over ARTSS_CONTROL */
    assert_int_equal(o.port, 6001);
    assert_near(o.timeout_s, 0.5, 0);
    assert_int_equal(o.count, 3);
    assert_int_equal(o.cmd, 8); /* "--every" after the command word belongs to the command */
    char *argv2[] = {"artss-cli", "--", "--odd"};
    assert_int_equal(parse(3, argv2, NULL, &o, err), 0);
    assert_int_equal(o.cmd, 2);
    char *argv3[] = {"artss-cli", "--help"};
    assert_int_equal(parse(2, argv3, NULL, &o, err), 0);
    assert_true(o.help);
}

static void test_env(void **st)
{
    (void)st;
    char *argv[] = {"artss-cli", "status"};
    struct cli_opts o;
    char err[256];
    assert_int_equal(parse(2, argv, "sim3:5200", &o, err), 0);
    assert_string_equal(o.host, "sim3");
    assert_int_equal(o.port, 5200);
    assert_int_equal(parse(2, argv, ":5300", &o, err), 0);
    assert_string_equal(o.host, "127.0.0.1");
    assert_int_equal(o.port, 5300);
    assert_int_equal(parse(2, argv, "sim3:none", &o, err), -1);
    assert_string_equal(err,
                        "ARTSS_CONTROL: 'sim3:none': the port must be a number from 1 to 65535");
}

static void test_flag_errors(void **st)
{
    (void)st;
    struct {
        int argc;
        char *argv[4];
        const char *err;
    } bad[] = {
        {2, {"artss-cli", "--port"}, "--port needs a value"},
        {3, {"artss-cli", "--port", "0"}, "--port: expected a number from 1 to 65535, got '0'"},
        {2,
         {"artss-cli", "--port=70000"},
         "--port: expected a number from 1 to 65535, got '70000'"},
        {3,
         {"artss-cli", "--timeout", "0"},
         "--timeout: expected seconds from 0.1 to 3600, got '0'"},
        {2, {"artss-cli", "--timeout=nan"}, "got 'nan'"},
        {3, {"artss-cli", "--count", "1.5"}, "--count: expected a whole number"},
        {2, {"artss-cli", "--host="}, "--host: expected a host name or address, got ''"},
        {2, {"artss-cli", "--verbose"}, "unknown flag '--verbose' (try --help)"},
        {2, {"artss-cli", "--hostname"}, "unknown flag '--hostname'"},
    };
    for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++) {
        struct cli_opts o;
        char err[256] = "";
        if (parse(bad[i].argc, bad[i].argv, NULL, &o, err) != -1 || !strstr(err, bad[i].err))
            fail_msg("case %zu: expected '%s', got '%s'", i, bad[i].err, err);
    }
}

static void test_join(void **st)
{
    (void)st;
    char *words[] = {"init", "my file.yaml", "", "a\"b\\c", "#x", "--every"};
    char buf[256];
    assert_int_equal(cli_join(6, words, buf, sizeof(buf)), 0);
    assert_string_equal(buf, "init \"my file.yaml\" \"\" \"a\\\"b\\\\c\" \"#x\" --every");
    /* The parser reads the quoted words back as they were given. */
    char *w2[] = {"init", "my file.yaml"};
    assert_int_equal(cli_join(2, w2, buf, sizeof(buf)), 0);
    struct cl_cmd *c = malloc(sizeof(*c));
    char err[256];
    assert_int_equal(cl_parse(buf, c, err, sizeof(err)), 0);
    assert_string_equal(c->args[0], "my file.yaml");
    char *w3[] = {"init", "a\"b\\c"};
    assert_int_equal(cli_join(2, w3, buf, sizeof(buf)), 0);
    assert_int_equal(cl_parse(buf, c, err, sizeof(err)), 0);
    assert_string_equal(c->args[0], "a\"b\\c");
    free(c);
    char small[8];
    assert_int_equal(cli_join(2, w2, small, sizeof(small)), -1);
}

static void test_usage_lists_flags(void **st)
{
    (void)st;
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    cli_usage(f);
    fclose(f);
    const char *want[] = {"--host H",    "(default 127.0.0.1)",
                          "--port P",    "(default 5100)",
                          "--timeout S", "(default 5,",
                          "--count N",   "--help",
                          "--version",   "ARTSS_CONTROL=HOST:PORT"};
    for (size_t i = 0; i < sizeof(want) / sizeof(want[0]); i++)
        if (strstr(buf, want[i]) == NULL)
            fail_msg("usage text lacks '%s'", want[i]);
    free(buf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults), cmocka_unit_test(test_flags_and_command),
        cmocka_unit_test(test_env),      cmocka_unit_test(test_flag_errors),
        cmocka_unit_test(test_join),     cmocka_unit_test(test_usage_lists_flags),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

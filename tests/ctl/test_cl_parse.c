/* Unit tests of the control-language parser: every command with good input (arguments, numbers,
 * options, quoting, comments) and, table-driven, the documented error for each kind of bad input.
 */
#include "testutil.h"

#include <string.h>

#include "ctl/cl.h"
#include "kernel/evlog.h"

#define ERRLEN (CL_LINE_MAX + 512)

/* Each test gets its command and message buffers from the setup (cmocka's state). */
struct fx {
    struct cl_cmd cmd;
    char err[ERRLEN];
};

static int setup(void **st)
{
    *st = calloc(1, sizeof(struct fx));
    return *st != NULL ? 0 : -1;
}

static int teardown(void **st)
{
    free(*st);
    return 0;
}

static void parse_ok(struct fx *fx, const char *line, enum cl_verb verb, int nargs)
{
    int r = cl_parse(line, &fx->cmd, fx->err, ERRLEN);
    if (r != 0)
        fail_msg("'%s': expected to parse, got %d: %s", line, r, fx->err);
    assert_int_equal(fx->cmd.verb, verb);
    assert_int_equal(fx->cmd.nargs, nargs);
}

static void test_simple_commands(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    parse_ok(fx, "status", CL_STATUS, 0);
    parse_ok(fx, "STATUS", CL_STATUS, 0);
    parse_ok(fx, "  Status \t # what is going on", CL_STATUS, 0);
    parse_ok(fx, "status\n", CL_STATUS, 0);
    parse_ok(fx, "status\r\n", CL_STATUS, 0);
    parse_ok(fx, "start", CL_START, 0);
    parse_ok(fx, "pause", CL_PAUSE, 0);
    parse_ok(fx, "continue", CL_CONTINUE, 0);
    parse_ok(fx, "shutdown", CL_SHUTDOWN, 0);
    parse_ok(fx, "init", CL_INIT, 0);
    parse_ok(fx, "init geo_nominal", CL_INIT, 1);
    assert_string_equal(cmd->args[0], "geo_nominal");
    parse_ok(fx, "init \"my scenarios/a b.yaml\"", CL_INIT, 1);
    assert_string_equal(cmd->args[0], "my scenarios/a b.yaml");
    parse_ok(fx, "init \"a\\\"b\\\\c\"#comment", CL_INIT, 1);
    assert_string_equal(cmd->args[0], "a\"b\\c");
    parse_ok(fx, "help", CL_HELP, 0);
    parse_ok(fx, "help SPEED", CL_HELP, 1);
    assert_string_equal(cmd->args[0], "speed"); /* stored as the canonical word */
}

static void test_speed(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    parse_ok(fx, "speed 2.5", CL_SPEED, 1);
    assert_near(cmd->num[0], 2.5, 0);
    parse_ok(fx, "speed 0.1", CL_SPEED, 1);
    assert_near(cmd->num[0], 0.1, 0);
    parse_ok(fx, "speed 100", CL_SPEED, 1);
    assert_near(cmd->num[0], 100, 0);
    parse_ok(fx, "speed 1e1", CL_SPEED, 1);
    assert_near(cmd->num[0], 10, 0);
    parse_ok(fx, "speed +.5", CL_SPEED, 1);
    assert_near(cmd->num[0], 0.5, 0);
    parse_ok(fx, "speed MAX", CL_SPEED, 1);
    assert_string_equal(cmd->args[0], "max");
    assert_near(cmd->num[0], 0, 0);
}

static void test_pool_commands(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    parse_ok(fx, "list", CL_LIST, 0);
    parse_ok(fx, "list AOCS.*", CL_LIST, 1);
    assert_string_equal(cmd->args[0], "AOCS.*");
    parse_ok(fx, "list *ROLL*", CL_LIST, 1);
    parse_ok(fx, "list [AF]?S.[!X]*", CL_LIST, 1);
    parse_ok(fx, "get AOCS.ESA.ROLL", CL_GET, 1);
    parse_ok(fx, "get A.B \"C_1.D\" EPS.BAT.V", CL_GET, 3);
    assert_string_equal(cmd->args[1], "C_1.D");
    assert_string_equal(cmd->args[2], "EPS.BAT.V");
    parse_ok(fx, "set AOCS.ESA.ROLL -0.25", CL_SET, 2);
    assert_string_equal(cmd->args[0], "AOCS.ESA.ROLL");
    assert_near(cmd->num[1], -0.25, 0);
    parse_ok(fx, "set X 1.5e-3", CL_SET, 2);
    assert_near(cmd->num[1], 1.5e-3, 0);
    parse_ok(fx, "release AOCS.ESA.ROLL", CL_RELEASE, 1);
    assert_null(cl_get_opt(cmd, "all"));
    parse_ok(fx, "release --all", CL_RELEASE, 0);
    assert_non_null(cl_get_opt(cmd, "all"));
    assert_string_equal(cl_get_opt(cmd, "all")->value, "");
    parse_ok(fx, "unwatch", CL_UNWATCH, 0);
    parse_ok(fx, "unwatch A B", CL_UNWATCH, 2);
    /* 32 names is the most one command takes. */
    char line[CL_LINE_MAX] = "get";
    for (int i = 0; i < CL_MAX_ARGS; i++)
        snprintf(line + strlen(line), sizeof(line) - strlen(line), " N%d", i);
    parse_ok(fx, line, CL_GET, CL_MAX_ARGS);
    assert_string_equal(cmd->args[31], "N31");
}

static void test_options(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    parse_ok(fx, "watch A.B", CL_WATCH, 1);
    assert_int_equal(cmd->nopts, 0);
    assert_null(cl_get_opt(cmd, "every"));
    parse_ok(fx, "watch A.B --every 0.5", CL_WATCH, 1);
    assert_int_equal(cmd->nopts, 1);
    assert_string_equal(cl_get_opt(cmd, "every")->value, "0.5");
    assert_near(cl_get_opt(cmd, "every")->num, 0.5, 0);
    parse_ok(fx, "watch --every=3600 A.B C", CL_WATCH, 2); /* options anywhere after the verb */
    assert_near(cl_get_opt(cmd, "every")->num, 3600, 0);
    parse_ok(fx, "watch A --EVERY 2 B", CL_WATCH, 2);
    assert_string_equal(cmd->args[1], "B");
    assert_near(cl_get_opt(cmd, "every")->num, 2, 0);
    parse_ok(fx, "log", CL_LOG, 0);
    parse_ok(fx, "log --last 50 --severity WARNING", CL_LOG, 0);
    assert_near(cl_get_opt(cmd, "last")->num, 50, 0);
    assert_string_equal(cl_get_opt(cmd, "severity")->value, "warning");
    assert_near(cl_get_opt(cmd, "severity")->num, EV_WARNING, 0);
    parse_ok(fx, "log --severity=error --last=4096", CL_LOG, 0);
    assert_near(cl_get_opt(cmd, "severity")->num, EV_ERROR, 0);
    assert_near(cl_get_opt(cmd, "last")->num, 4096, 0);
    /* A quoted "--x" is an argument, not an option. */
    parse_ok(fx, "init \"--all\"", CL_INIT, 1);
    assert_string_equal(cmd->args[0], "--all");
}

static void test_blank_and_comment(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    char *err = fx->err;
    const char *blank[] = {"", "   ", "\t", "\n", "\r\n", "# a comment", "   # \"unclosed"};
    for (size_t i = 0; i < sizeof(blank) / sizeof(blank[0]); i++) {
        int r = cl_parse(blank[i], cmd, err, ERRLEN);
        if (r != 1)
            fail_msg("'%s': expected 1 (blank), got %d: %s", blank[i], r, err);
    }
}

static void test_line_length(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    char *err = fx->err;
    char line[CL_LINE_MAX + 8];
    memset(line, ' ', sizeof(line));
    memcpy(line, "list", 4);
    line[CL_LINE_MAX] = '\0'; /* exactly CL_LINE_MAX bytes: accepted */
    parse_ok(fx, line, CL_LIST, 0);
    line[CL_LINE_MAX] = '\n'; /* ... also with its newline */
    line[CL_LINE_MAX + 1] = '\0';
    parse_ok(fx, line, CL_LIST, 0);
    line[CL_LINE_MAX] = ' '; /* one more byte: refused */
    assert_int_equal(cl_parse(line, cmd, err, ERRLEN), -1);
    assert_string_equal(err, "list: line is longer than 4096 bytes");
}

struct bad {
    const char *line;
    const char *error; /* expected substring of the message */
};

static const struct bad bad_lines[] = {
    /* unknown commands and suggestions */
    {"foo", "foo: unknown command (try 'help')"},
    {"stauts", "stauts: unknown command (did you mean 'status'?)"},
    {"pasue", "pasue: unknown command (did you mean 'pause'?)"},
    {"contnue", "did you mean 'continue'?"},
    {"shut", "shut: unknown command (did you mean 'shutdown'?)"},
    {"sta", "sta: unknown command (try 'help')"}, /* status or start: no guess */
    {"--all", "--all: unknown command"},
    {"\"status", "unterminated quoted string (opened at column 1)"},
    /* missing and extra arguments */
    {"status now", "status: unexpected argument 'now' (usage: status)"},
    {"pause 1", "pause: unexpected argument '1' (usage: pause)"},
    {"init a b", "init: unexpected argument 'b' (usage: init [SCENARIO])"},
    {"speed", "speed: missing FACTOR|max (usage: speed FACTOR|max)"},
    {"speed 1 2", "speed: unexpected argument '2'"},
    {"get", "get: missing NAME (usage: get NAME...)"},
    {"watch --every 2", "watch: missing NAME (usage: watch NAME... [--every SECONDS])"},
    {"set", "set: missing NAME (usage: set NAME VALUE)"},
    {"set A.B", "set: missing VALUE (usage: set NAME VALUE)"},
    {"set A.B 1 2", "set: unexpected argument '2'"},
    {"release", "release: missing NAME or --all (usage: release NAME|--all)"},
    {"release A --all", "release: give NAME or --all, not both"},
    {"release A B", "release: unexpected argument 'B'"},
    {"log extra", "log: unexpected argument 'extra' (usage: log [--last N] [--severity S])"},
    {"help status b", "help: unexpected argument 'b'"},
    {"list A B", "list: unexpected argument 'B'"},
    /* numbers */
    {"speed fast", "speed: expected a number from 0.1 to 100 or 'max', got 'fast'"},
    {"speed 0.05", "speed: expected a number from 0.1 to 100 or 'max', got '0.05'"},
    {"speed 101", "speed: expected a number from 0.1 to 100 or 'max', got '101'"},
    {"speed -1", "got '-1'"},
    {"speed nan", "got 'nan'"},
    {"speed inf", "got 'inf'"},
    {"speed 2x", "got '2x'"},
    {"speed 0x10", "got '0x10'"},
    {"speed 1e", "got '1e'"},
    {"speed .", "got '.'"},
    {"speed maximum", "got 'maximum'"},
    {"set A.B x", "set: VALUE: expected a finite decimal number, got 'x'"},
    {"set A.B nan", "set: VALUE: expected a finite decimal number, got 'nan'"},
    {"set A.B -inf", "set: VALUE: expected a finite decimal number, got '-inf'"},
    {"set A.B 1e999", "set: VALUE: expected a finite decimal number, got '1e999'"},
    {"set A.B 1.5.2", "got '1.5.2'"},
    {"set A.B 3,5", "got '3,5'"},
    {"set A.B \"\"", "set: VALUE: expected a finite decimal number, got ''"},
    {"watch A --every 0.01", "watch: --every: expected a number from 0.1 to 3600, got '0.01'"},
    {"watch A --every 3601", "watch: --every: expected a number from 0.1 to 3600, got '3601'"},
    {"watch A --every=soon", "watch: --every: expected a number from 0.1 to 3600, got 'soon'"},
    {"log --last 0", "log: --last: expected a whole number from 1 to 4096, got '0'"},
    {"log --last 4097", "got '4097'"},
    {"log --last 1.5", "got '1.5'"},
    {"log --last -3", "got '-3'"},
    {"log --last 99999999999999999999999", "got '99999999999999999999999'"},
    {"log --severity loud", "log: --severity: expected debug, info, warning or error, got 'loud'"},
    /* pool names and patterns */
    {"get aocs.esa.roll", "get: 'aocs.esa.roll' is not a pool name (upper-case words joined by "
                          "dots), did you mean 'AOCS.ESA.ROLL'?"},
    {"get A..B", "get: 'A..B' is not a pool name (upper-case words joined by dots)"},
    {"get .A", "get: '.A' is not a pool name"},
    {"get A.", "get: 'A.' is not a pool name"},
    {"get A-B", "get: 'A-B' is not a pool name"},
    {"get A.B c.d", "get: 'c.d' is not a pool name"},
    {"get \"A B\"", "get: 'A B' is not a pool name"},
    {"get AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA",
     "is not a pool name (at most 47 characters)"},
    {"watch a.b", "watch: 'a.b' is not a pool name"},
    {"unwatch A b", "unwatch: 'b' is not a pool name"},
    {"set a.b 1", "set: NAME: 'a.b' is not a pool name"},
    {"release x", "release: 'x' is not a pool name"},
    {"list aocs.*", "list: 'aocs.*' is not a pattern of pool names"},
    {"list A/B", "list: 'A/B' is not a pattern of pool names"},
    {"init \"\"", "init: expected a name or file path, got an empty string"},
    {"help foo", "help: 'foo' is not a command (try 'help')"},
    {"help pasue", "help: 'pasue' is not a command (did you mean 'pause'?)"},
    /* options */
    {"status --verbose", "status: unknown option '--verbose' (status takes no options)"},
    {"watch A --evry 2", "watch: unknown option '--evry' (did you mean '--every'?)"},
    {"watch A --zzz", "watch: unknown option '--zzz' (options: --every)"},
    {"log --sev=info", "log: unknown option '--sev' (did you mean '--severity'?)"},
    {"log --count 3", "log: unknown option '--count' (options: --last, --severity)"},
    {"watch A --every", "watch: option --every needs a value (SECONDS)"},
    {"watch A --every --every 2", "watch: option --every needs a value (SECONDS)"},
    {"watch A --every 2 --every 3", "watch: option --every is given twice"},
    {"release --all=yes", "release: option --all takes no value"},
    {"release --all --all", "release: option --all is given twice"},
    {"get --", "get: unknown option '--' (get takes no options)"},
    /* quoting and characters */
    {"get \"A.B", "get: unterminated quoted string (opened at column 5)"},
    {"init \"a\\nb\"", "init: unknown escape at column 8 (only \\\" and \\\\ are escapes)"},
    {"get A\"B\"", "get: unexpected '\"' inside a word at column 6 (quote the whole word)"},
    {"init \"a\"b", "init: a quoted string must be followed by a space (column 9)"},
    {"status\a", "status: control character 0x07 at column 7"},
    {"\x1b[A", "control character 0x1b at column 1"},
    {"get A.B\nC", "get: control character 0x0a at column 8"},
    {"status \x7f", "status: control character 0x7f at column 8"},
};

static void test_bad_lines(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    char *err = fx->err;
    for (size_t i = 0; i < sizeof(bad_lines) / sizeof(bad_lines[0]); i++) {
        const struct bad *b = &bad_lines[i];
        strcpy(err, "(unchanged)");
        int r = cl_parse(b->line, cmd, err, ERRLEN);
        if (r != -1)
            fail_msg("'%s': expected an error, got %d", b->line, r);
        if (strstr(err, b->error) == NULL)
            fail_msg("'%s': expected '%s' in the message, got '%s'", b->line, b->error, err);
    }
}

static void test_limits(void **st)
{
    struct fx *fx = *st;
    struct cl_cmd *cmd = &fx->cmd;
    char *err = fx->err;
    char line[CL_LINE_MAX + 8];
    strcpy(line, "get");
    for (int i = 0; i <= CL_MAX_ARGS; i++)
        snprintf(line + strlen(line), sizeof(line) - strlen(line), " N%d", i);
    assert_int_equal(cl_parse(line, cmd, err, ERRLEN), -1);
    assert_string_equal(err, "get: too many arguments (at most 32)");

    strcpy(line, "get ");
    memset(line + 4, 'A', CL_TOKEN_MAX);
    line[4 + CL_TOKEN_MAX] = '\0';
    assert_int_equal(cl_parse(line, cmd, err, ERRLEN), -1);
    assert_string_equal(err, "get: word at column 5 is longer than 255 characters");
    line[4 + CL_TOKEN_MAX - 1] = '\0'; /* 255 characters: a word, but too long for a name */
    assert_int_equal(cl_parse(line, cmd, err, ERRLEN), -1);
    assert_non_null(strstr(err, "at most 47 characters"));

    /* A short error buffer is cut, never overrun. */
    char small[12];
    memset(small, 'x', sizeof(small));
    assert_int_equal(cl_parse("speed fast", cmd, small, 8), -1);
    assert_string_equal(small, "speed: ");
    assert_int_equal(small[8], 'x');
}

static void test_check_value(void **st)
{
    (void)st;
    char text[CL_TOKEN_MAX], why[400];
    double num = -1;
    strcpy(text, "Warning");
    assert_int_equal(cl_check_value(CL_K_SEVERITY, 0, 0, text, &num, why, sizeof(why)), 0);
    assert_string_equal(text, "warning");
    assert_near(num, EV_WARNING, 0);
    strcpy(text, "7");
    assert_int_equal(cl_check_value(CL_K_COUNT, 1, 5, text, &num, why, sizeof(why)), -1);
    assert_string_equal(why, "expected a whole number from 1 to 5, got '7'");
    strcpy(text, "7");
    assert_int_equal(cl_check_value(CL_K_COUNT, 0, 0, text, &num, why, sizeof(why)), 0);
    assert_near(num, 7, 0);
    strcpy(text, "-1e300");
    assert_int_equal(cl_check_value(CL_K_NUMBER, 0, 0, text, &num, why, sizeof(why)), 0);
    assert_near(num, -1e300, 0);
    strcpy(text, "anything at all");
    assert_int_equal(cl_check_value(CL_K_WORD, 0, 0, text, &num, why, sizeof(why)), 0);
    assert_near(num, 0, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_simple_commands, setup, teardown),
        cmocka_unit_test_setup_teardown(test_speed, setup, teardown),
        cmocka_unit_test_setup_teardown(test_pool_commands, setup, teardown),
        cmocka_unit_test_setup_teardown(test_options, setup, teardown),
        cmocka_unit_test_setup_teardown(test_blank_and_comment, setup, teardown),
        cmocka_unit_test_setup_teardown(test_line_length, setup, teardown),
        cmocka_unit_test_setup_teardown(test_bad_lines, setup, teardown),
        cmocka_unit_test_setup_teardown(test_limits, setup, teardown),
        cmocka_unit_test(test_check_value),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

/* Runs the real artss-cli program against the scripted server of fake_server.c and checks what
 * it prints and its exit status: one-shot ok / refused by the server / refused locally (nothing
 * sent) / connection lost, one-shot watch with --count, and commands piped to the shell. */
#include "testutil.h"

#include <fcntl.h>
#include <signal.h>
#include <time.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fake_server.h"

#define GREETING "* hello artss 0.1.0\n"

struct run {
    int status; /* exit status, or -1 when it did not exit normally */
    char out[4096], err[4096];
};

static void slurp(int fd, char *buf, size_t len)
{
    lseek(fd, 0, SEEK_SET);
    ssize_t n = read(fd, buf, len - 1);
    buf[n > 0 ? n : 0] = '\0';
    close(fd);
}

/* Runs artss-cli with ARGS (NULL-terminated), INPUT on its stdin (NULL: none), and sends it
 * signal SIG when SIG is not 0: once its output holds WAIT_FOR (so it is in its loop, with its
 * signal handling set up, however slowly a busy machine or a sanitizer started it), and
 * DELAY_MS after that. */
static void run_cli_signal(struct run *r, const char *input, char *const *args, int sig,
                           int delay_ms, const char *wait_for)
{
    char outp[] = "/tmp/cli_outXXXXXX", errp[] = "/tmp/cli_errXXXXXX", inp[] = "/tmp/cli_inXXXXXX";
    int out = mkstemp(outp), err = mkstemp(errp), in = mkstemp(inp);
    assert_true(out >= 0 && err >= 0 && in >= 0);
    unlink(outp);
    unlink(errp);
    unlink(inp);
    if (input != NULL)
        assert_int_equal(write(in, input, strlen(input)), (ssize_t)strlen(input));
    lseek(in, 0, SEEK_SET);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        dup2(in, 0);
        dup2(out, 1);
        dup2(err, 2);
        unsetenv("ARTSS_CONTROL");
        execv(CLI_PATH, args);
        _exit(127);
    }
    close(in);
    if (sig != 0) {
        char seen[4096] = "";
        struct timespec tick = {0, 10000000L};
        for (int i = 0; i < 3000 && strstr(seen, wait_for) == NULL; i++) { /* 30 s at most */
            nanosleep(&tick, NULL);
            ssize_t n = pread(out, seen, sizeof(seen) - 1, 0);
            seen[n > 0 ? n : 0] = '\0';
        }
        struct timespec ts = {delay_ms / 1000, (long)(delay_ms % 1000) * 1000000L};
        nanosleep(&ts, NULL);
        kill(pid, sig);
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    r->status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    slurp(out, r->out, sizeof(r->out));
    slurp(err, r->err, sizeof(r->err));
}

static void run_cli(struct run *r, const char *input, char *const *args)
{
    run_cli_signal(r, input, args, 0, 0, NULL);
}

static void test_oneshot_syntax_error(void **st)
{
    (void)st;
    /* Nothing listens on the port: had artss-cli tried to send, it would exit 2, not 1. */
    char port[16];
    snprintf(port, sizeof(port), "%d", fake_closed_port());
    struct run r;
    char *args[] = {"artss-cli", "--port", port, "get", "A.B", "C D", NULL};
    run_cli(&r, NULL, args);
    assert_int_equal(r.status, 1);
    assert_string_equal(r.err, "error: get: 'C D' is not a pool name (upper-case words joined by "
                               "dots)\n");
    assert_string_equal(r.out, "");
}

static void test_oneshot_data(void **st)
{
    (void)st;
    struct fake_server f;
    const struct fake_step steps[] = {
        {"GET A.B C.D", "* event x\nok 2\nA.B 1 deg\nC.D 2 V\n", 0, 0}};
    assert_int_equal(fake_start(&f, GREETING, steps, 1), 0);
    char port[16];
    snprintf(port, sizeof(port), "%d", f.port);
    struct run r;
    char *args[] = {"artss-cli", "--host", "localhost", "--port", port, "GET", "A.B", "C.D", NULL};
    run_cli(&r, NULL, args);
    fake_join(&f);
    assert_int_equal(r.status, 0);
    assert_string_equal(r.out, "A.B 1 deg\nC.D 2 V\n"); /* async lines are not printed */
    assert_string_equal(r.err, "");
    assert_int_equal(f.mismatches, 0);
}

static void test_oneshot_refused(void **st)
{
    (void)st;
    struct fake_server f;
    const struct fake_step steps[] = {{"start", "error: start: no scenario loaded\n", 0, 0}};
    assert_int_equal(fake_start(&f, GREETING, steps, 1), 0);
    char port[16];
    snprintf(port, sizeof(port), "%d", f.port);
    struct run r;
    char *args[] = {"artss-cli", "--port", port, "start", NULL};
    run_cli(&r, NULL, args);
    fake_join(&f);
    assert_int_equal(r.status, 1);
    assert_string_equal(r.err, "error: start: no scenario loaded\n");
    assert_string_equal(r.out, "");
}

static void test_oneshot_lost(void **st)
{
    (void)st;
    struct fake_server f;
    const struct fake_step steps[] = {{"list", "ok 5\nA.B deg\n", 0, true}};
    assert_int_equal(fake_start(&f, GREETING, steps, 1), 0);
    char port[16];
    snprintf(port, sizeof(port), "%d", f.port);
    struct run r;
    char *args[] = {"artss-cli", "--port", port, "list", NULL};
    run_cli(&r, NULL, args);
    fake_join(&f);
    assert_int_equal(r.status, 2);
    assert_non_null(strstr(r.err, "the server closed the connection with 4 reply lines"));

    int closed = fake_closed_port();
    snprintf(port, sizeof(port), "%d", closed);
    char *args2[] = {"artss-cli", "--port", port, "status", NULL};
    run_cli(&r, NULL, args2);
    assert_int_equal(r.status, 2);
    assert_non_null(strstr(r.err, "Connection refused"));
}

static void test_oneshot_watch(void **st)
{
    (void)st;
    struct fake_server f;
    const struct fake_step steps[] = {
        {"watch A.B --every 0.5", "ok 0\n* watch t1 A.B=1 deg\n", 0, 0},
        {NULL, "* event t2 1 info x y\n* watch t2 A.B=2 deg\n", 50, 0},
        {NULL, "* watch t3 A.B=3 deg\n", 50, 0},
    };
    assert_int_equal(fake_start(&f, GREETING, steps, 3), 0);
    char port[16];
    snprintf(port, sizeof(port), "%d", f.port);
    struct run r;
    char *args[] = {"artss-cli", "--port", port,      "--count", "2",
                    "watch",     "A.B",    "--every", "0.5",     NULL};
    run_cli(&r, NULL, args);
    fake_join(&f);
    assert_int_equal(r.status, 0);
    assert_string_equal(r.out, "* watch t1 A.B=1 deg\n* watch t2 A.B=2 deg\n");
    assert_int_equal(f.mismatches, 0);
}

static void test_oneshot_watch_signal(void **st)
{
    (void)st;
    for (int k = 0; k < 2; k++) {
        int sig = k == 0 ? SIGINT : SIGTERM;
        struct fake_server f;
        const struct fake_step steps[] = {
            {"watch A.B", "ok 0\n* watch t1 A.B=1 deg\n", 0, 0},
            {NULL, "* watch t2 A.B=2 deg\n", 100, 0},
        };
        assert_int_equal(fake_start(&f, GREETING, steps, 2), 0);
        char port[16];
        snprintf(port, sizeof(port), "%d", f.port);
        struct run r;
        char *args[] = {"artss-cli", "--port", port, "watch", "A.B", NULL};
        /* Signalled 100 ms after both lines are out, while it waits for more. */
        run_cli_signal(&r, NULL, args, sig, 100, "A.B=2");
        fake_join(&f);
        assert_int_equal(r.status, 0);
        assert_string_equal(r.out, "* watch t1 A.B=1 deg\n* watch t2 A.B=2 deg\n");
    }
}

static void test_piped_shell(void **st)
{
    (void)st;
    struct fake_server f;
    const struct fake_step steps[] = {
        {"status", "ok 1\nstate paused\n", 0, 0},
        {"speed 2", "* event e\nok 0\n", 0, 0},
        {"start", "error: start: already running\n", 0, 0},
    };
    assert_int_equal(fake_start(&f, GREETING, steps, 3), 0);
    char port[16];
    snprintf(port, sizeof(port), "%d", f.port);
    struct run r;
    char *args[] = {"artss-cli", "--port", port, NULL};
    run_cli(&r, "status\n# comment\n\nspedd 2\nspeed 2\nstart\nquit\nstatus\n", args);
    fake_join(&f);
    assert_int_equal(r.status, 1); /* some lines were refused */
    assert_non_null(strstr(r.out, "state paused\n"));
    assert_non_null(strstr(r.out, "error: spedd: unknown command (did you mean 'speed'?)\n"));
    assert_non_null(strstr(r.out, "* event e\n"));
    assert_non_null(strstr(r.out, "error: start: already running\n"));
    assert_int_equal(f.ngot, 3); /* nothing after quit, nothing refused locally */
    assert_int_equal(f.mismatches, 0);
}

static void test_help(void **st)
{
    (void)st;
    struct run r;
    char *args[] = {"artss-cli", "--help", NULL};
    run_cli(&r, NULL, args);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "--port P"));
    char *bad[] = {"artss-cli", "--bogus", NULL};
    run_cli(&r, NULL, bad);
    assert_int_equal(r.status, 2); /* bad usage, as in every ARTSS program (docs/cli.md) */
    assert_string_equal(r.err, "artss-cli: unknown flag '--bogus' (try --help)\n");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_oneshot_syntax_error), cmocka_unit_test(test_oneshot_data),
        cmocka_unit_test(test_oneshot_refused),      cmocka_unit_test(test_oneshot_lost),
        cmocka_unit_test(test_oneshot_watch),        cmocka_unit_test(test_oneshot_watch_signal),
        cmocka_unit_test(test_piped_shell),          cmocka_unit_test(test_help),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

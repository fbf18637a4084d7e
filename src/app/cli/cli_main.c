/* artss-cli: the commander. Parses the flags, then either sends the one command given on the
 * command line (exit 0 ok, 1 refused, 2 no connection) or runs the shell. */
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include "cli.h"
#include "kernel/pool.h"

int cli_connect(struct cli *c)
{
    char err[512];
    if (ctlc_connect(&c->conn, c->opts.host, c->opts.port, c->timeout_ms, err, sizeof(err)) < 0) {
        fprintf(stderr, "artss-cli: %s\n", err);
        return -1;
    }
    return 0;
}

void cli_free_names(struct cli *c)
{
    for (int i = 0; i < c->nnames; i++)
        free(c->names[i]);
    free(c->names);
    c->names = NULL;
    c->nnames = 0;
}

/* 'list' data lines start with the entry name; the rest (unit, owner) is not needed here. */
static void add_name(void *ctx, const char *line)
{
    struct cli *c = ctx;
    char name[POOL_NAME_MAX];
    size_t n = strcspn(line, " \t");
    if (n == 0 || n >= sizeof(name) || c->nnames >= POOL_CAPACITY)
        return;
    memcpy(name, line, n);
    name[n] = '\0';
    if (!pool_name_ok(name))
        return;
    char **grown = realloc(c->names, (size_t)(c->nnames + 1) * sizeof(*grown));
    if (grown == NULL)
        return;
    c->names = grown;
    c->names[c->nnames] = strdup(name);
    if (c->names[c->nnames] != NULL)
        c->nnames++;
}

int cli_fetch_names(struct cli *c, void (*async)(void *ctx, const char *line))
{
    char err[512];
    cli_free_names(c);
    struct ctlc_handler h = {async, add_name, c};
    return ctlc_command(&c->conn, "list", &h, c->timeout_ms, err, sizeof(err));
}

static void print_data(void *ctx, const char *line)
{
    (void)ctx;
    puts(line);
}

/* After a one-shot 'watch' was accepted: print '* watch' lines until a signal or --count. */
static int follow_watch(struct cli *c)
{
    char line[CTLC_LINE_MAX + 1], err[512];
    long printed = 0;
    for (;;) {
        struct pollfd p[2] = {{c->conn.fd, POLLIN, 0}, {c->sigfd, POLLIN, 0}};
        /* Lines may already sit in the buffer from the reply's read: take those first. */
        int r = ctlc_read_line(&c->conn, line, sizeof(line), 0, err, sizeof(err));
        if (r == 0) {
            if (poll(p, 2, -1) < 0 && errno != EINTR) {
                fprintf(stderr, "artss-cli: poll: %s\n", strerror(errno));
                return CLI_NOCONN;
            }
            if (p[1].revents & POLLIN)
                return CLI_OK;
            continue;
        }
        if (r < 0) {
            fprintf(stderr, "artss-cli: %s\n", err);
            return CLI_NOCONN;
        }
        if (strncmp(line, "* watch ", 8) != 0)
            continue;
        puts(line);
        fflush(stdout);
        if (c->opts.count > 0 && ++printed >= c->opts.count)
            return CLI_OK;
    }
}

int cli_oneshot(struct cli *c, int nwords, char *const *words)
{
    char line[2 * CL_LINE_MAX + 8], err[CL_LINE_MAX + 256];
    if (cli_join(nwords, words, line, sizeof(line)) < 0) {
        fprintf(stderr, "error: the command is longer than %d bytes\n", CL_LINE_MAX);
        return CLI_REFUSED;
    }
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    if (cmd == NULL) {
        fprintf(stderr, "artss-cli: out of memory\n");
        return CLI_REFUSED;
    }
    int pr = cl_parse(line, cmd, err, sizeof(err));
    bool watch = pr == 0 && cmd->verb == CL_WATCH;
    free(cmd);
    if (pr != 0) {
        fprintf(stderr, "error: %s\n",
                pr > 0 ? "no command given (only blanks or a comment)" : err);
        return CLI_REFUSED;
    }
    if (c->opts.count > 0 && !watch) {
        fprintf(stderr, "artss-cli: --count applies to 'watch' only\n");
        return CLI_USAGE;
    }
    if (cli_connect(c) < 0)
        return CLI_NOCONN;
    struct ctlc_handler h = {NULL, print_data, c};
    int r = ctlc_command(&c->conn, line, &h, c->timeout_ms, err, sizeof(err));
    fflush(stdout);
    if (r == 1) {
        fprintf(stderr, "error: %s\n", err);
        return CLI_REFUSED;
    }
    if (r < 0) {
        fprintf(stderr, "artss-cli: %s\n", err);
        return CLI_NOCONN;
    }
    return watch ? follow_watch(c) : CLI_OK;
}

static int run(struct cli *c, int argc, char **argv)
{
    char err[512];
    if (cli_parse_args(argc, argv, getenv("ARTSS_CONTROL"), &c->opts, err, sizeof(err)) < 0) {
        fprintf(stderr, "artss-cli: %s\n", err);
        return CLI_USAGE;
    }
    if (c->opts.help) {
        cli_usage(stdout);
        return CLI_OK;
    }
    if (c->opts.version) {
        printf("artss-cli %s\n", ARTSS_VERSION);
        return CLI_OK;
    }
    c->timeout_ms = (int)(c->opts.timeout_s * 1000.0);
    ctlc_init(&c->conn);

    /* Signals arrive through a descriptor that poll() watches, so no handler and no global flag
     * is needed; the shell adds SIGWINCH for readline. */
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGINT);
    sigaddset(&mask, SIGTERM);
    if (c->opts.cmd >= argc)
        sigaddset(&mask, SIGWINCH);
    sigprocmask(SIG_BLOCK, &mask, NULL);
    c->sigfd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
    if (c->sigfd < 0) {
        fprintf(stderr, "artss-cli: signalfd: %s\n", strerror(errno));
        return CLI_NOCONN;
    }

    int status;
    if (c->opts.cmd < argc)
        status = cli_oneshot(c, argc - c->opts.cmd, argv + c->opts.cmd);
    else
        status = cli_shell(c);
    ctlc_close(&c->conn);
    cli_free_names(c);
    close(c->sigfd);
    return status;
}

int main(int argc, char **argv)
{
    struct cli *c = calloc(1, sizeof(*c)); /* 16 kB of buffers: off the stack */
    if (c == NULL) {
        fprintf(stderr, "artss-cli: out of memory\n");
        return CLI_NOCONN;
    }
    int status = run(c, argc, argv);
    free(c);
    return status;
}

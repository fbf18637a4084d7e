/* artss-cli's shell. On a terminal: GNU readline through its callback interface, so one poll()
 * watches the keyboard, the control port and the signals, and asynchronous server lines are
 * printed above the prompt without garbling what the user is typing. With input from a pipe or
 * a file: one command per line, no prompt, the exit status telling whether all were accepted. */
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <readline/history.h>
#include <readline/readline.h>

#include "cli.h"

#define HISTORY_MAX 1000 /* lines kept in ~/.artss_history */
#define QUIT        (-1) /* run_line: the user asked to leave */

/* Readline's line and completion callbacks take no context argument; this pointer is how they
 * reach the shell's state. Set once by cli_shell() for its duration, cleared when it returns. */
static struct cli *rl_cli;

static void print_async(void *ctx, const char *line)
{
    struct cli *c = ctx;
    if (c->prompt_shown) {
        rl_clear_visible_line();
        printf("%s\n", line);
        fflush(stdout);
        rl_on_new_line();
        rl_redisplay();
    } else {
        printf("%s\n", line);
        fflush(stdout);
    }
}

static void print_data(void *ctx, const char *line)
{
    (void)ctx;
    puts(line);
}

static bool is_quit(const char *line)
{
    char w[8];
    if (sscanf(line, " %7s", w) != 1)
        return false;
    if (strcasecmp(w, "quit") != 0 && strcasecmp(w, "exit") != 0)
        return false;
    const char *p = strstr(line, w) + strlen(w);
    p += strspn(p, " \t\r\n");
    return *p == '\0' || *p == '#';
}

/* Checks, sends and answers one line. Returns a CLI_ status for it, or QUIT. */
static int run_line(struct cli *c, const char *line)
{
    if (is_quit(line))
        return QUIT;
    size_t errlen = CL_LINE_MAX + 256;
    char *err = malloc(errlen);
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    int status = CLI_OK;
    if (err == NULL || cmd == NULL) {
        fprintf(stderr, "artss-cli: out of memory\n");
        status = CLI_NOCONN;
        goto out;
    }
    int pr = cl_parse(line, cmd, err, errlen);
    if (pr == 1)
        goto out;
    if (pr < 0) {
        printf("error: %s\n", err);
        status = CLI_REFUSED;
        goto out;
    }
    struct ctlc_handler h = {print_async, print_data, c};
    int r = ctlc_command(&c->conn, line, &h, c->timeout_ms, err, errlen);
    if (r == 1) {
        printf("error: %s\n", err);
        status = CLI_REFUSED;
    } else if (r < 0) {
        fprintf(stderr, "artss-cli: %s\n", err);
        status = CLI_NOCONN;
    } else if (cmd->verb == CL_INIT) {
        cli_fetch_names(c, print_async); /* a new scenario may bring other pool entries */
    }
out:
    fflush(stdout);
    free(cmd);
    free(err);
    return status;
}

static void on_line(char *line)
{
    struct cli *c = rl_cli;
    c->prompt_shown = false;
    if (line == NULL) { /* Ctrl-D */
        printf("\n");
        c->done = true;
        rl_callback_handler_remove(); /* or readline shows the prompt once more */
        return;
    }
    if (line[strspn(line, " \t")] != '\0')
        add_history(line);
    int r = run_line(c, line);
    free(line);
    if (r == QUIT || r == CLI_NOCONN) {
        c->done = true;
        if (r == CLI_NOCONN)
            c->status = CLI_NOCONN;
        rl_callback_handler_remove();
        return;
    }
    c->prompt_shown = true;
}

static char *completion_candidate(const char *text, int state)
{
    struct cli *c = rl_cli;
    if (state == 0)
        c->comp_state = 0;
    const char *m =
        cl_complete_next(&c->comp, text, &c->comp_state, (const char *const *)c->names, c->nnames);
    return m != NULL ? strdup(m) : NULL;
}

static char **complete(const char *text, int start, int end)
{
    (void)start;
    struct cli *c = rl_cli;
    rl_attempted_completion_over = 1; /* never fall back to file names */
    c->comp = cl_complete_context(rl_line_buffer, (size_t)end);
    if (c->comp.kind == CL_COMP_NONE)
        return NULL;
    return rl_completion_matches(text, completion_candidate);
}

/* Prints what the server sent on its own; returns -1 once the connection is gone. */
static int drain(struct cli *c)
{
    char line[CTLC_LINE_MAX + 1], err[512];
    int r;
    while ((r = ctlc_read_line(&c->conn, line, sizeof(line), 0, err, sizeof(err))) > 0)
        print_async(c, line);
    if (r < 0) {
        if (c->prompt_shown) {
            rl_clear_visible_line();
            fflush(stdout); /* readline's output is buffered; clear before stderr writes */
        }
        c->prompt_shown = false;
        fprintf(stderr, "artss-cli: %s\n", err);
        c->status = c->conn.bye[0] != '\0' ? CLI_OK : CLI_NOCONN;
        return -1;
    }
    return 0;
}

static void on_signal(struct cli *c)
{
    struct signalfd_siginfo si;
    while (read(c->sigfd, &si, sizeof(si)) == (ssize_t)sizeof(si)) {
        if (si.ssi_signo == SIGWINCH) {
            rl_resize_terminal();
        } else if (si.ssi_signo == SIGINT) { /* drop the line being typed, as a shell does */
            rl_free_line_state();
            rl_callback_sigcleanup();
            rl_replace_line("", 0);
            rl_crlf();
            rl_on_new_line();
            rl_redisplay();
        } else {
            c->done = true;
        }
    }
}

static int interactive(struct cli *c)
{
    char history[4096] = "";
    const char *home = getenv("HOME");
    if (home != NULL && home[0] != '\0')
        snprintf(history, sizeof(history), "%s/.artss_history", home);
    using_history();
    stifle_history(HISTORY_MAX);
    if (history[0] != '\0')
        read_history(history);

    rl_readline_name = "artss";
    rl_catch_signals = 0; /* signals come through c->sigfd */
    rl_catch_sigwinch = 0;
    rl_completer_word_break_characters = " \t";
    rl_attempted_completion_function = complete;
    rl_variable_bind("completion-ignore-case", "on");
    rl_callback_handler_install("artss> ", on_line);
    c->prompt_shown = true;
    while (!c->done) {
        if (drain(c) < 0)
            break;
        struct pollfd p[3] = {
            {STDIN_FILENO, POLLIN, 0}, {c->conn.fd, POLLIN, 0}, {c->sigfd, POLLIN, 0}};
        if (poll(p, 3, -1) < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        if (p[2].revents & POLLIN)
            on_signal(c);
        if (!c->done && (p[0].revents & (POLLIN | POLLHUP)))
            rl_callback_read_char();
    }
    rl_callback_handler_remove();
    c->prompt_shown = false;
    if (history[0] != '\0') {
        write_history(history);
        history_truncate_file(history, HISTORY_MAX);
    }
    return c->status;
}

/* Commands from a pipe or file: the worst status of all lines (a lost connection stops). */
static int batch(struct cli *c)
{
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    while (c->status != CLI_NOCONN && (n = getline(&line, &cap, stdin)) >= 0) {
        if (n > 0 && line[n - 1] == '\n')
            line[n - 1] = '\0';
        if (drain(c) < 0)
            break;
        int r = run_line(c, line);
        if (r == QUIT)
            break;
        if (r > c->status)
            c->status = r;
    }
    free(line);
    return c->status;
}

int cli_shell(struct cli *c)
{
    if (cli_connect(c) < 0)
        return CLI_NOCONN;
    bool tty = isatty(STDIN_FILENO);
    c->status = CLI_OK;
    rl_cli = c;
    if (tty)
        cli_fetch_names(c, print_async); /* for completion; prints the greeting too */
    int status = tty ? interactive(c) : batch(c);
    rl_cli = NULL;
    return status;
}

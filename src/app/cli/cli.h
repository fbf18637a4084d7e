/* artss-cli's shared state and its two modes: one-shot (a command from the program's arguments)
 * and the shell (interactive with readline, or reading commands from a pipe). */
#ifndef ARTSS_CLI_H
#define ARTSS_CLI_H

#include <stdbool.h>

#include "cli_opts.h"
#include "ctl/cl.h"
#include "ctl/ctl_client.h"
#include "util/exitcode.h"

/* The exit statuses in artss-cli's words (util/exitcode.h): a bad flag is trouble like no
 * connection. */
enum {
    CLI_OK = ARTSS_EXIT_OK,
    CLI_REFUSED = ARTSS_EXIT_FAIL,
    CLI_NOCONN = ARTSS_EXIT_TROUBLE,
    CLI_USAGE = ARTSS_EXIT_TROUBLE
};

struct cli {
    struct cli_opts opts;
    struct ctlc conn;
    int timeout_ms;
    int sigfd;    /* signalfd for SIGINT, SIGTERM (and SIGWINCH in the shell) */
    char **names; /* data-pool names for tab completion, from 'list' */
    int nnames;
    bool prompt_shown; /* readline's prompt is on screen: async output must go around it */
    bool done;
    int status;          /* exit status so far */
    struct cl_comp comp; /* the completion in progress */
    int comp_state;
};

int cli_connect(struct cli *c);
/* Refreshes the pool names for completion with a 'list' command, handing asynchronous lines
 * that arrive meanwhile to ASYNC (may be NULL). Quiet on failure; returns ctlc_command's value. */
int cli_fetch_names(struct cli *c, void (*async)(void *ctx, const char *line));
void cli_free_names(struct cli *c);

int cli_oneshot(struct cli *c, int nwords, char *const *words);
int cli_shell(struct cli *c);

#endif

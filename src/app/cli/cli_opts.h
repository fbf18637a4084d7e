/* artss-cli's command line: the flags (--host, --port, --timeout, --count, --help), the
 * ARTSS_CONTROL environment variable, and joining the remaining words into one command line.
 * Pure functions, so the unit tests can check them without a terminal or a server. */
#ifndef ARTSS_CLI_OPTS_H
#define ARTSS_CLI_OPTS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#define CLI_TIMEOUT_S 5.0 /* default for connecting and for each reply */

struct cli_opts {
    char host[256];
    int port;
    double timeout_s;
    long count;   /* --count: stop a one-shot watch after this many lines; 0 = until a signal */
    bool help;    /* --help given */
    bool version; /* --version given */
    int cmd;      /* argv index of the first command word; argc when there is none */
};

/* Fills o from the defaults, then ENV_CONTROL (the value of ARTSS_CONTROL, may be NULL), then the
 * flags in argv, which win. Flags end at the first word that is not one (or after "--"). Returns
 * 0, or -1 with a message in err. */
int cli_parse_args(int argc, char *const *argv, const char *env_control, struct cli_opts *o,
                   char *err, size_t errlen);

/* Joins WORDS into one control-language line, quoting the words that need it (empty, or holding
 * blanks, quotes, backslashes or '#'), so that "artss-cli get 'A B'" sends get "A B". Returns 0,
 * or -1 when the line would be longer than len - 1. */
int cli_join(int n, char *const *words, char *buf, size_t len);

void cli_usage(FILE *f);

#endif

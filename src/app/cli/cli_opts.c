/* artss-cli's flags and the one-shot command line (see cli_opts.h). */
#include "cli_opts.h"

#include <stdlib.h>
#include <string.h>

#include "ctl/cl.h"
#include "ctl/ctl_client.h"

void cli_usage(FILE *f)
{
    fprintf(f,
            "usage: artss-cli [FLAGS] [COMMAND [ARGUMENT...]]\n"
            "Talks the ARTSS control language to a running artss simulator.\n"
            "Without COMMAND: an interactive shell (prompt 'artss> ', history in "
            "~/.artss_history,\n"
            "tab completion; 'quit', 'exit' or Ctrl-D leaves). With COMMAND: sends that one "
            "command,\n"
            "prints the reply and exits.\n"
            "\n"
            "flags:\n"
            "  --host H      control-port host name or address (default %s)\n"
            "  --port P      control-port TCP port (default %d)\n"
            "  --timeout S   seconds to wait for the connection and for each reply\n"
            "                (default %g, from 0.1 to 3600)\n"
            "  --count N     one-shot 'watch': exit after N '* watch' lines (default 0: run\n"
            "                until SIGINT or SIGTERM)\n"
            "  --version     print the version and exit\n"
            "  -h, --help    print this help and exit\n"
            "\n"
            "environment:\n"
            "  ARTSS_CONTROL=HOST:PORT   default host and port (the flags win)\n"
            "\n"
            "exit status: 0 done, 1 the command was refused (by the server or as a syntax\n"
            "error), 2 bad flags, no connection or the connection was lost.\n"
            "'artss-cli help' lists the commands; docs/control-language.md describes them.\n",
            CTLC_HOST, CTLC_PORT, CLI_TIMEOUT_S);
}

/* The value of flag NAME at argv[*i]: "--name=V" or "--name V". NULL when this is not NAME. */
static const char *flag_value(int argc, char *const *argv, int *i, const char *name, bool *missing)
{
    const char *a = argv[*i];
    size_t n = strlen(name);
    if (strncmp(a, name, n) != 0)
        return NULL;
    if (a[n] == '=')
        return a + n + 1;
    if (a[n] != '\0')
        return NULL;
    if (*i + 1 >= argc) {
        *missing = true;
        return NULL;
    }
    return argv[++*i];
}

static int parse_double(const char *s, double min, double max, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !(v >= min && v <= max))
        return -1;
    *out = v;
    return 0;
}

int cli_parse_args(int argc, char *const *argv, const char *env_control, struct cli_opts *o,
                   char *err, size_t errlen)
{
    memset(o, 0, sizeof(*o));
    snprintf(o->host, sizeof(o->host), "%s", CTLC_HOST);
    o->port = CTLC_PORT;
    o->timeout_s = CLI_TIMEOUT_S;
    if (env_control != NULL && env_control[0] != '\0') {
        char why[200];
        if (ctlc_parse_endpoint(env_control, o->host, sizeof(o->host), &o->port, why, sizeof(why)) <
            0) {
            snprintf(err, errlen, "ARTSS_CONTROL: %s", why);
            return -1;
        }
    }
    int i = 1;
    for (; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--") == 0) {
            i++;
            break;
        }
        if (strncmp(a, "--", 2) != 0)
            break;
        bool missing = false;
        const char *v;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            o->help = true;
        } else if (strcmp(a, "--version") == 0) {
            o->version = true;
        } else if ((v = flag_value(argc, argv, &i, "--host", &missing)) != NULL) {
            if (v[0] == '\0' || strlen(v) >= sizeof(o->host)) {
                snprintf(err, errlen, "--host: expected a host name or address, got '%s'", v);
                return -1;
            }
            snprintf(o->host, sizeof(o->host), "%s", v);
        } else if (!missing && (v = flag_value(argc, argv, &i, "--port", &missing)) != NULL) {
            if (ctlc_parse_port(v, &o->port) < 0) {
                snprintf(err, errlen, "--port: expected a number from 1 to 65535, got '%s'", v);
                return -1;
            }
        } else if (!missing && (v = flag_value(argc, argv, &i, "--timeout", &missing)) != NULL) {
            if (parse_double(v, 0.1, 3600, &o->timeout_s) < 0) {
                snprintf(err, errlen, "--timeout: expected seconds from 0.1 to 3600, got '%s'", v);
                return -1;
            }
        } else if (!missing && (v = flag_value(argc, argv, &i, "--count", &missing)) != NULL) {
            double c;
            if (parse_double(v, 1, 1e9, &c) < 0 || c != (double)(long)c) {
                snprintf(err, errlen,
                         "--count: expected a whole number from 1 to 1000000000, got '%s'", v);
                return -1;
            }
            o->count = (long)c;
        } else if (missing) {
            snprintf(err, errlen, "%s needs a value", a);
            return -1;
        } else {
            snprintf(err, errlen, "unknown flag '%s' (try --help)", a);
            return -1;
        }
    }
    o->cmd = i;
    return 0;
}

static bool needs_quotes(const char *w)
{
    if (*w == '\0')
        return true;
    for (; *w; w++) {
        if (*w == ' ' || *w == '\t' || *w == '"' || *w == '\\' || *w == '#')
            return true;
    }
    return false;
}

int cli_join(int n, char *const *words, char *buf, size_t len)
{
    size_t used = 0;
    if (len == 0)
        return -1;
    buf[0] = '\0';
    for (int i = 0; i < n; i++) {
        const char *w = words[i];
        bool q = needs_quotes(w);
        /* Worst case: every character escaped, two quotes and the separating blank. */
        if (used + 2 * strlen(w) + 4 > len)
            return -1;
        if (i > 0)
            buf[used++] = ' ';
        if (q)
            buf[used++] = '"';
        for (; *w; w++) {
            if (q && (*w == '"' || *w == '\\'))
                buf[used++] = '\\';
            buf[used++] = *w;
        }
        if (q)
            buf[used++] = '"';
        buf[used] = '\0';
    }
    return 0;
}

/* artss-xpdsim: a Ku-band transponder emulator speaking the M&C protocol of
 * docs/transponder-link.md on a pseudo-terminal, so that the simulator's serial link can be run
 * and tested end to end without hardware. Prints the pty path ("pty /dev/pts/N"), then serves
 * requests until stdin closes or `quit`. Lines on stdin steer it for tests and demonstrations:
 * `mute` / `unmute` (stop / resume replying), `garble` / `clean` (corrupt / fix the checksums),
 * `quit`. */
#define _XOPEN_SOURCE 600
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "iface/xpd_serial.h"
#include "util/exitcode.h"
#include "xpdsim_unit.h"

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void usage(FILE *f)
{
    fputs("usage: artss-xpdsim [--receivers N] [--channels N] [--gain STEP] [--baud B]\n"
          "Emulates a Ku-band transponder's serial M&C port on a pseudo-terminal and prints\n"
          "its path (\"pty /dev/pts/N\"); run artss with --xpd-device on that path.\n"
          "  --receivers N   1 to 4 (default 2)\n"
          "  --channels N    1 to 12 (default 4)\n"
          "  --gain STEP     initial gain step of every channel, 0 to 15 (default 12)\n"
          "  --baud B        line speed set on the pty (default 9600)\n"
          "  --version       print the version and exit\n"
          "  -h, --help      print this help and exit\n"
          "stdin: mute | unmute | garble | clean | quit\n"
          "Exit status: 0 stopped by quit or end of input, 2 bad usage or no pseudo-terminal.\n",
          f);
}

/* A whole number from S for option NAME, or -1 with the reason on stderr. */
static int number(const char *name, const char *s, long *out)
{
    char *end;
    *out = strtol(s, &end, 10);
    if (end == s || *end != '\0' || *out < 0) {
        fprintf(stderr, "artss-xpdsim: --%s: expected a whole number, got '%s'\n", name, s);
        return -1;
    }
    return 0;
}

struct emu {
    int master;
    int muted, garbled;
    struct xps_unit unit;
    char in[XPD_LINE_MAX * 2];
    size_t inlen;
    unsigned long requests, replies;
};

static void reply(struct emu *e, const char *body)
{
    char line[XPD_LINE_MAX];
    size_t n = xpd_frame(body, line, sizeof(line));
    if (n == 0 || e->muted)
        return;
    if (e->garbled)
        line[n - 3] = line[n - 3] == '0' ? '1' : '0'; /* one wrong checksum digit */
    if (write(e->master, line, n) == (ssize_t)n)
        e->replies++;
}

static void serve(struct emu *e)
{
    ssize_t n = read(e->master, e->in + e->inlen, sizeof(e->in) - 1 - e->inlen);
    if (n <= 0)
        return; /* EIO while no one holds the slave open: nothing to do */
    e->inlen += (size_t)n;
    e->in[e->inlen] = 0;
    char *start = e->in, *nl;
    while ((nl = strchr(start, '\n')) != NULL) {
        *nl = 0;
        char body[XPD_LINE_MAX], out[XPD_LINE_MAX];
        if (xpd_unframe(start, body, sizeof(body)) == 0) {
            e->requests++;
            if (xps_handle(&e->unit, body, out, sizeof(out)) == 0)
                reply(e, out);
        }
        start = nl + 1;
    }
    size_t rest = strlen(start);
    memmove(e->in, start, rest);
    e->inlen = rest >= sizeof(e->in) - 1 ? 0 : rest;
}

static int control(struct emu *e)
{
    char buf[256];
    ssize_t n = read(0, buf, sizeof(buf) - 1);
    if (n <= 0)
        return -1;
    buf[n] = 0;
    for (char *l = strtok(buf, "\r\n"); l != NULL; l = strtok(NULL, "\r\n")) {
        if (strcmp(l, "mute") == 0)
            e->muted = 1;
        else if (strcmp(l, "unmute") == 0)
            e->muted = 0;
        else if (strcmp(l, "garble") == 0)
            e->garbled = 1;
        else if (strcmp(l, "clean") == 0)
            e->garbled = 0;
        else if (strcmp(l, "quit") == 0)
            return -1;
        else {
            fprintf(stderr, "artss-xpdsim: unknown control '%s' (mute unmute garble clean quit)\n",
                    l);
            continue;
        }
        printf("ok %s\n", l);
        fflush(stdout);
    }
    return 0;
}

int main(int argc, char **argv)
{
    static const struct option longs[] = {{"receivers", required_argument, NULL, 'r'},
                                          {"channels", required_argument, NULL, 'c'},
                                          {"gain", required_argument, NULL, 'g'},
                                          {"baud", required_argument, NULL, 'b'},
                                          {"version", no_argument, NULL, 'V'},
                                          {"help", no_argument, NULL, 'h'},
                                          {NULL, 0, NULL, 0}};
    long nrx = 2, nch = 4, gain = 12, baud = 9600;
    int ch;
    while ((ch = getopt_long(argc, argv, "h", longs, NULL)) != -1) {
        switch (ch) {
        case 'r':
            if (number("receivers", optarg, &nrx) != 0)
                return ARTSS_EXIT_TROUBLE;
            break;
        case 'c':
            if (number("channels", optarg, &nch) != 0)
                return ARTSS_EXIT_TROUBLE;
            break;
        case 'g':
            if (number("gain", optarg, &gain) != 0)
                return ARTSS_EXIT_TROUBLE;
            break;
        case 'b':
            if (number("baud", optarg, &baud) != 0)
                return ARTSS_EXIT_TROUBLE;
            break;
        case 'V':
            printf("artss-xpdsim %s\n", ARTSS_VERSION);
            return ARTSS_EXIT_OK;
        case 'h':
            usage(stdout);
            return ARTSS_EXIT_OK;
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss-xpdsim: see artss-xpdsim --help\n");
            return ARTSS_EXIT_TROUBLE;
        }
    }
    if (nrx < 1 || nrx > XPD_MAX_RX || nch < 1 || nch > XPD_MAX_CH || gain < 0 || gain > 15) {
        fprintf(stderr, "artss-xpdsim: receivers 1-4, channels 1-12, gain 0-15\n");
        return ARTSS_EXIT_TROUBLE;
    }
    struct emu e;
    memset(&e, 0, sizeof(e));
    xps_init(&e.unit, (unsigned)nrx, (unsigned)nch, (unsigned)gain);
    e.master = posix_openpt(O_RDWR | O_NOCTTY);
    if (e.master < 0 || grantpt(e.master) != 0 || unlockpt(e.master) != 0) {
        fprintf(stderr, "artss-xpdsim: cannot create a pseudo-terminal: %s\n", strerror(errno));
        return ARTSS_EXIT_TROUBLE;
    }
    const char *path = ptsname(e.master);
    /* Hold the slave open in raw mode so that nothing is echoed back before artss opens it and
     * the master does not see a hang-up while artss re-opens. */
    char err[200];
    int slave = path != NULL ? open(path, O_RDWR | O_NOCTTY) : -1;
    if (slave < 0 || xpd_serial_setup(slave, (unsigned)baud, 0, 1, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss-xpdsim: cannot set up %s: %s\n", path ? path : "the pty",
                slave < 0 ? strerror(errno) : err);
        return ARTSS_EXIT_TROUBLE;
    }
    fcntl(e.master, F_SETFL, fcntl(e.master, F_GETFL) | O_NONBLOCK);
    signal(SIGPIPE, SIG_IGN);
    printf("pty %s\n", path);
    fflush(stdout);
    double t = now_s();
    for (;;) {
        struct pollfd p[2] = {{.fd = e.master, .events = POLLIN}, {.fd = 0, .events = POLLIN}};
        int r = poll(p, 2, 100);
        double t1 = now_s();
        xps_advance(&e.unit, t1 - t);
        t = t1;
        if (r < 0 && errno != EINTR)
            break;
        if (p[0].revents & POLLIN)
            serve(&e);
        if ((p[1].revents & (POLLIN | POLLHUP)) && control(&e) != 0)
            break;
    }
    fprintf(stderr, "artss-xpdsim: %lu requests, %lu replies\n", e.requests, e.replies);
    close(slave);
    close(e.master);
    return 0;
}

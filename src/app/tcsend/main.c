/* artss-tcsend: builds an ARTSS telecommand packet from a mnemonic and a value with the
 * spacecraft's tc.yaml (the same builder the control language's `tc` uses) and sends it to the
 * simulator's TC port, or prints it as hex. */
#include <arpa/inet.h>
#include <errno.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "config/cfg.h"
#include "ctl/ctl_client.h"
#include "link/lk_cltu.h"
#include "link/lk_tcframe.h"
#include "tmtc/tc.h"
#include "tmtc/tcdb.h"

static void usage(FILE *o)
{
    fprintf(o,
            "usage: artss-tcsend [options] MNEMONIC [VALUE]\n"
            "Builds the CCSDS TC packet of MNEMONIC (VALUE: a state name, or a number in the\n"
            "command's engineering unit; for TC_ARM the mnemonic of the command to arm) and\n"
            "sends it to the simulator's TC port. In the ccsds link profile the packet goes in a\n"
            "Type-BD TC frame (COP-1 bypass) inside a CLTU.\n"
            "  --to [tcp:|udp:]HOST:PORT  where to send (default 127.0.0.1:5102)\n"
            "  --link VARIANT      link profile link-VARIANT.yaml (default: the spacecraft's\n"
            "                      link.yaml)\n"
            "  --hex               print the packet as hex instead of sending it\n"
            "  --seq N             packet sequence count (default 0)\n"
            "  --db DIR            directory holding tc.yaml\n"
            "  --spacecraft NAME   use DATA/spacecraft/NAME (default artss-geo); DATA is\n"
            "                      $ARTSS_DATA_DIR or %s\n"
            "  --list              list the commands and exit\n"
            "  --help              this text\n"
            "Exit status: 0 the simulator took it in, 1 refused (e.g. its TC port is full) or\n"
            "not delivered, 2 usage or database error. Whether the command was then accepted\n"
            "shows in TC_ACC_COUNT / TC_LAST_REJECT and in the event log.\n",
            ARTSS_DATA_DIR);
}

/* The TC port says nothing unless it turns the connection away: then one line of text. Waits up
 * to ms for it; returns 1 (and prints it) when refused, or closed before we sent (sent false),
 * 0 otherwise. */
static int refused(int fd, int ms, bool sent)
{
    struct pollfd p = {.fd = fd, .events = POLLIN};
    if (poll(&p, 1, ms) <= 0)
        return 0;
    char msg[200];
    ssize_t r = recv(fd, msg, sizeof(msg) - 1, MSG_DONTWAIT);
    if (r > 0) {
        msg[r] = '\0';
        fprintf(stderr, "artss-tcsend: %s%s", msg, msg[r - 1] == '\n' ? "" : "\n");
        return 1;
    }
    if (r == 0 && sent)
        return 0; /* it read everything and closed after us */
    if (r == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) {
        fprintf(stderr, "artss-tcsend: the simulator closed the connection: not sent\n");
        return 1;
    }
    return 0;
}

static int send_udp(const char *hostport, const uint8_t *b, size_t n)
{
    char host[64];
    uint16_t port;
    bool udp;
    struct sockaddr_in sa = {.sin_family = AF_INET};
    if (cfg_parse_link_addr(hostport, &udp, host, sizeof(host), &port) != 0 ||
        inet_pton(AF_INET, strcmp(host, "localhost") == 0 ? "127.0.0.1" : host, &sa.sin_addr) !=
            1) {
        fprintf(stderr, "artss-tcsend: --to '%s': expected udp:IPv4-HOST:PORT\n", hostport);
        return -1;
    }
    sa.sin_port = htons(port);
    int fd = socket(AF_INET, SOCK_DGRAM, 0);
    ssize_t w = fd < 0 ? -1 : sendto(fd, b, n, 0, (struct sockaddr *)&sa, sizeof(sa));
    if (w != (ssize_t)n)
        fprintf(stderr, "artss-tcsend: udp %s: %s\n", hostport, strerror(errno));
    if (fd >= 0)
        close(fd);
    return w == (ssize_t)n ? 0 : -1;
}

static int send_tcp(const char *hostport, const uint8_t *b, size_t n)
{
    char err[300];
    if (strncmp(hostport, "udp:", 4) == 0)
        return send_udp(hostport, b, n);
    if (strncmp(hostport, "tcp:", 4) == 0)
        hostport += 4;
    int fd = ctlc_dial(hostport, 5000, err, sizeof(err));
    if (fd < 0) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
        return -1;
    }
    if (refused(fd, 150, false)) {
        close(fd);
        return -1;
    }
    size_t off = 0;
    while (off < n) {
        ssize_t w = write(fd, b + off, n - off);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            fprintf(stderr, "artss-tcsend: write: %s\n", strerror(errno));
            close(fd);
            return -1;
        }
        off += (size_t)w;
    }
    /* Done sending: the simulator closes when it has read everything, or refuses in words. */
    shutdown(fd, SHUT_WR);
    int rc = refused(fd, 2000, true) ? -1 : 0;
    close(fd);
    return rc;
}

int main(int argc, char **argv)
{
    const char *to = "127.0.0.1:5102", *dbdir = NULL, *sc = "artss-geo";
    const char *mnemonic = NULL, *value = NULL, *link = NULL;
    bool hex = false, list = false;
    long seq = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        bool more = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--to") == 0 && more) {
            to = argv[++i];
        } else if (strcmp(a, "--link") == 0 && more) {
            link = argv[++i];
        } else if (strcmp(a, "--db") == 0 && more) {
            dbdir = argv[++i];
        } else if (strcmp(a, "--spacecraft") == 0 && more) {
            sc = argv[++i];
        } else if (strcmp(a, "--seq") == 0 && more) {
            seq = strtol(argv[++i], NULL, 10);
        } else if (strcmp(a, "--hex") == 0) {
            hex = true;
        } else if (strcmp(a, "--list") == 0) {
            list = true;
        } else if (a[0] == '-' && a[1] == '-') {
            fprintf(stderr, "artss-tcsend: unknown or incomplete option '%s'\n", a);
            usage(stderr);
            return 2;
        } else if (mnemonic == NULL) {
            mnemonic = a;
        } else if (value == NULL) {
            value = a;
        } else {
            fprintf(stderr, "artss-tcsend: too many arguments\n");
            return 2;
        }
    }
    if (seq < 0 || seq > 0x3FFF) {
        fprintf(stderr, "artss-tcsend: --seq is 0 to 16383\n");
        return 2;
    }
    char dir[1024], path[1100], err[1024];
    if (dbdir != NULL) {
        snprintf(dir, sizeof(dir), "%s", dbdir);
    } else {
        const char *data = getenv("ARTSS_DATA_DIR");
        snprintf(dir, sizeof(dir), "%s/spacecraft/%s", data ? data : ARTSS_DATA_DIR, sc);
    }
    snprintf(path, sizeof(path), "%s/tc.yaml", dir);
    struct lk_profile prof;
    struct tcdb *db = malloc(sizeof(*db));
    if (db == NULL)
        return 2;
    int rc = 2;
    if (tcdb_load(path, db, err, sizeof(err)) != 0 ||
        lk_profile_load(dir, link, &prof, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
        goto out;
    }
    if (list) {
        for (int i = 0; i < db->ncmds; i++)
            printf("%-16s 0x%04X %s%s\n", db->c[i].mnemonic, db->c[i].opcode,
                   db->c[i].critical ? "[critical] " : "", db->c[i].desc);
        rc = 0;
        goto out;
    }
    if (mnemonic == NULL) {
        usage(stderr);
        goto out;
    }
    uint8_t pkt[LK_CLTU_MAX];
    size_t n =
        tc_build_packet(db, mnemonic, value, (uint16_t)seq, pkt, sizeof(pkt), err, sizeof(err));
    if (n == 0) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
        goto out;
    }
    if (prof.kind == LK_PROFILE_CCSDS) {
        /* Bypass: a one-shot tool keeps no COP-1 sequence state between runs. */
        uint8_t frame[LK_TCF_MAX];
        struct lk_tcf_hdr h = {.bypass = true, .scid = prof.scid, .vcid = prof.tc_vc};
        size_t fl = lk_tcf_build(&prof, &h, pkt, n, frame, sizeof(frame));
        n = fl > 0 ? lk_cltu_encode(&prof, frame, fl, pkt, sizeof(pkt)) : 0;
    }
    if (hex) {
        for (size_t k = 0; k < n; k++)
            printf("%02X", pkt[k]);
        printf("\n");
        rc = 0;
    } else {
        rc = send_tcp(to, pkt, n) == 0 ? 0 : 1;
    }
out:
    free(db);
    return rc;
}

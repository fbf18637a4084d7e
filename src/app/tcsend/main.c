/* artss-tcsend: builds an ARTSS telecommand packet from a mnemonic and a value with the
 * spacecraft's tc.yaml (the same builder the control language's `tc` uses) and sends it to the
 * simulator's TC port, or prints it as hex. */
#include <arpa/inet.h>
#include <errno.h>
#include <getopt.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "config/cfg.h"
#include "config/paths.h"
#include "ctl/ctl_client.h"
#include "link/lk_cltu.h"
#include "link/lk_tcframe.h"
#include "tmtc/tc.h"
#include "tmtc/tcdb.h"
#include "util/exitcode.h"

static void usage(FILE *o)
{
    fputs("usage: artss-tcsend [OPTION]... MNEMONIC [VALUE]\n"
          "       artss-tcsend [OPTION]... --list\n"
          "Builds the CCSDS TC packet of MNEMONIC (VALUE: a state name, or a number in the\n"
          "command's engineering unit; for TC_ARM the mnemonic of the command to arm) and\n"
          "sends it to the simulator's TC port. In the ccsds link profile the packet goes in a\n"
          "Type-BD TC frame (COP-1 bypass) inside a CLTU. Options come before MNEMONIC.\n"
          "  --to [tcp:|udp:]HOST:PORT  where to send (default 127.0.0.1:5102)\n"
          "  --link VARIANT      link profile link-VARIANT.yaml (default: the spacecraft's\n"
          "                      link.yaml)\n"
          "  --scid N            spacecraft id N in the TC frame, in place of the link\n"
          "                      profile's (a shared port: a fleet member's spacecraft_id)\n"
          "  --apid-offset N     APID moved by N (a shared port: a member's apid_offset)\n"
          "  --hex               print the packet as hex instead of sending it\n"
          "  --seq N             packet sequence count, 0 to 16383 (default 0)\n"
          "  --db DIR            directory holding tc.yaml (default DATA/spacecraft/NAME)\n"
          "  --spacecraft NAME   the spacecraft (default artss-geo)\n"
          "  --data-dir DATA     data directory (default: $ARTSS_DATA_DIR, else the data/\n"
          "                      beside the program)\n"
          "  --list              list the commands and exit\n"
          "  --version           print the version and exit\n"
          "  -h, --help          print this help and exit\n"
          "Exit status: 0 the simulator took it in (or it was printed), 1 the database check\n"
          "refused it (unknown mnemonic, value out of range), 2 bad usage, a database that\n"
          "does not load, no connection, or the simulator turned the connection away (its TC\n"
          "port is full).\n"
          "Whether the command was then accepted shows in TC_ACC_COUNT / TC_LAST_REJECT and\n"
          "in the event log.\n",
          o);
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
    static const struct option longs[] = {
        {"to", required_argument, NULL, 't'},
        {"link", required_argument, NULL, 'L'},
        {"hex", no_argument, NULL, 'x'},
        {"scid", required_argument, NULL, 'S'},
        {"apid-offset", required_argument, NULL, 'A'},
        {"seq", required_argument, NULL, 's'},
        {"db", required_argument, NULL, 'd'},
        {"spacecraft", required_argument, NULL, 'c'},
        {"data-dir", required_argument, NULL, 'D'},
        {"list", no_argument, NULL, 'l'},
        {"version", no_argument, NULL, 'V'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *to = "127.0.0.1:5102", *dbdir = NULL, *sc = "artss-geo", *data = NULL;
    const char *link = NULL;
    bool hex = false, list = false;
    long seq = 0, scid = -1, apid_offset = 0;
    int ch;
    /* '+': options stop at MNEMONIC, so that a negative VALUE is not taken for one. */
    while ((ch = getopt_long(argc, argv, "+h", longs, NULL)) != -1) {
        char *end;
        switch (ch) {
        case 't':
            to = optarg;
            break;
        case 'L':
            link = optarg;
            break;
        case 'x':
            hex = true;
            break;
        case 's':
            seq = strtol(optarg, &end, 10);
            if (end == optarg || *end != '\0' || seq < 0 || seq > 0x3FFF) {
                fprintf(stderr, "artss-tcsend: --seq: expected 0 to 16383, got '%s'\n", optarg);
                return ARTSS_EXIT_TROUBLE;
            }
            break;
        case 'S':
        case 'A': {
            long *v = ch == 'S' ? &scid : &apid_offset, top = ch == 'S' ? 1023 : 2046;
            *v = strtol(optarg, &end, 0);
            if (end == optarg || *end != '\0' || *v < 0 || *v > top) {
                fprintf(stderr, "artss-tcsend: --%s: expected 0 to %ld, got '%s'\n",
                        ch == 'S' ? "scid" : "apid-offset", top, optarg);
                return ARTSS_EXIT_TROUBLE;
            }
            break;
        }
        case 'd':
            dbdir = optarg;
            break;
        case 'c':
            sc = optarg;
            break;
        case 'D':
            data = optarg;
            break;
        case 'l':
            list = true;
            break;
        case 'V':
            printf("artss-tcsend %s\n", ARTSS_VERSION);
            return ARTSS_EXIT_OK;
        case 'h':
            usage(stdout);
            return ARTSS_EXIT_OK;
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss-tcsend: see artss-tcsend --help\n");
            return ARTSS_EXIT_TROUBLE;
        }
    }
    const char *mnemonic = optind < argc ? argv[optind] : NULL;
    const char *value = optind + 1 < argc ? argv[optind + 1] : NULL;
    if (optind + 2 < argc || (mnemonic == NULL && !list)) {
        fprintf(stderr, "artss-tcsend: %s (see artss-tcsend --help)\n",
                mnemonic == NULL ? "give a MNEMONIC, or --list" : "too many arguments");
        return ARTSS_EXIT_TROUBLE;
    }
    char dir[CFG_PATH_MAX + 64], path[CFG_PATH_MAX + 80], err[1024], data_dir[CFG_PATH_MAX];
    if (dbdir != NULL) {
        snprintf(dir, sizeof(dir), "%s", dbdir);
    } else if ((data = paths_data_dir(data, data_dir, sizeof(data_dir), err, sizeof(err))) ==
               NULL) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    } else {
        snprintf(dir, sizeof(dir), "%s/spacecraft/%s", data, sc);
    }
    snprintf(path, sizeof(path), "%s/tc.yaml", dir);
    struct lk_profile prof;
    struct tcdb *db = malloc(sizeof(*db));
    if (db == NULL) {
        fprintf(stderr, "artss-tcsend: out of memory\n");
        return ARTSS_EXIT_TROUBLE;
    }
    int rc = ARTSS_EXIT_TROUBLE;
    if (tcdb_load(path, db, err, sizeof(err)) != 0 ||
        lk_profile_load(dir, link, &prof, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
        goto out;
    }
    if (db->apid + apid_offset > 2046) {
        fprintf(stderr, "artss-tcsend: --apid-offset %ld moves APID %u past 2046\n", apid_offset,
                db->apid);
        goto out;
    }
    db->apid = (uint16_t)(db->apid + apid_offset);
    if (scid >= 0)
        prof.scid = (uint16_t)scid;
    if (list) {
        for (int i = 0; i < db->ncmds; i++)
            printf("%-16s 0x%04X %s%s\n", db->c[i].mnemonic, db->c[i].opcode,
                   db->c[i].critical ? "[critical] " : "", db->c[i].desc);
        rc = ARTSS_EXIT_OK;
        goto out;
    }
    uint8_t pkt[LK_CLTU_MAX];
    size_t n =
        tc_build_packet(db, mnemonic, value, (uint16_t)seq, pkt, sizeof(pkt), err, sizeof(err));
    if (n == 0) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
        rc = ARTSS_EXIT_FAIL;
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
        rc = ARTSS_EXIT_OK;
    } else {
        rc = send_tcp(to, pkt, n) == 0 ? ARTSS_EXIT_OK : ARTSS_EXIT_TROUBLE;
    }
out:
    free(db);
    return rc;
}

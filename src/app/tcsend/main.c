/* artss-tcsend: builds an ARTSS telecommand packet from a mnemonic and a value with the
 * spacecraft's tc.yaml (the same builder the control language's `tc` uses) and sends it to the
 * simulator's TC port, or prints it as hex. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ctl/ctl_client.h"
#include "tmtc/tc.h"
#include "tmtc/tcdb.h"

static void usage(FILE *o)
{
    fprintf(o,
            "usage: artss-tcsend [options] MNEMONIC [VALUE]\n"
            "Builds the CCSDS TC packet of MNEMONIC (VALUE: a state name, or a number in the\n"
            "command's engineering unit; for TC_ARM the mnemonic of the command to arm) and\n"
            "sends it over TCP.\n"
            "  --to HOST:PORT      where to send (default 127.0.0.1:5102)\n"
            "  --hex               print the packet as hex instead of sending it\n"
            "  --seq N             packet sequence count (default 0)\n"
            "  --db DIR            directory holding tc.yaml\n"
            "  --spacecraft NAME   use DATA/spacecraft/NAME (default artss-geo); DATA is\n"
            "                      $ARTSS_DATA_DIR or %s\n"
            "  --list              list the commands and exit\n"
            "  --help              this text\n",
            ARTSS_DATA_DIR);
}

static int send_tcp(const char *hostport, const uint8_t *b, size_t n)
{
    char err[300];
    int fd = ctlc_dial(hostport, 5000, err, sizeof(err));
    if (fd < 0) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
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
    close(fd);
    return 0;
}

int main(int argc, char **argv)
{
    const char *to = "127.0.0.1:5102", *dbdir = NULL, *sc = "artss-geo";
    const char *mnemonic = NULL, *value = NULL;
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
    char path[1100], err[1024];
    if (dbdir != NULL) {
        snprintf(path, sizeof(path), "%s/tc.yaml", dbdir);
    } else {
        const char *data = getenv("ARTSS_DATA_DIR");
        snprintf(path, sizeof(path), "%s/spacecraft/%s/tc.yaml", data ? data : ARTSS_DATA_DIR, sc);
    }
    struct tcdb *db = malloc(sizeof(*db));
    if (db == NULL)
        return 2;
    int rc = 2;
    if (tcdb_load(path, db, err, sizeof(err)) != 0) {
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
    uint8_t pkt[64];
    size_t n =
        tc_build_packet(db, mnemonic, value, (uint16_t)seq, pkt, sizeof(pkt), err, sizeof(err));
    if (n == 0) {
        fprintf(stderr, "artss-tcsend: %s\n", err);
        goto out;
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

/* artss-tmdump: reads ARTSS telemetry (CCSDS TM packets) from a TCP port or a file, checks it and
 * prints engineering values decoded with the spacecraft's tm.yaml. Also lists the parameters and
 * exports the databases as XTCE. */
#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "dump.h"
#include "config/cfg.h"
#include "config/paths.h"
#include "ctl/ctl_client.h"
#include "link/lk_demux.h"
#include "tmtc/tcdb.h"
#include "tmtc/tmdb.h"
#include "tmtc/xtce.h"
#include "util/exitcode.h"

static void usage(FILE *o)
{
    fputs("usage: artss-tmdump [OPTION]... (--file F | --connect HOST:PORT | --udp HOST:PORT)\n"
          "       artss-tmdump [OPTION]... --list | --export-xtce FILE\n"
          "Checks a stream of ARTSS telemetry packets (headers, CRC, sync, minor frame IDs,\n"
          "frame counters, sequence counts) and prints engineering values.\n"
          "  --file F            read concatenated packets from file F ('-' = stdin)\n"
          "  --connect H:P       read from the TCP telemetry port H:P (e.g. 127.0.0.1:5101)\n"
          "  --udp H:P           receive telemetry datagrams on H:P (artss --tm udp:H:P)\n"
          "  --link VARIANT      link profile link-VARIANT.yaml (default: the spacecraft's\n"
          "                      link.yaml); profile ccsds reads TM transfer frames\n"
          "  --scid N            a shared port: decode the TM frames of spacecraft id N,\n"
          "                      skip (and count) other spacecraft's (profile ccsds)\n"
          "  --apid-offset N     a shared port: the spacecraft's APIDs are moved by N (its\n"
          "                      fleet apid_offset); other spacecraft's packets are skipped\n"
          "  --db DIR            directory holding tm.yaml (and tc.yaml) (default\n"
          "                      DATA/spacecraft/NAME)\n"
          "  --spacecraft NAME   the spacecraft (default artss-geo)\n"
          "  --data-dir DATA     data directory (default: $ARTSS_DATA_DIR, else the data/\n"
          "                      beside the program)\n"
          "  --major             print each complete major frame (25 minor frames) instead of\n"
          "                      every minor frame\n"
          "  --raw               print raw counts beside engineering values\n"
          "  --quiet             print only problems and the summary\n"
          "  --count N           stop after N packets\n"
          "  --list              list the parameters (number, name, position, source) and exit\n"
          "  --export-xtce FILE  write tm.yaml and tc.yaml as an XTCE 1.2 document and exit\n"
          "  --version           print the version and exit\n"
          "  -h, --help          print this help and exit\n"
          "Exit status: 0 clean stream, 1 bad packets, gaps or skipped bytes seen, 2 bad usage,\n"
          "a database that does not load, no connection (or the TM port turned it away), or an\n"
          "I/O error.\n",
          o);
}

static int open_tcp(const char *hostport)
{
    char err[300];
    int fd = ctlc_dial(hostport, 5000, err, sizeof(err));
    if (fd < 0)
        fprintf(stderr, "artss-tmdump: %s\n", err);
    return fd;
}

static int open_udp(const char *hostport)
{
    char host[64];
    uint16_t port;
    struct sockaddr_in sa;
    memset(&sa, 0, sizeof(sa));
    sa.sin_family = AF_INET;
    if (cfg_parse_addr(hostport, host, sizeof(host), &port) != 0 ||
        inet_pton(AF_INET, strcmp(host, "localhost") == 0 ? "127.0.0.1" : host, &sa.sin_addr) !=
            1) {
        fprintf(stderr, "artss-tmdump: --udp '%s': expected IPv4-HOST:PORT\n", hostport);
        return -1;
    }
    sa.sin_port = htons(port);
    int fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0 || bind(fd, (struct sockaddr *)&sa, sizeof(sa)) != 0) {
        fprintf(stderr, "artss-tmdump: udp %s: %s\n", hostport, strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    return fd;
}

/* Frames decoded: each rebuilt packet goes to the packet decoder whole. */
static void on_packet(void *ctx, unsigned vcid, const uint8_t *pkt, size_t n)
{
    (void)vcid;
    dump_feed(ctx, pkt, n);
}

static void on_problem(void *ctx, uint64_t off, const char *what)
{
    struct dump *d = ctx;
    fprintf(d->out, "BAD at byte %llu: %s\n", (unsigned long long)off, what);
}

/* The simulator's one-line refusal when the port has all its clients. */
static bool refused(const uint8_t *b, size_t n)
{
    if (n < 7 || memcmp(b, "ARTSS: ", 7) != 0)
        return false;
    fprintf(stderr, "artss-tmdump: %.*s", (int)n, (const char *)b);
    return true;
}

static void list_params(const struct tmdb *db)
{
    printf("%-4s %-16s %-5s %-4s %-5s %-8s %-22s %s\n", "num", "name", "word", "bit", "bits",
           "type", "frames", "source");
    for (int i = 0; i < db->nparams; i++) {
        const struct tm_param *p = &db->p[i];
        char fr[32];
        if (p->prime)
            snprintf(fr, sizeof(fr), "prime");
        else if (p->every > 0)
            snprintf(fr, sizeof(fr), "every %d from %d", p->every, p->start);
        else
            snprintf(fr, sizeof(fr), "list 0x%07X", p->frames);
        static const char *const types[] = {"unsigned", "signed", "float32"};
        printf("%-4d %-16s %-5d %-4d %-5d %-8s %-22s %s\n", i, p->name, p->word, p->bit, p->bits,
               types[p->type], fr, p->source);
    }
}

int main(int argc, char **argv)
{
    static const struct option longs[] = {
        {"file", required_argument, NULL, 'f'},
        {"connect", required_argument, NULL, 'c'},
        {"udp", required_argument, NULL, 'u'},
        {"link", required_argument, NULL, 'L'},
        {"db", required_argument, NULL, 'd'},
        {"scid", required_argument, NULL, 'S'},
        {"apid-offset", required_argument, NULL, 'A'},
        {"spacecraft", required_argument, NULL, 's'},
        {"data-dir", required_argument, NULL, 'D'},
        {"export-xtce", required_argument, NULL, 'x'},
        {"count", required_argument, NULL, 'n'},
        {"major", no_argument, NULL, 'M'},
        {"raw", no_argument, NULL, 'r'},
        {"quiet", no_argument, NULL, 'q'},
        {"list", no_argument, NULL, 'l'},
        {"version", no_argument, NULL, 'V'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *file = NULL, *connect_to = NULL, *dbdir = NULL, *sc = "artss-geo", *xtce = NULL;
    const char *data = NULL, *udp = NULL, *link = NULL;
    bool major = false, raw = false, quiet = false, list = false;
    long count = -1, scid = -1, apid_offset = -1;
    int ch;
    while ((ch = getopt_long(argc, argv, "h", longs, NULL)) != -1) {
        char *end;
        switch (ch) {
        case 'f':
            file = optarg;
            break;
        case 'c':
            connect_to = optarg;
            break;
        case 'u':
            udp = optarg;
            break;
        case 'L':
            link = optarg;
            break;
        case 'd':
            dbdir = optarg;
            break;
        case 's':
            sc = optarg;
            break;
        case 'D':
            data = optarg;
            break;
        case 'x':
            xtce = optarg;
            break;
        case 'n':
            count = strtol(optarg, &end, 10);
            if (end == optarg || *end != '\0' || count < 1) {
                fprintf(stderr, "artss-tmdump: --count: expected a number above 0, got '%s'\n",
                        optarg);
                return ARTSS_EXIT_TROUBLE;
            }
            break;
        case 'S':
        case 'A': {
            long *v = ch == 'S' ? &scid : &apid_offset;
            *v = strtol(optarg, &end, 0);
            if (end == optarg || *end != '\0' || *v < 0 || *v > (ch == 'S' ? 1023 : 2046)) {
                fprintf(stderr, "artss-tmdump: --%s: expected 0 to %d, got '%s'\n",
                        ch == 'S' ? "scid" : "apid-offset", ch == 'S' ? 1023 : 2046, optarg);
                return ARTSS_EXIT_TROUBLE;
            }
            break;
        }
        case 'M':
            major = true;
            break;
        case 'r':
            raw = true;
            break;
        case 'q':
            quiet = true;
            break;
        case 'l':
            list = true;
            break;
        case 'V':
            printf("artss-tmdump %s\n", ARTSS_VERSION);
            return ARTSS_EXIT_OK;
        case 'h':
            usage(stdout);
            return ARTSS_EXIT_OK;
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss-tmdump: see artss-tmdump --help\n");
            return ARTSS_EXIT_TROUBLE;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "artss-tmdump: unexpected argument '%s' (see artss-tmdump --help)\n",
                argv[optind]);
        return ARTSS_EXIT_TROUBLE;
    }
    char dir[1024], path[1100], err[1024], data_dir[CFG_PATH_MAX];
    if (dbdir != NULL) {
        snprintf(dir, sizeof(dir), "%s", dbdir);
    } else if ((data = paths_data_dir(data, data_dir, sizeof(data_dir), err, sizeof(err))) ==
               NULL) {
        fprintf(stderr, "artss-tmdump: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    } else {
        snprintf(dir, sizeof(dir), "%s/spacecraft/%s", data, sc);
    }
    struct tmdb *db = malloc(sizeof(*db));
    struct tcdb *tc = malloc(sizeof(*tc));
    if (db == NULL || tc == NULL) {
        fprintf(stderr, "artss-tmdump: out of memory\n");
        return ARTSS_EXIT_TROUBLE;
    }
    int rc = ARTSS_EXIT_TROUBLE;
    struct lk_profile prof;
    snprintf(path, sizeof(path), "%s/tm.yaml", dir);
    if (tmdb_load(path, db, err, sizeof(err)) != 0 ||
        lk_profile_load(dir, link, &prof, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss-tmdump: %s\n", err);
        goto out;
    }
    if (list) {
        list_params(db);
        rc = ARTSS_EXIT_OK;
        goto out;
    }
    if (xtce != NULL) {
        snprintf(path, sizeof(path), "%s/tc.yaml", dir);
        if (tcdb_load(path, tc, err, sizeof(err)) != 0 ||
            tcdb_check_tm(tc, db, err, sizeof(err)) != 0 ||
            xtce_export_file(db, tc, &prof, NULL, xtce, err, sizeof(err)) != 0) {
            fprintf(stderr, "artss-tmdump: %s\n", err);
            goto out;
        }
        rc = ARTSS_EXIT_OK;
        goto out;
    }
    if ((file != NULL) + (connect_to != NULL) + (udp != NULL) != 1) {
        fprintf(stderr, "artss-tmdump: give one of --file, --connect or --udp (see --help)\n");
        goto out;
    }
    int fd = -1;
    if (connect_to != NULL)
        fd = open_tcp(connect_to);
    else if (udp != NULL)
        fd = open_udp(udp);
    else if (strcmp(file, "-") == 0)
        fd = 0;
    else if ((fd = open(file, O_RDONLY)) < 0)
        fprintf(stderr, "artss-tmdump: %s: %s\n", file, strerror(errno));
    if (fd < 0)
        goto out;
    struct dump *d = malloc(sizeof(*d));
    if (d == NULL)
        goto out;
    dump_init(d, db, stdout);
    d->major = major;
    d->raw = raw;
    d->quiet = quiet;
    if (prof.pus) {
        snprintf(path, sizeof(path), "%s/tc.yaml", dir);
        if (tcdb_load(path, tc, err, sizeof(err)) != 0) {
            fprintf(stderr, "artss-tmdump: %s\n", err);
            free(d);
            goto out;
        }
        d->pus_apid = tc->apid; /* the reports come from the TC application process */
    }
    if (apid_offset >= 0) {
        d->shared = true;
        d->apid_frame = (uint16_t)(d->apid_frame + apid_offset);
        d->apid_dwell = (uint16_t)(d->apid_dwell + apid_offset);
        if (d->pus_apid >= 0)
            d->pus_apid += (int)apid_offset;
    }
    if (scid >= 0)
        prof.scid = (uint16_t)scid;
    struct lk_demux *dm = NULL;
    if (prof.kind == LK_PROFILE_CCSDS) {
        if ((dm = malloc(sizeof(*dm))) == NULL)
            goto out;
        lk_demux_init(dm, &prof, on_packet, on_problem, d);
        dm->shared = scid >= 0;
    }
    uint8_t chunk[4096];
    uint64_t total_read = 0;
    rc = ARTSS_EXIT_OK;
    for (;;) {
        /* Read at most one frame packet at a time when counting, so the count stops exactly. */
        size_t want = count >= 0 && dm == NULL && udp == NULL ? TM_PKT_FRAME_LEN : sizeof(chunk);
        ssize_t n = read(fd, chunk, want);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            fprintf(stderr, "artss-tmdump: read: %s\n", strerror(errno));
            rc = ARTSS_EXIT_TROUBLE;
            break;
        }
        if (n == 0)
            break;
        bool first = total_read == 0;
        total_read += (uint64_t)n;
        if (first && refused(chunk, (size_t)n)) {
            rc = ARTSS_EXIT_TROUBLE;
            break;
        }
        if (dm != NULL && udp != NULL)
            lk_demux_frame(dm, chunk, (size_t)n, dm->frames);
        else if (dm != NULL)
            lk_demux_stream(dm, chunk, (size_t)n);
        else
            dump_feed(d, chunk, (size_t)n);
        if (count >= 0 && d->packets >= (uint64_t)count)
            break;
    }
    if (dm != NULL) {
        d->bad += dm->bad_frames;
        d->gaps += dm->mc_missing > 0 ? 1 : 0;
        d->skipped_bytes += dm->skipped;
        printf("frames: %llu (%llu idle), bad %llu, missing %llu, octets skipped %llu, last "
               "CLCW 0x%08X\n",
               (unsigned long long)dm->frames, (unsigned long long)dm->idle_frames,
               (unsigned long long)dm->bad_frames, (unsigned long long)dm->mc_missing,
               (unsigned long long)dm->skipped, (unsigned)dm->last_clcw);
        if (dm->shared)
            printf("other spacecraft on the port: %llu frames skipped (spacecraft id %u "
                   "decoded)\n",
                   (unsigned long long)dm->other_frames, (unsigned)dm->p.scid);
        if (dm->p.tm_rs_depth != 0) {
            /* Corrected symbols are the code doing its job; an uncorrectable codeblock is not. */
            d->bad += dm->rs_failed;
            printf("Reed-Solomon (255,223) depth %u: %llu symbols corrected, %llu codeblocks "
                   "uncorrectable\n",
                   dm->p.tm_rs_depth, (unsigned long long)dm->rs_corrected,
                   (unsigned long long)dm->rs_failed);
        }
        free(dm);
    }
    fflush(stdout);
    if (count < 0 || d->packets < (uint64_t)count)
        dump_finish(d);
    dump_summary(d);
    if (rc == ARTSS_EXIT_OK && (d->bad > 0 || d->gaps > 0 || d->skipped_bytes > 0))
        rc = ARTSS_EXIT_FAIL;
    if (fd > 0)
        close(fd);
    free(d);
out:
    free(db);
    free(tc);
    return rc;
}

/* `artss export`: the spacecraft's telemetry and telecommand databases as one XTCE 1.2 document,
 * for a ground system (e.g. Yamcs) to import; a recording's entries as CSV, its TM as a packet
 * file or pcapng. */
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config/cfg.h"
#include "config/paths.h"
#include "ops/evf.h"
#include "ops/rec_export.h"
#include "subcmd.h"
#include "tmtc/tcdb.h"
#include "tmtc/tmdb.h"
#include "tmtc/tms.h"
#include "link/lk_profile.h"
#include "util/exitcode.h"
#include "tmtc/xtce.h"

/* umask() can only be read by setting it; set it straight back. */
static mode_t current_umask(void)
{
    mode_t m = umask(0);
    umask(m);
    return m;
}

static void usage(FILE *f)
{
    fputs("usage: artss export xtce [--spacecraft NAME] [--link VARIANT] [--data-dir DIR] "
          "[-o FILE]\n"
          "       artss export xtce --scenario SCENARIO [--member NAME] [--data-dir DIR] "
          "[-o FILE]\n"
          "Writes DATA/spacecraft/NAME/tm.yaml and tc.yaml as an XTCE 1.2 document, with the\n"
          "link profile (link.yaml, or link-VARIANT.yaml) as ancillary data (DATA/xtce/ holds\n"
          "the schema to validate it against: docs/xtce-validation.md). With --scenario: the\n"
          "document of one spacecraft of the scenario's fleet, with its own spacecraft data,\n"
          "link, spacecraft_id and apid_offset (docs/fleet.md).\n"
          "  --spacecraft NAME  spacecraft to export (default: artss-geo)\n"
          "  --link VARIANT     link profile variant, as a scenario's link: (e.g. ccsds)\n"
          "  --scenario SCEN    a scenario (name or path): export one of its spacecraft\n"
          "  --member NAME      that spacecraft's fleet name (default: the first)\n"
          "  --data-dir DIR     data directory (default: $ARTSS_DATA_DIR, else the data/\n"
          "                     beside the program)\n"
          "  -o, --output FILE  where to write (default: standard output)\n"
          "usage: artss export FILE --params A,B,... [--from T] [--to T] [--every SECONDS] "
          "--csv [-o OUT]\n"
          "       artss export FILE --ccsds|--pcapng [--from T] [--to T] -o OUT\n"
          "Writes pool entries of the recording FILE (record start, artss run --record) as "
          "CSV,\n"
          "or its TM units as sent: back to back (--ccsds) or as pcapng for Wireshark;\n"
          "T and SECONDS in seconds from the scenario epoch or [HH:]MM:SS.\n"
          "  --params A,B,...   the pool entries for --csv, in this order\n"
          "  --from T, --to T   the time span (default: the whole recording)\n"
          "  --every SECONDS    a CSV row every SECONDS, sample and hold (default: a row per\n"
          "                     time at which any of the entries has a sample)\n"
          "  --csv              pool entries as CSV\n"
          "  --ccsds            the TM units back to back, as the TM port sent them\n"
          "                     (packets, or in the ccsds link profile TM frames)\n"
          "  --pcapng           the TM packets as pcapng (Wireshark's ccsds dissector)\n"
          "  -h, --help         print this help and exit\n",
          f);
}

/* The XTCE document of fleet member MEMBER (NULL: the first) of SCENARIO: its spacecraft data,
 * link profile, spacecraft id and APIDs, taken as the simulator takes them (cfg_load_member,
 * tms_load, tms_identity), so that the document describes what that spacecraft sends. */
static int export_member(const char *dir, const char *scen, const char *member, const char *out)
{
    char err[1024];
    struct cfg *c = calloc(1, sizeof(*c));
    if (c == NULL) {
        fprintf(stderr, "artss export: out of memory\n");
        return ARTSS_EXIT_TROUBLE;
    }
    int k = 0;
    if (member != NULL) {
        if (cfg_load(c, dir, scen, err, sizeof(err)) != 0) {
            fprintf(stderr, "artss export: %s\n", err);
            free(c);
            return ARTSS_EXIT_TROUBLE;
        }
        const struct cfg_scenario_doc *s = c->scen;
        k = -1;
        for (unsigned i = 0; s->fleet != NULL && i < s->fleet_count && k < 0; i++)
            if (strcmp(s->fleet[i].name, member) == 0)
                k = (int)i;
        if (k < 0)
            fprintf(stderr, "artss export: %s: no spacecraft '%s' in its fleet%s\n",
                    c->scenario_path, member, s->fleet == NULL ? " (it has no `fleet:` list)" : "");
        cfg_free(c);
        if (k < 0) {
            free(c);
            return ARTSS_EXIT_TROUBLE;
        }
    }
    struct tms *t = NULL;
    int rc = ARTSS_EXIT_TROUBLE;
    if (cfg_load_member(c, dir, scen, k, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss export: %s\n", err);
        free(c);
        return rc;
    }
    if (tms_load(c->spacecraft_dir, c->scen->link, &t, err, sizeof(err)) != 0 ||
        (t != NULL && tms_identity(t, c->has_scid, c->scid, c->apid_offset, err, sizeof(err)) != 0))
        fprintf(stderr, "artss export: %s\n", err);
    else if (t == NULL)
        fprintf(stderr, "artss export: %s: spacecraft %s has no TM/TC databases\n", c->sc_name,
                c->scen->spacecraft);
    else {
        struct xtce_member m = {c->sc_name, c->apid_offset};
        if ((out != NULL
                 ? xtce_export_file(t->tmdb, t->tcdb, &t->link.prof, &m, out, err, sizeof(err))
                 : xtce_export(t->tmdb, t->tcdb, &t->link.prof, &m, stdout, err, sizeof(err))) != 0)
            fprintf(stderr, "artss export: %s\n", err);
        else
            rc = 0;
    }
    tms_free(t);
    cfg_free(c);
    free(c);
    return rc;
}

static int export_xtce(int argc, char **argv)
{
    static const struct option longs[] = {
        {"spacecraft", required_argument, NULL, 's'},
        {"data-dir", required_argument, NULL, 'd'},
        {"output", required_argument, NULL, 'o'},
        {"link", required_argument, NULL, 'l'},
        {"scenario", required_argument, NULL, 'S'},
        {"member", required_argument, NULL, 'm'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *sc = "artss-geo", *dir = NULL, *out = NULL, *link = NULL, *scen = NULL,
               *member = NULL;
    bool sc_given = false;
    int ch;
    optind = 1;
    while ((ch = getopt_long(argc, argv, "o:h", longs, NULL)) != -1) {
        switch (ch) {
        case 's':
            sc = optarg;
            sc_given = true;
            break;
        case 'S':
            scen = optarg;
            break;
        case 'm':
            member = optarg;
            break;
        case 'd':
            dir = optarg;
            break;
        case 'o':
            out = optarg;
            break;
        case 'l':
            link = optarg;
            break;
        case 'h':
            usage(stdout);
            return 0;
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss export: see artss export --help\n");
            return ARTSS_EXIT_TROUBLE;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "artss export: unexpected argument '%s' (see artss export --help)\n",
                argv[optind]);
        return ARTSS_EXIT_TROUBLE;
    }
    char tm_path[1024], tc_path[1024], sc_dir[1024], err[1024], data_dir[CFG_PATH_MAX];
    if ((dir = paths_data_dir(dir, data_dir, sizeof(data_dir), err, sizeof(err))) == NULL) {
        fprintf(stderr, "artss export: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    }
    if (scen != NULL && (sc_given || link != NULL)) {
        fprintf(stderr, "artss export: with --scenario the spacecraft data and the link are the "
                        "member's (leave out --spacecraft and --link)\n");
        return ARTSS_EXIT_TROUBLE;
    }
    if (scen == NULL && member != NULL) {
        fprintf(stderr, "artss export: --member names a spacecraft of a --scenario\n");
        return ARTSS_EXIT_TROUBLE;
    }
    if (scen != NULL)
        return export_member(dir, scen, member, out);
    struct lk_profile prof;
    snprintf(sc_dir, sizeof(sc_dir), "%s/spacecraft/%s", dir, sc);
    snprintf(tm_path, sizeof(tm_path), "%s/spacecraft/%s/tm.yaml", dir, sc);
    snprintf(tc_path, sizeof(tc_path), "%s/spacecraft/%s/tc.yaml", dir, sc);
    struct tmdb *tm = calloc(1, sizeof(*tm));
    struct tcdb *tc = calloc(1, sizeof(*tc));
    int rc = ARTSS_EXIT_TROUBLE; /* nothing exported: a database that does not load, or a file
                                  * not written */
    if (tm == NULL || tc == NULL) {
        fprintf(stderr, "artss export: out of memory\n");
    } else if (tmdb_load(tm_path, tm, err, sizeof(err)) != 0 ||
               tcdb_load(tc_path, tc, err, sizeof(err)) != 0 ||
               tcdb_check_tm(tc, tm, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss export: %s\n", err);
    } else if (lk_profile_load(sc_dir, link, &prof, err, sizeof(err)) != 0 ||
               (out != NULL ? xtce_export_file(tm, tc, &prof, NULL, out, err, sizeof(err))
                            : xtce_export(tm, tc, &prof, NULL, stdout, err, sizeof(err))) != 0) {
        fprintf(stderr, "artss export: %s\n", err);
    } else {
        rc = 0;
    }
    free(tm);
    free(tc);
    return rc;
}

/* `artss export FILE --params A,B --csv` (a recording's entries as CSV), `--ccsds` (its TM
 * packets as sent) or `--pcapng` (the same for Wireshark). */
static int export_recording(int argc, char **argv)
{
    static const struct option longs[] = {
        {"params", required_argument, NULL, 'p'}, {"from", required_argument, NULL, 'f'},
        {"to", required_argument, NULL, 't'},     {"every", required_argument, NULL, 'e'},
        {"csv", no_argument, NULL, 'c'},          {"ccsds", no_argument, NULL, 'r'},
        {"pcapng", no_argument, NULL, 'n'},       {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},         {NULL, 0, NULL, 0},
    };
    struct rec_csv_opts o = {.db = argv[1], .from_ns = INT64_MIN, .to_ns = INT64_MAX};
    int ch, formats = 0;
    char fmt = 0;
    const char *out_path = NULL;
    optind = 2;
    while ((ch = getopt_long(argc, argv, "o:h", longs, NULL)) != -1) {
        int64_t *dst = ch == 'f' ? &o.from_ns : ch == 't' ? &o.to_ns : &o.every_ns;
        switch (ch) {
        case 'p':
            o.params = optarg;
            break;
        case 'f':
        case 't':
        case 'e':
            if (evf_parse_duration(optarg, dst) != 0 || (ch == 'e' && *dst <= 0)) {
                fprintf(stderr,
                        "artss export: --%s: expected seconds from the epoch or [HH:]MM:SS%s, "
                        "got '%s'\n",
                        ch == 'f'   ? "from"
                        : ch == 't' ? "to"
                                    : "every",
                        ch == 'e' ? " above 0" : "", optarg);
                return ARTSS_EXIT_TROUBLE;
            }
            break;
        case 'c':
        case 'r':
        case 'n':
            fmt = (char)ch;
            formats++;
            break;
        case 'o':
            out_path = optarg;
            break;
        case 'h':
            usage(stdout);
            return ARTSS_EXIT_OK;
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss export: see artss export --help\n");
            return ARTSS_EXIT_TROUBLE;
        }
    }
    if (formats != 1 || optind < argc || (fmt == 'c') != (o.params != NULL) ||
        (fmt != 'c' && o.every_ns != 0)) {
        fprintf(stderr, "artss export: usage: artss export FILE --params A,B,... [--from T] "
                        "[--to T] [--every SECONDS] --csv [-o OUT]\n"
                        "       artss export FILE --ccsds|--pcapng [--from T] [--to T] -o OUT\n");
        return ARTSS_EXIT_TROUBLE;
    }
    /* The export goes to a temporary file beside OUT, renamed over it only once complete: a
     * refused export leaves no empty file behind and never clobbers an earlier good one. */
    FILE *out = stdout;
    char tmp[4096] = "";
    if (out_path != NULL) {
        int fd = -1;
        if ((size_t)snprintf(tmp, sizeof(tmp), "%s.partial-XXXXXX", out_path) >= sizeof(tmp) ||
            (fd = mkstemp(tmp)) < 0 || fchmod(fd, 0666 & ~current_umask()) != 0 ||
            (out = fdopen(fd, "wb")) == NULL) {
            fprintf(stderr, "artss export: cannot write %s: %s\n", out_path, strerror(errno));
            if (fd >= 0) {
                close(fd);
                unlink(tmp);
            }
            return ARTSS_EXIT_TROUBLE;
        }
    }
    char err[600];
    long n = 0;
    int rc = fmt == 'c' ? rec_export_csv(&o, out, err, sizeof(err))
                        : rec_export_tm(o.db, fmt == 'n' ? REC_TM_PCAPNG : REC_TM_RAW, o.from_ns,
                                        o.to_ns, out, &n, err, sizeof(err));
    if (out != stdout && fclose(out) != 0 && rc == 0) {
        snprintf(err, sizeof(err), "cannot write %s", out_path);
        rc = -1;
    }
    if (rc == 0 && out_path != NULL && rename(tmp, out_path) != 0) {
        snprintf(err, sizeof(err), "cannot write %s: %s", out_path, strerror(errno));
        rc = -1;
    }
    if (rc != 0) { /* nothing exported: the recording, or an entry in it, is not there */
        if (out_path != NULL)
            unlink(tmp);
        fprintf(stderr, "artss export: %s\n", err);
        return ARTSS_EXIT_TROUBLE;
    }
    if (fmt != 'c')
        fprintf(stderr, "artss export: %ld TM %s\n", n, fmt == 'n' ? "packets" : "units");
    return 0;
}

int cmd_export(int argc, char **argv)
{
    if (argc >= 2 && argv[1][0] != '-' && strcmp(argv[1], "xtce") != 0)
        return export_recording(argc, argv);
    if (argc >= 2 && strcmp(argv[1], "xtce") == 0)
        return export_xtce(argc - 1, argv + 1);
    if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        usage(stdout);
        return 0;
    }
    fprintf(stderr, "artss export: expected 'xtce' (see artss export xtce --help), got '%s'\n",
            argc >= 2 ? argv[1] : "nothing");
    return ARTSS_EXIT_TROUBLE;
}

/* `artss export xtce`: writes the spacecraft's telemetry and telecommand databases as one XTCE 1.2
 * document, for a ground system (e.g. Yamcs) to import. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/cfg.h"
#include "subcmd.h"
#include "tmtc/tcdb.h"
#include "tmtc/tmdb.h"
#include "tmtc/xtce.h"

static void usage(FILE *f)
{
    fprintf(f,
            "usage: artss export xtce [--spacecraft NAME] [--data-dir DIR] [-o FILE]\n"
            "Writes DATA/spacecraft/NAME/tm.yaml and tc.yaml as an XTCE 1.2 document.\n"
            "  --spacecraft NAME  spacecraft to export (default: artss-geo)\n"
            "  --data-dir DIR     data directory (default: $ARTSS_DATA_DIR, else %s)\n"
            "  -o, --output FILE  where to write (default: standard output)\n",
            ARTSS_DATA_DIR);
}

static int export_xtce(int argc, char **argv)
{
    static const struct option longs[] = {
        {"spacecraft", required_argument, NULL, 's'},
        {"data-dir", required_argument, NULL, 'd'},
        {"output", required_argument, NULL, 'o'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    const char *sc = "artss-geo", *dir = cfg_default_data_dir(), *out = NULL;
    int ch;
    optind = 1;
    while ((ch = getopt_long(argc, argv, "o:h", longs, NULL)) != -1) {
        switch (ch) {
        case 's':
            sc = optarg;
            break;
        case 'd':
            dir = optarg;
            break;
        case 'o':
            out = optarg;
            break;
        case 'h':
            usage(stdout);
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    char tm_path[1024], tc_path[1024], err[600];
    snprintf(tm_path, sizeof(tm_path), "%s/spacecraft/%s/tm.yaml", dir, sc);
    snprintf(tc_path, sizeof(tc_path), "%s/spacecraft/%s/tc.yaml", dir, sc);
    struct tmdb *tm = calloc(1, sizeof(*tm));
    struct tcdb *tc = calloc(1, sizeof(*tc));
    int rc = 1;
    if (tm == NULL || tc == NULL) {
        fprintf(stderr, "artss export: out of memory\n");
    } else if (tmdb_load(tm_path, tm, err, sizeof(err)) != 0 ||
               tcdb_load(tc_path, tc, err, sizeof(err)) != 0 ||
               tcdb_check_tm(tc, tm, err, sizeof(err)) != 0) {
        fprintf(stderr, "artss export: %s\n", err);
    } else if ((out != NULL ? xtce_export_file(tm, tc, out, err, sizeof(err))
                            : xtce_export(tm, tc, stdout, err, sizeof(err))) != 0) {
        fprintf(stderr, "artss export: %s\n", err);
    } else {
        rc = 0;
    }
    free(tm);
    free(tc);
    return rc;
}

int cmd_export(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "xtce") == 0)
        return export_xtce(argc - 1, argv + 1);
    if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        usage(stdout);
        return 0;
    }
    fprintf(stderr, "artss export: expected 'xtce' (see artss export xtce --help), got '%s'\n",
            argc >= 2 ? argv[1] : "nothing");
    return 2;
}

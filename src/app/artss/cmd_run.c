/* `artss run`: batch procedure validation. Parses the options and hands over to batch_run(). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "config/cfg.h"
#include "config/paths.h"
#include "ops/batch.h"
#include "ops/evf.h"
#include "subcmd.h"

static void usage(FILE *f)
{
    fputs("usage: artss run --scenario S --events E [--until DURATION] [--speed FACTOR|max]\n"
          "                 [--record FILE [--profile NAME]] [--junit FILE] [--log FILE]\n"
          "                 [--data-dir DIR]\n"
          "Runs scenario S headless with event file E, prints each expectation's result as it\n"
          "is decided and a summary, and exits 0 only when every expectation held (1 when one\n"
          "failed, 2 when the run could not start, 130/143 when SIGINT/SIGTERM ended it).\n"
          "  --scenario S        scenario name or .yaml path (default: default)\n"
          "  --events E          event file (docs/event-files.md)\n"
          "  --until DURATION    simulated time to run, seconds or [HH:]MM:SS (default: until\n"
          "                      the event file is done)\n"
          "  --speed FACTOR|max  0.1 to 100 times real time, or max (default: max)\n"
          "  --record FILE       record into the new SQLite database FILE, without loss\n"
          "  --profile NAME      recording profile: a name under\n"
          "                      DATA/spacecraft/SC/recording/ or a .yaml path (default:\n"
          "                      default)\n"
          "  --junit FILE        write a JUnit XML report\n"
          "  --log FILE          append the event log to FILE\n"
          "  --data-dir DIR      data directory (default: $ARTSS_DATA_DIR, else the data/\n"
          "                      beside the program)\n"
          "  -h, --help          print this help and exit\n",
          f);
}

int cmd_run(int argc, char **argv)
{
    static const struct option longs[] = {
        {"scenario", required_argument, NULL, 's'},
        {"events", required_argument, NULL, 'e'},
        {"until", required_argument, NULL, 'u'},
        {"speed", required_argument, NULL, 'v'},
        {"record", required_argument, NULL, 'r'},
        {"junit", required_argument, NULL, 'j'},
        {"log", required_argument, NULL, 'l'},
        {"data-dir", required_argument, NULL, 'd'},
        {"profile", required_argument, NULL, 'p'},
        {"help", no_argument, NULL, 'h'},
        {NULL, 0, NULL, 0},
    };
    struct batch_opts o = {.scenario = "default", .until_ns = -1, .speed = 0};
    int ch;
    optind = 1;
    while ((ch = getopt_long(argc, argv, "h", longs, NULL)) != -1) {
        switch (ch) {
        case 's':
            o.scenario = optarg;
            break;
        case 'e':
            o.events = optarg;
            break;
        case 'u':
            if (evf_parse_duration(optarg, &o.until_ns) != 0) {
                fprintf(stderr, "artss run: --until: expected seconds or [HH:]MM:SS, got '%s'\n",
                        optarg);
                return 2;
            }
            break;
        case 'v':
            if (cfg_parse_speed(optarg, &o.speed) != 0) {
                fprintf(stderr,
                        "artss run: --speed: expected a factor from 0.1 to 100 or 'max', got "
                        "'%s'\n",
                        optarg);
                return 2;
            }
            break;
        case 'r':
            o.record = optarg;
            break;
        case 'p':
            o.profile = optarg;
            break;
        case 'j':
            o.junit = optarg;
            break;
        case 'l':
            o.log_path = optarg;
            break;
        case 'd':
            o.data_dir = optarg;
            break;
        case 'h':
            usage(stdout);
            return 0;
        default: /* getopt has said what was wrong */
            fprintf(stderr, "artss run: see artss run --help\n");
            return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "artss run: unexpected argument '%s' (see artss run --help)\n",
                argv[optind]);
        return 2;
    }
    if (o.events == NULL && o.until_ns < 0) {
        fprintf(stderr, "artss run: give --events FILE, --until DURATION or both\n");
        return 2;
    }
    char data_dir[CFG_PATH_MAX], err[1024];
    if ((o.data_dir = paths_data_dir(o.data_dir, data_dir, sizeof(data_dir), err, sizeof(err))) ==
        NULL) {
        fprintf(stderr, "artss run: %s\n", err);
        return 2;
    }
    return batch_run(&o);
}

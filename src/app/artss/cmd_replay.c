/* `artss replay FILE`: serves a recording's TM stream on the TM port (ops/replay.h). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/cfg.h"
#include "ops/evf.h"
#include "ops/replay.h"
#include "subcmd.h"

static void usage(FILE *f)
{
    fprintf(f, "usage: artss replay FILE [--speed FACTOR|max] [--tm HOST:PORT] [--from T] "
               "[--to T]\n"
               "Serves the TM packets recorded in FILE (record start, artss run --record) on a "
               "TM port,\nbyte for byte as the simulator sent them, at their recorded pace.\n"
               "  --speed FACTOR|max  times real time, 0.01 to 10000, or max (default: 1)\n"
               "  --tm HOST:PORT      where to listen (default: 127.0.0.1:5101)\n"
               "  --from T, --to T    part of the recording, seconds from the epoch or "
               "[HH:]MM:SS\n"
               "The stream starts when the first ground station connects.\n");
}

int cmd_replay(int argc, char **argv)
{
    static const struct option longs[] = {
        {"speed", required_argument, NULL, 'v'}, {"tm", required_argument, NULL, 't'},
        {"from", required_argument, NULL, 'f'},  {"to", required_argument, NULL, 'u'},
        {"help", no_argument, NULL, 'h'},        {NULL, 0, NULL, 0},
    };
    char host[64] = "127.0.0.1";
    struct replay_opts o = {
        .host = host, .port = 5101, .speed = 1, .from_ns = INT64_MIN, .to_ns = INT64_MAX};
    int ch;
    optind = 1;
    while ((ch = getopt_long(argc, argv, "h", longs, NULL)) != -1) {
        char *end;
        switch (ch) {
        case 'v':
            if (strcmp(optarg, "max") == 0) {
                o.speed = 0;
                break;
            }
            o.speed = strtod(optarg, &end);
            if (*end != '\0' || end == optarg || !(o.speed >= 0.01 && o.speed <= 10000)) {
                fprintf(stderr, "artss replay: --speed: expected 0.01 to 10000 or max, got '%s'\n",
                        optarg);
                return 2;
            }
            break;
        case 't':
            if (cfg_parse_addr(optarg, host, sizeof(host), &o.port) != 0) {
                fprintf(stderr, "artss replay: --tm: expected HOST:PORT, got '%s'\n", optarg);
                return 2;
            }
            break;
        case 'f':
        case 'u':
            if (evf_parse_duration(optarg, ch == 'f' ? &o.from_ns : &o.to_ns) != 0) {
                fprintf(stderr, "artss replay: --%s: expected seconds or [HH:]MM:SS, got '%s'\n",
                        ch == 'f' ? "from" : "to", optarg);
                return 2;
            }
            break;
        case 'h':
            usage(stdout);
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    if (optind != argc - 1) {
        usage(stderr);
        return 2;
    }
    o.db = argv[optind];
    return replay_run(&o);
}

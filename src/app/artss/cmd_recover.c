/* `artss recover FILE`: after a crash (kill -9, power cut), folds what the recording's journal
 * FILE.ring holds beyond the database into it. */
#include <stdio.h>
#include <string.h>

#include "ops/rec.h"
#include "subcmd.h"
#include "util/exitcode.h"

static const char usage[] =
    "usage: artss recover FILE\n"
    "After artss was killed while recording into FILE, adds the samples and TM packets\n"
    "that its journal FILE.ring still holds, then removes the journal. Does nothing\n"
    "when there is no journal.\n";

int cmd_recover(int argc, char **argv)
{
    if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        fputs(usage, stdout);
        return ARTSS_EXIT_OK;
    }
    if (argc != 2 || argv[1][0] == '-') {
        if (argc >= 2 && argv[1][0] == '-')
            fprintf(stderr, "artss recover: unknown option '%s'\n", argv[1]);
        fputs(usage, stderr);
        return ARTSS_EXIT_TROUBLE;
    }
    char msg[1400];
    int rc = rec_recover(argv[1], msg, sizeof(msg));
    if (rc < 0) {
        fprintf(stderr, "artss recover: %s\n", msg);
        return ARTSS_EXIT_FAIL; /* a journal it refuses (damaged, or still held by a recording) */
    }
    if (rc == 0)
        printf("%s: no journal, nothing to recover\n", argv[1]);
    else
        printf("%s\n", msg);
    return ARTSS_EXIT_OK;
}

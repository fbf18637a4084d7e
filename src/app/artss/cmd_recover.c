/* `artss recover FILE`: after a crash (kill -9, power cut), folds what the recording's journal
 * FILE.ring holds beyond the database into it. */
#include <stdio.h>
#include <string.h>

#include "ops/rec.h"
#include "subcmd.h"

int cmd_recover(int argc, char **argv)
{
    if (argc != 2 || argv[1][0] == '-') {
        fprintf(argc == 2 && strcmp(argv[1], "--help") == 0 ? stdout : stderr,
                "usage: artss recover FILE\n"
                "After artss was killed while recording into FILE, adds the samples and TM "
                "packets\nthat its journal FILE.ring still holds, then removes the journal. "
                "Does nothing\nwhen there is no journal.\n");
        return argc == 2 && strcmp(argv[1], "--help") == 0 ? 0 : 2;
    }
    char msg[1400];
    int rc = rec_recover(argv[1], msg, sizeof(msg));
    if (rc < 0) {
        fprintf(stderr, "artss recover: %s\n", msg);
        return 1;
    }
    if (rc == 0)
        printf("%s: no journal, nothing to recover\n", argv[1]);
    else
        printf("%s\n", msg);
    return 0;
}

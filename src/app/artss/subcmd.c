/* The subcommand table of the artss program. */
#include "subcmd.h"

#include <stddef.h>

const struct subcmd artss_subcmds[] = {
    {"campaign",
     "artss campaign FILE.yaml [-j N] [-o DIR] [--only ID [--print]] [--list] (under mpirun: "
     "runs over the ranks)",
     cmd_campaign},
    {"export",
     "artss export xtce [--spacecraft NAME] [--data-dir DIR] [-o FILE] | artss export FILE "
     "--params A,B,... --csv | --ccsds | --pcapng [--from T] [--to T] [-o OUT]",
     cmd_export},
    {"recover", "artss recover FILE (a recording after a crash)", cmd_recover},
    {"replay", "artss replay FILE [--speed FACTOR] [--tm HOST:PORT] [--from T] [--to T]",
     cmd_replay},
    {"run",
     "artss run --scenario S --events E [--until DURATION] [--speed FACTOR|max] [--record FILE] "
     "[--profile NAME] [--junit FILE]",
     cmd_run},
    {"user", "artss user add|remove|passwd NAME [--role ROLE] [--file FILE] [--password-stdin]",
     cmd_user},
    {NULL, NULL, NULL},
};

/* The subcommand table of the artss program. */
#include "subcmd.h"

#include <stddef.h>

const struct subcmd artss_subcmds[] = {
    {"export",
     "artss export xtce [--spacecraft NAME] [--data-dir DIR] [-o FILE] | artss export FILE "
     "--params A,B,... [--from T] [--to T] [--every SECONDS] --csv",
     cmd_export},
    {"run",
     "artss run --scenario S --events E [--until DURATION] [--speed FACTOR|max] [--record FILE] "
     "[--junit FILE]",
     cmd_run},
    {"user", "artss user add|remove|passwd NAME [--role ROLE] [--file FILE] [--password-stdin]",
     cmd_user},
    {NULL, NULL, NULL},
};

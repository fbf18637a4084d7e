/* The subcommand table of the artss program. */
#include "subcmd.h"

#include <stddef.h>

const struct subcmd artss_subcmds[] = {
    {"export", "artss export xtce [--spacecraft NAME] [--data-dir DIR] [-o FILE]", cmd_export},
    {NULL, NULL, NULL},
};

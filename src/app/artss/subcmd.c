/* The subcommand table of the artss program. */
#include "subcmd.h"

#include <stddef.h>

const struct subcmd artss_subcmds[] = {
    {"export", "artss export xtce [--spacecraft NAME] [--data-dir DIR] [-o FILE]", cmd_export},
    {"user", "artss user add|remove|passwd NAME [--role ROLE] [--file FILE] [--password-stdin]",
     cmd_user},
    {NULL, NULL, NULL},
};

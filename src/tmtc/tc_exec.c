/* Execution of the commands that the TM/TC handling owns itself (target "tmtc"). */
#include <stdio.h>
#include <string.h>

#include "tmtc/tc.h"
#include "tmtc/tm.h"

static const char *const local_handlers[] = {"noop",    "arm",       "dwell_on",   "dwell_off",
                                             "tm_mode", "cnt_reset", "frame_reset"};
#define NLOCAL ((int)(sizeof(local_handlers) / sizeof(local_handlers[0])))

bool tc_local_handler_known(const char *handler)
{
    for (int i = 0; i < NLOCAL; i++)
        if (strcmp(local_handlers[i], handler) == 0)
            return true;
    return false;
}

const char *tc_local_handler_list(void)
{
    return "noop, arm, dwell_on, dwell_off, tm_mode, cnt_reset, frame_reset";
}

int tc_execute_local(struct tc_state *tc, struct tm_state *tm, const struct tmdb *tmdb,
                     const struct tc_cmd *cmd, char *why, size_t whylen)
{
    const char *h = cmd->handler;
    if (strcmp(h, "noop") == 0 || strcmp(h, "arm") == 0 || strcmp(h, "are_you_alive") == 0)
        return 0;
    if (strcmp(h, "dwell_on") == 0) {
        if (tm_dwell_add(tm, tmdb, (int)cmd->raw, why, whylen) != 0)
            return -1;
        tm->mode = TM_MODE_DWELL;
        return 0;
    }
    if (strcmp(h, "dwell_off") == 0) {
        tm_dwell_clear(tm);
        tm->mode = TM_MODE_NORMAL;
        return 0;
    }
    if (strcmp(h, "tm_mode") == 0) {
        if (cmd->raw > TM_MODE_DWELL) {
            snprintf(why, whylen, "telemetry mode %u does not exist", (unsigned)cmd->raw);
            return -1;
        }
        tm->mode = (uint8_t)cmd->raw;
        return 0;
    }
    if (strcmp(h, "cnt_reset") == 0) {
        tc->accepted = 0;
        tc->rejected = 0;
        memset(tc->by_reason, 0, sizeof(tc->by_reason));
        return 0;
    }
    if (strcmp(h, "frame_reset") == 0) {
        tm->minor_id = 0;
        tm->frame_count = 0;
        return 0;
    }
    snprintf(why, whylen, "target tmtc has no handler '%s' (%s)", h, tc_local_handler_list());
    return -1;
}

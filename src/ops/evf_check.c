/* The load-time check of an event file's commands against the running simulation: what names a
 * pool entry, a telecommand (and its value), an anomaly (and its parameters), a dwell parameter
 * or a recording profile must name one that exists, so that a file with a bad line is refused
 * before its first line runs, not half run. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ctl/cl.h"
#include "kernel/sim.h"
#include "ops/anom.h"
#include "ops/evf.h"
#include "ops/rec_profile.h"
#include "tmtc/tms.h"

static void no_match(const struct pool_entry *e, void *ctx)
{
    (void)e;
    (void)ctx;
}

static int check_names(const struct sim_core *c, const struct cl_cmd *cmd, int from, bool patterns,
                       char *why, size_t len)
{
    for (int i = from; i < cmd->nargs; i++) {
        bool ok = patterns ? pool_match(&c->pool, cmd->args[i], no_match, NULL) > 0
                           : pool_find(&c->pool, cmd->args[i]) >= 0;
        if (!ok) {
            snprintf(why, len, "%s: no pool entry %s '%s' (see 'list')", cl_verb_word(cmd->verb),
                     patterns ? "matches" : "", cmd->args[i]);
            return -1;
        }
    }
    return 0;
}

static int check_record(const struct sim_core *c, const struct cl_cmd *cmd, char *why, size_t len)
{
    if (strcmp(cmd->args[0], "start") != 0)
        return 0;
    const struct cl_opt *prof = cl_get_opt(cmd, "profile");
    if (cmd->nargs > 1)
        return check_names(c, cmd, 1, true, why, len);
    struct rec_profile *p = malloc(sizeof(*p));
    struct rec_entry_rule *er = malloc(sizeof(*er) * POOL_CAPACITY);
    char e[800];
    int rc = p == NULL || er == NULL ? -1
             : rec_profile_load(c->cfg.spacecraft_dir, prof != NULL ? prof->value : "default", p, e,
                                sizeof(e)) != 0
                 ? -1
             : rec_profile_resolve(p, c, er, e, sizeof(e)) < 0 ? -1
                                                               : 0;
    if (rc != 0)
        snprintf(why, len, "record: %s", p == NULL || er == NULL ? "out of memory" : e);
    free(p);
    free(er);
    return rc;
}

int evf_check_command(const struct sim_core *c, const struct cl_cmd *cmd, char *why, size_t len)
{
    char e[600];
    switch (cmd->verb) {
    case CL_GET:
    case CL_SET:
    case CL_RELEASE:
        return check_names(c, cmd, 0, false, why, len) == 0 &&
                       (cmd->verb != CL_SET || cmd->nargs >= 1)
                   ? 0
                   : -1;
    case CL_TC: {
        if (c->tms == NULL) {
            snprintf(why, len, "tc: this spacecraft has no telecommand database");
            return -1;
        }
        uint8_t pkt[TC_PKT_LEN];
        if (tc_build_packet(c->tms->tcdb, cmd->args[0], cmd->nargs > 1 ? cmd->args[1] : NULL, 0,
                            pkt, sizeof(pkt), e, sizeof(e)) == 0) {
            snprintf(why, len, "tc: %s", e);
            return -1;
        }
        return 0;
    }
    case CL_DWELL:
        for (int i = 0; c->tms != NULL && i < cmd->nargs; i++)
            if (!(cmd->nargs == 1 && strcmp(cmd->args[0], "off") == 0) &&
                tmdb_find(c->tms->tmdb, cmd->args[i]) < 0) {
                snprintf(why, len, "dwell: no telemetry parameter '%s' (see artss-tmdump --list)",
                         cmd->args[i]);
                return -1;
            }
        return 0;
    case CL_ANOMALY: {
        if (strcmp(cmd->args[0], "list") == 0 || cmd->nargs < 2)
            return 0;
        int m, k;
        double args[ANOM_MAX_PARAMS];
        bool inject = strcmp(cmd->args[0], "inject") == 0;
        if (anom_parse(c, cmd->args[1], cmd->args + 2, inject ? cmd->nargs - 2 : 0, &m, &k, args, e,
                       sizeof(e)) != 0) {
            snprintf(why, len, "%s", e);
            return -1;
        }
        return 0;
    }
    case CL_RECORD:
        return check_record(c, cmd, why, len);
    default:
        return 0;
    }
}

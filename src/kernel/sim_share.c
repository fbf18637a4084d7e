/* Shared TTC ports: the check, when a fleet is built, that the spacecraft sharing one port can be
 * told apart on it and speak one link. A ground station demultiplexes a shared telemetry stream by
 * the spacecraft id in each TM frame (profile ccsds) or by the APID of each packet (profile
 * packet), and the simulator routes telecommands the same way, so the spacecraft of a port need
 * distinct spacecraft ids, or disjoint APIDs; and one stream has one frame length, one code and
 * one randomiser. docs/fleet.md, "Shared ports". */
#include "kernel/sim.h"

#include <stdlib.h>
#include <string.h>

#include "config/yamlload.h"
#include "tmtc/tms.h"

#define APIDS 2048

/* The first stream setting in which b differs from a, or NULL. */
static const char *stream_diff(const struct lk_profile *a, const struct lk_profile *b)
{
    if (a->kind != b->kind)
        return "profile";
    if (a->kind != LK_PROFILE_CCSDS)
        return NULL;
    if (a->tm_frame_len != b->tm_frame_len)
        return "tm.frame_length";
    if (a->tm_randomise != b->tm_randomise)
        return "tm.randomise";
    if (a->tm_rs_depth != b->tm_rs_depth)
        return "tm.reed_solomon";
    if (a->tc_randomise != b->tc_randomise)
        return "tc.randomise";
    if (a->tc_frame_max != b->tc_frame_max)
        return "tc.frame_max";
    return NULL;
}

static const char *prof_file(const struct lk_profile *p)
{
    return p->path[0] != '\0' ? p->path : "the built-in packet profile";
}

/* The spacecraft of shared port PORT, from fleet index `first` on. owner: APIDS ints. */
static int check_port(struct sim_core **f, int n, int first, int *owner, char *err, size_t errlen)
{
    const struct sim_core *a = f[first];
    const char *port = a->cfg.shared_port, *path = a->cfg.scenario_path;
    for (int i = 0; i < APIDS; i++)
        owner[i] = -1;
    for (int k = first; k < n; k++) {
        const struct sim_core *c = f[k];
        if (c->cfg.shared_port == NULL || strcmp(c->cfg.shared_port, port) != 0)
            continue;
        char kp[64];
        snprintf(kp, sizeof(kp), "fleet[%d].shared_port", k);
        if (c->tms == NULL)
            return yl_fail(err, errlen, path, kp,
                           "%s has no TM/TC databases, so nothing to send on shared port %s",
                           c->cfg.sc_name, port);
        const struct lk_profile *pa = &a->tms->link.prof, *pc = &c->tms->link.prof;
        const char *d = stream_diff(pa, pc);
        if (d != NULL) {
            snprintf(kp, sizeof(kp), "fleet[%d].link", k);
            return yl_fail(err, errlen, path, kp,
                           "shared port %s: %s's link (%s) differs from %s's (%s) in %s: the "
                           "spacecraft of one port speak one link",
                           port, c->cfg.sc_name, prof_file(pc), a->cfg.sc_name, prof_file(pa), d);
        }
        if (pa->kind == LK_PROFILE_CCSDS) {
            int *o = &owner[pc->scid]; /* 10 bits: inside the table */
            if (*o >= 0) {
                snprintf(kp, sizeof(kp), "fleet[%d].spacecraft_id", k);
                return yl_fail(err, errlen, path, kp,
                               "shared port %s: spacecraft id %u is %s's too (fleet[%d]): the "
                               "spacecraft of one port need distinct spacecraft ids (%s "
                               "sets it; a fleet entry may give its own)",
                               port, pc->scid, f[*o]->cfg.sc_name, *o, prof_file(pc));
            }
            *o = k;
            continue;
        }
        uint16_t ap[3];
        int na = tms_apids(c->tms, ap);
        for (int j = 0; j < na; j++) {
            int *o = &owner[ap[j] % APIDS];
            if (*o >= 0 && *o != k) {
                snprintf(kp, sizeof(kp), "fleet[%d].apid_offset", k);
                return yl_fail(err, errlen, path, kp,
                               "shared port %s: APID %u is %s's too (fleet[%d]): the spacecraft "
                               "of one port need disjoint APIDs (give each its own apid_offset)",
                               port, ap[j], f[*o]->cfg.sc_name, *o);
            }
            *o = k;
        }
    }
    return 0;
}

int sim_share_check(struct sim_core **f, int n, char *err, size_t errlen)
{
    int *owner = malloc(APIDS * sizeof(*owner));
    if (owner == NULL) {
        snprintf(err, errlen, "out of memory checking the shared ports");
        return -1;
    }
    int rc = 0;
    for (int k = 0; k < n && rc == 0; k++) {
        const char *port = f[k]->cfg.shared_port;
        if (port == NULL)
            continue;
        bool seen = false; /* checked with the port's first spacecraft */
        for (int j = 0; j < k && !seen; j++)
            seen = f[j]->cfg.shared_port != NULL && strcmp(f[j]->cfg.shared_port, port) == 0;
        if (!seen)
            rc = check_port(f, n, k, owner, err, errlen);
    }
    free(owner);
    return rc;
}

/* Operations features of a running simulator (issue 6): event files, anomalies, save/restore and
 * recording. One struct ops hangs off struct sim (sim->ops); the kernel calls ops_tick() after
 * every tick through sim->tick_hook, and ctl_exec() hands the commands event, anomaly, save,
 * restore and record to ops_exec(). Everything here runs with the simulator lock held. */
#ifndef ARTSS_OPS_H
#define ARTSS_OPS_H

#include <stdatomic.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "ops/anom.h"
#include "ops/evf.h"

struct sim;
struct rec;
struct cl_cmd;
struct ctl_out;

#define OPS_REC_FLEET_MAX 64 /* spacecraft of a whole-fleet recording (a writer thread each) */

struct ops {
    uint64_t generation; /* of the core the state below belongs to */
    struct evf_run evf;
    /* The active anomalies of each spacecraft, by fleet index (CFG_FLEET_MAX entries). */
    struct anom_set *anom;
    struct rec *rec;
    int rec_sc; /* the fleet index of the spacecraft being recorded */
    /* A whole-fleet recording (`record start` without a spacecraft, docs/fleet.md): rec records
     * the first spacecraft, these the others, one file each, started and stopped together. */
    struct rec **more;
    int nmore;
    /* Batch runs (artss run): record without loss; stop at until_ns, or when the event file is
     * done when until_ns < 0. */
    bool batch;
    int64_t until_ns;
    atomic_bool finished;
};

/* The anomaly set of the spacecraft s->core is (lock held). */
#define ops_anom(s) (&(s)->ops->anom[(s)->core->cfg.member])

/* Creates the ops state of S and installs the tick hook (before the sim thread starts). */
int ops_attach(struct sim *s, bool batch, char *err, size_t errlen);
/* Stops recording and frees it (after the sim thread has ended). */
void ops_detach(struct sim *s);

/* The tick hook. */
void ops_tick(struct sim *s);

/* event, anomaly, save, restore, record. Returns 0 or -1 with err, like ctl_exec. */
int ops_exec(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *o,
             char *err, size_t errlen);
/* The same for a client's command, called WITHOUT the lock: file work (save, restore, event load)
 * happens outside it, so no file operation delays or blocks the simulation thread. */
int ops_exec_unlocked(struct sim *s, const struct cl_cmd *cmd, const char *user, struct ctl_out *o,
                      char *err, size_t errlen);
/* Lines for `status`: event file, anomalies, recording. */
void ops_status(struct sim *s, struct ctl_out *o);

/* Starts recording into PATH with PROFILE (NULL: the default profile), for artss run --record. */
int ops_record(struct sim *s, const char *path, const char *profile, char *err, size_t errlen);

#endif

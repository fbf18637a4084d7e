/* The anomaly framework: the failure modes models declare (struct model_def anomalies[] and
 * anomaly()) listed, injected with checked parameters and cleared by name, for every model
 * alike. The set of active anomalies is plain data, saved and restored with the simulation. */
#ifndef ARTSS_ANOM_H
#define ARTSS_ANOM_H

#include <stddef.h>
#include <stdint.h>

struct sim;
struct sim_core;
struct ctl_out;

#define ANOM_MAX_ACTIVE 32
#define ANOM_MAX_PARAMS 8

struct anom_active {
    int32_t model; /* index into sim_core.models */
    int32_t index; /* into the model's anomalies[] */
    int32_t nargs;
    double args[ANOM_MAX_PARAMS];
    int64_t t_ns; /* when injected */
};

struct anom_set {
    int32_t n;
    struct anom_active a[ANOM_MAX_ACTIVE];
};

/* One line per anomaly of every model: "model.name params... : description". */
void anom_list(const struct sim_core *c, struct ctl_out *o);
/* NAME is "name" or "model.name"; KV are "PARAM=VALUE". Returns 0, or -1 with the reason (and
 * nothing changed). */
/* Resolves NAME and its PARAM=VALUE arguments (defaults for those not given) without changing
 * anything: what inject checks first, and what event files check when they are loaded. */
int anom_parse(const struct sim_core *c, const char *name, const char (*kv)[256], int nkv, int *m,
               int *k, double *args, char *err, size_t errlen);
int anom_inject(struct anom_set *set, struct sim *s, const char *name, const char (*kv)[256],
                int nkv, const char *user, struct ctl_out *o, char *err, size_t errlen);
int anom_clear(struct anom_set *set, struct sim *s, const char *name, const char *user,
               struct ctl_out *o, char *err, size_t errlen);
/* `status` lines: "anomalies N" and one "anomaly model.name P=V ... since T" per active one. */
void anom_status(const struct anom_set *set, const struct sim_core *c, struct ctl_out *o);

#endif

/* Campaigns (issue 16): a campaign file names scenarios, event files (procedures), a seed range,
 * anomaly sets, parameter dispersions and what to collect; camp_load() reads and validates it,
 * and the matrix expands to runs, each named by a stable id (SCENARIO.PROCEDURE.ANOMALIES.SEED)
 * from which everything about the run follows: its overrides are sampled from the campaign seed
 * and the id alone (camp_rng.c), so `artss campaign FILE --only ID` repeats it bit for bit. */
#ifndef ARTSS_CAMP_H
#define ARTSS_CAMP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "config/cfg.h"
#include "ops/anom.h"

#define CAMP_NAME_MAX 64
#define CAMP_ID_MAX   (4 * CAMP_NAME_MAX + 24)
#define CAMP_MAX_LIST 64 /* scenarios, procedures, anomaly sets, collected values each */
#define CAMP_MAX_DISP (CFG_MAX_OVERRIDES - 1) /* the scenario seed is an override too */
#define CAMP_MAX_INJ  16                      /* injections in one anomaly set */

struct camp_inject {
    int64_t at_ns;
    char name[96]; /* model.anomaly */
    char kv[ANOM_MAX_PARAMS][256];
    int nkv;
};

struct camp_anomset {
    char name[CAMP_NAME_MAX];
    int n;
    struct camp_inject inj[CAMP_MAX_INJ];
};

enum camp_dist { CAMP_UNIFORM, CAMP_NORMAL, CAMP_CHOICE };

struct camp_disp {
    enum cfg_file file;
    char path[128];
    enum camp_dist dist;
    double a, b; /* uniform: min, max; normal: mean, sigma */
    int nvalues; /* choice */
    char values[16][128];
};

enum camp_kind { CAMP_AT, CAMP_END, CAMP_MAXIMUM, CAMP_MINIMUM };

struct camp_collect {
    char name[CAMP_NAME_MAX];
    char pool[64];
    enum camp_kind kind;
    int64_t at_ns; /* CAMP_AT */
};

struct camp_proc {
    char name[CAMP_NAME_MAX]; /* the file name without its folder and .evt */
    char path[CFG_PATH_MAX];  /* resolved against the campaign file's folder */
};

struct camp {
    char path[CFG_PATH_MAX]; /* the campaign file */
    char name[CAMP_NAME_MAX];
    uint64_t seed;                  /* the campaign seed: dispersions */
    uint64_t seed_from, seed_count; /* scenario seeds seed_from .. seed_from + count - 1 */
    int64_t until_ns;               /* < 0: until the event file is done */
    double timeout_s;               /* wall-clock budget of one run */
    int nscen, nproc, nanom, ndisp, ncoll;
    char scen[CAMP_MAX_LIST][CFG_PATH_MAX]; /* as given: a name or a path */
    char scen_name[CAMP_MAX_LIST][CAMP_NAME_MAX];
    struct camp_proc proc[CAMP_MAX_LIST];
    struct camp_anomset anom[CAMP_MAX_LIST];
    struct camp_disp disp[CAMP_MAX_DISP];
    struct camp_collect coll[CAMP_MAX_LIST];
};

/* One run of the matrix. */
struct camp_run {
    long index; /* in the expansion order: scenario, procedure, anomaly set, seed */
    char id[CAMP_ID_MAX];
    int scen, proc, anom;
    uint64_t seed;
    struct cfg_overrides ov; /* the scenario seed, then one per dispersion, in file order */
};

/* Reads and validates the campaign file PATH: 0, or -1 with "PATH:LINE: FIELD: reason". The
 * names it refers to (scenarios, pool entries, anomalies) are checked against a built simulation
 * by camp_check(). */
int camp_load(struct camp *c, const char *path, char *err, size_t errlen);
/* Builds each scenario once and checks that every procedure loads on it, every collected pool
 * entry exists and every injection names an anomaly with valid arguments. 0 or -1 with err. */
int camp_check(const struct camp *c, const char *data_dir, char *err, size_t errlen);

long camp_nruns(const struct camp *c);
/* The run at INDEX (0 .. camp_nruns - 1), with its overrides sampled. */
void camp_run_at(const struct camp *c, long index, struct camp_run *r);
/* The index of the run named ID, or -1. */
long camp_find(const struct camp *c, const char *id);

/* The sample of dispersion D for run ID as override text ("%.17g" for numbers). */
void camp_sample(const struct camp *c, int d, const char *id, char *out, size_t len);

/* The generator: xoshiro256** seeded by splitmix64 from (campaign seed, FNV-1a of the run id,
 * dispersion index); uniform doubles from its top 53 bits, normals by Box-Muller. */
struct camp_rng {
    uint64_t s[4];
};
uint64_t camp_fnv1a(const char *s);
void camp_rng_seed(struct camp_rng *r, uint64_t seed, uint64_t id_hash, uint64_t stream);
uint64_t camp_rng_next(struct camp_rng *r);
double camp_rng_uniform(struct camp_rng *r); /* [0, 1) */
double camp_rng_normal(struct camp_rng *r);  /* mean 0, sigma 1 */

#endif

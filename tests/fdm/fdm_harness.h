/* Test and benchmark harness for the FDM: loads the real `fdm` section of a spacecraft file with
 * libcyaml, prepares it, and runs the model's own setup/reset/step on a pool the caller owns, so
 * that tests can define test-only input entries (a thruster, a torquer) beside the model. */
#ifndef ARTSS_FDM_HARNESS_H
#define ARTSS_FDM_HARNESS_H

#include "kernel/model.h"
#include "kernel/sim_bind.h"
#include "models/fdm/fdm_model.h"

struct fdm_harness {
    struct fdm_params *params; /* loaded by libcyaml, owned by the harness */
    struct fdm_init init;
    const struct fdm_init *initp; /* &init, or NULL for "no initial section" */
    struct pool pool;
    struct model_setup setup;
    struct fdm_io io;
    struct fdm_state st;
    struct simtime_epoch epoch;
    struct model_ctx ctx;
    int64_t t_ns;
};

/* Loads data/spacecraft/artss-geo/spacecraft.yaml (ARTSS_DATA_DIR), checks and prepares it and
 * sets the epoch. Returns 0 or -1 with a message on stderr. */
int fdm_h_load(struct fdm_harness *h, const char *epoch_utc);
/* setup + bind_resolve + reset. Define test input entries in h->pool before calling. */
int fdm_h_start(struct fdm_harness *h);
void fdm_h_step(struct fdm_harness *h);
double fdm_h_get(const struct fdm_harness *h, const char *name);
void fdm_h_free(struct fdm_harness *h);

#endif

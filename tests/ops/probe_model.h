/* Two small test models with anomalies, for the operations tests: the real models' anomalies
 * arrive with their own engineers; these exercise the framework itself. */
#ifndef ARTSS_TEST_PROBE_MODEL_H
#define ARTSS_TEST_PROBE_MODEL_H

#include "kernel/model.h"
#include "kernel/rng.h"

struct probe_state {
    double level;  /* integrates 1 per second */
    double bias;   /* added by the 'bias' anomaly */
    int32_t stuck; /* 'stuck' anomaly: the level output freezes */
    struct rng rng;
    double noise;
};

struct probe_io {
    pool_id level, noise, bias;
};

extern const struct model_def probe_model;  /* "probe": anomalies stuck, bias(offset) */
extern const struct model_def probe2_model; /* "probe2": anomaly stuck */

struct sim;

/* A simulator context around a core of the probe models (both when both, else probe only), with
 * the operations state attached, running; no sim thread: tests tick it themselves. */
struct sim *probe_sim(bool both);
void probe_sim_free(struct sim *s);
/* One tick as the sim thread runs it (models, then the operations hook). */
void probe_ticks(struct sim *s, int n);
/* Parses and executes LINE as the control port would; returns ctl_exec's result, with the reply's
 * lines (or the error) in reply. */
int probe_cmd(struct sim *s, const char *line, char *reply, size_t len);
#endif

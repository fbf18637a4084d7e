/* A whole simulator (the shipped default scenario, with the operations features) built once per
 * fuzzing process, for the harnesses that need a running core: snapshot restore, event files.
 * libFuzzer gives no context pointer, so it lives in a static of fuzz_sim.c. */
#ifndef ARTSS_FUZZ_SIM_H
#define ARTSS_FUZZ_SIM_H

#include "kernel/sim.h"

/* The simulator, built at the first call; its file directory is a fresh folder under /tmp. */
struct sim *fuzz_sim(void);
/* Writes LEN bytes to NAME inside the file directory. */
void fuzz_put(struct sim *s, const char *name, const void *data, size_t len);

#endif

/* The model registry: the table of every model the simulator can run, in execution order within
 * a tick. Adding a model means adding a line to registry.c, never editing the kernel. */
#ifndef ARTSS_REGISTRY_H
#define ARTSS_REGISTRY_H

#include "kernel/model.h"

/* Returns the table and its length. A spacecraft file enables models by naming their sections. */
const struct model_def *const *registry_models(int *count);
const struct model_def *registry_find(const char *name);

#endif

/* The binder that model setup() functions talk to (model_out / model_in in model.h): outputs
 * become pool entries at once; inputs are recorded and resolved after every model has declared its
 * outputs, so models can be listed in any order. */
#ifndef ARTSS_SIM_BIND_H
#define ARTSS_SIM_BIND_H

#include <stddef.h>

#include "kernel/pool.h"

#define BIND_MAX_INPUTS 2048

struct bind_input {
    pool_id *slot;
    char name[POOL_NAME_MAX + 16];
    char model[POOL_OWNER_MAX];
};

struct model_setup {
    struct pool *pool;
    const char *model; /* the model being set up */
    int ninputs;
    struct bind_input inputs[BIND_MAX_INPUTS];
    char err[400]; /* the first problem */
    int failed;
};

void bind_begin(struct model_setup *s, struct pool *pool);
/* Resolves every recorded input. Returns 0, or -1 with s->err naming the model and entry. */
int bind_resolve(struct model_setup *s);

#endif

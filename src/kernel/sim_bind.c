/* Output declaration and deferred input binding for model setup(). */
#include "kernel/sim_bind.h"

#include <stdio.h>
#include <string.h>

#include "kernel/model.h"

void bind_begin(struct model_setup *s, struct pool *pool)
{
    memset(s, 0, sizeof(*s));
    s->pool = pool;
}

static int fail(struct model_setup *s, const char *fmt, const char *a, const char *b)
{
    if (!s->failed)
        snprintf(s->err, sizeof(s->err), fmt, a, b);
    s->failed = 1;
    return -1;
}

int model_out(struct model_setup *s, pool_id *id, const char *name, const char *unit)
{
    char why[300];
    pool_id got = pool_define(s->pool, name, unit, s->model, why, sizeof(why));
    if (got < 0) {
        *id = -1;
        return fail(s, "model '%s': %s", s->model, why);
    }
    *id = got;
    return 0;
}

int model_in(struct model_setup *s, pool_id *id, const char *name)
{
    *id = -1;
    if (!pool_name_ok(name))
        return fail(s,
                    "model '%s': input '%s' is not a pool name (upper-case words joined by "
                    "dots)",
                    s->model, name);
    if (s->ninputs >= BIND_MAX_INPUTS)
        return fail(s, "model '%s': more than the kernel's limit of inputs (binding '%s')",
                    s->model, name);
    struct bind_input *in = &s->inputs[s->ninputs++];
    in->slot = id;
    snprintf(in->name, sizeof(in->name), "%s", name);
    snprintf(in->model, sizeof(in->model), "%s", s->model);
    return 0;
}

int bind_resolve(struct model_setup *s)
{
    if (s->failed)
        return -1;
    for (int i = 0; i < s->ninputs; i++) {
        struct bind_input *in = &s->inputs[i];
        *in->slot = pool_find(s->pool, in->name);
        if (*in->slot < 0) {
            snprintf(s->err, sizeof(s->err),
                     "model '%s': input '%s' is not written by any model of this spacecraft "
                     "(check the spelling, or add the model that writes it to `models`)",
                     in->model, in->name);
            s->failed = 1;
            return -1;
        }
    }
    return 0;
}

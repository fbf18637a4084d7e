/* libFuzzer target for the control-language parser and completion (built with -DARTSS_FUZZ=ON):
 * any bytes must give 0, 1 or -1 without a crash, and an accepted command must satisfy what the
 * executor relies on: argument counts within the grammar, names that are pool names, numbers in
 * range, a non-empty error message otherwise. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "ctl/cl.h"
#include "kernel/pool.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 2 * CL_LINE_MAX)
        return 0;
    char *line = malloc(size + 1);
    struct cl_cmd *c = malloc(sizeof(*c));
    char err[512];
    memcpy(line, data, size);
    line[size] = '\0';
    int r = cl_parse(line, c, err, sizeof(err));
    if (r == -1 && err[0] == '\0')
        abort();
    if (r == 0) {
        const struct cl_verbspec *v = cl_lookup(cl_verb_word(c->verb));
        if (v == NULL || c->nargs < 0 || c->nargs > CL_MAX_ARGS || c->nopts > v->nopts)
            abort();
        for (int i = 0; i < c->nargs; i++) {
            const struct cl_argspec *a = &v->args[i < v->nargs ? i : v->nargs - 1];
            if (a->kind == CL_K_NAME && !pool_name_ok(c->args[i]))
                abort();
            if (!isfinite(c->num[i]))
                abort();
            if (a->kind == CL_K_SPEED && c->num[i] != 0 &&
                (c->num[i] < a->min || c->num[i] > a->max))
                abort();
        }
        for (int i = 0; i < c->nopts; i++) {
            if (!isfinite(c->opts[i].num))
                abort();
        }
    }
    struct cl_comp comp = cl_complete_context(line, strlen(line) / 2);
    int state = 0;
    const char *names[] = {"AOCS.ESA.ROLL"};
    while (cl_complete_next(&comp, line + (comp.start <= strlen(line) ? comp.start : 0), &state,
                            names, 1) != NULL)
        ;
    free(c);
    free(line);
    return r == 0 || r == 1 || r == -1 ? 0 : (abort(), 0);
}

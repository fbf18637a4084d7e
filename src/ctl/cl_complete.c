/* Tab completion for the control language: works out from the grammar what the word under the
 * cursor is (a command word, an option, a pool name, a severity ...) and lists the candidates.
 * Pure functions over the text, so artss-cli's readline hook and the web console share them. */
#include "ctl/cl.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "kernel/evlog.h"

struct word {
    size_t start, end;
};

static bool blank(char c)
{
    return c == ' ' || c == '\t';
}

static struct cl_comp context_of_arg(const struct cl_verbspec *v, int index)
{
    struct cl_comp c = {CL_COMP_NONE, v, 0, ""};
    const struct cl_argspec *a = NULL;
    if (index < v->nargs)
        a = &v->args[index];
    else if (v->nargs > 0 && (v->args[v->nargs - 1].flags & CL_REPEAT))
        a = &v->args[v->nargs - 1];
    if (a == NULL)
        return c;
    switch (a->kind) {
    case CL_K_NAME:
    case CL_K_PATTERN:
        c.kind = CL_COMP_NAME;
        break;
    case CL_K_VERB:
        c.kind = CL_COMP_VERB;
        break;
    case CL_K_SPEED:
        c.kind = CL_COMP_SPEED;
        break;
    case CL_K_SEVERITY:
        c.kind = CL_COMP_SEVERITY;
        break;
    default:
        break;
    }
    return c;
}

struct cl_comp cl_complete_context(const char *line, size_t point)
{
    struct cl_comp none = {CL_COMP_NONE, NULL, point, ""};
    /* Split what lies before the cursor into words; the last one is being completed (empty when
     * the cursor follows a blank). Quotes and comments are not completed. */
    struct word w[CL_MAX_ARGS + 2 * CL_MAX_OPTS + 2];
    int nw = 0;
    size_t i = 0;
    for (;;) {
        while (i < point && blank(line[i]))
            i++;
        if (i >= point)
            break;
        if (line[i] == '"' || line[i] == '#')
            return none;
        size_t s = i;
        while (i < point && !blank(line[i])) {
            if (line[i] == '"' || line[i] == '#')
                return none;
            i++;
        }
        if (nw >= (int)(sizeof(w) / sizeof(w[0])))
            return none;
        w[nw].start = s;
        w[nw].end = i;
        nw++;
    }
    bool fresh = point == 0 || blank(line[point - 1]);
    size_t start = fresh ? point : w[nw - 1].start;
    int before = fresh ? nw : nw - 1; /* complete words before the one being typed */
    if (before == 0) {
        struct cl_comp c = {CL_COMP_VERB, NULL, start, ""};
        return c;
    }
    char verb[32];
    size_t vl = w[0].end - w[0].start;
    if (vl >= sizeof(verb))
        return none;
    memcpy(verb, line + w[0].start, vl);
    verb[vl] = '\0';
    const struct cl_verbspec *v = cl_lookup(verb);
    if (v == NULL)
        return none;
    if (!fresh && strncmp(line + start, "--", 2) == 0) {
        struct cl_comp c = {CL_COMP_OPTION, v, start, ""};
        return c;
    }
    /* Count the positional arguments so far, skipping options and the values they take. */
    int index = 0;
    for (int k = 1; k < before; k++) {
        if (strncmp(line + w[k].start, "--", 2) != 0) {
            index++;
            continue;
        }
        char name[32];
        size_t nl = w[k].end - w[k].start - 2;
        if (nl >= sizeof(name) || memchr(line + w[k].start, '=', w[k].end - w[k].start))
            continue;
        memcpy(name, line + w[k].start + 2, nl);
        name[nl] = '\0';
        for (int o = 0; o < v->nopts; o++) {
            if (strcasecmp(v->opts[o].name, name) != 0 || v->opts[o].arg == NULL)
                continue;
            if (k + 1 == before) { /* the word being typed is this option's value */
                struct cl_comp c = {CL_COMP_NONE, v, start, ""};
                if (v->opts[o].kind == CL_K_SEVERITY)
                    c.kind = CL_COMP_SEVERITY;
                return c;
            }
            k++;
            break;
        }
    }
    struct cl_comp c = context_of_arg(v, index);
    c.start = start;
    return c;
}

static bool starts(const char *s, const char *prefix)
{
    return strncasecmp(s, prefix, strlen(prefix)) == 0;
}

const char *cl_complete_next(struct cl_comp *c, const char *prefix, int *state,
                             const char *const *names, int nnames)
{
    static const char *const speed[] = {"max"};
    int n = 0;
    const struct cl_verbspec *g = cl_grammar(&n);
    for (;;) {
        int i = (*state)++;
        const char *cand = NULL;
        switch (c->kind) {
        case CL_COMP_NONE:
            return NULL;
        case CL_COMP_VERB:
            if (i >= n)
                return NULL;
            cand = g[i].word;
            break;
        case CL_COMP_OPTION:
            if (c->verb == NULL || i >= c->verb->nopts)
                return NULL;
            snprintf(c->word, sizeof(c->word), "--%s", c->verb->opts[i].name);
            cand = c->word;
            break;
        case CL_COMP_NAME:
            if (i >= nnames)
                return NULL;
            cand = names[i];
            break;
        case CL_COMP_SEVERITY:
            if (i > EV_ERROR)
                return NULL;
            cand = ev_severity_name((enum ev_severity)i);
            break;
        case CL_COMP_SPEED:
            if (i >= 1)
                return NULL;
            cand = speed[i];
            break;
        }
        if (cand != NULL && starts(cand, prefix))
            return cand;
    }
}

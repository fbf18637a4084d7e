/* Conditions of event files (`wait until`, `expect`): comparisons of pool entries and numbers
 * joined by and / or / not and parentheses, parsed once at load time into a small tree of pool
 * ids so that evaluating one in the tick does no name lookup and no allocation. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "ops/evf.h"

struct cparse {
    const char *p;
    const struct pool *pool;
    struct evf_cond *c;
    char *why;
    size_t whylen;
    int depth;
};

static void skip_ws(struct cparse *cp)
{
    while (isspace((unsigned char)*cp->p))
        cp->p++;
}

static int fail(struct cparse *cp, const char *fmt, const char *arg)
{
    snprintf(cp->why, cp->whylen, fmt, arg);
    return -1;
}

/* Reads a word of [A-Za-z0-9_.+-] (a name or a number) into buf. */
static size_t read_word(struct cparse *cp, char *buf, size_t len)
{
    size_t n = 0;
    const char *q = cp->p;
    while (*q != '\0' && (isalnum((unsigned char)*q) || *q == '_' || *q == '.' ||
                          ((*q == '+' || *q == '-') && (n == 0 || q[-1] == 'e' || q[-1] == 'E')))) {
        if (n + 1 < len)
            buf[n++] = *q;
        q++;
    }
    buf[n] = '\0';
    return (size_t)(q - cp->p);
}

static bool is_keyword(const char *w)
{
    return strcasecmp(w, "and") == 0 || strcasecmp(w, "or") == 0 || strcasecmp(w, "not") == 0;
}

static int operand(struct cparse *cp, struct evf_operand *o)
{
    skip_ws(cp);
    char w[POOL_NAME_MAX + 8];
    size_t used = read_word(cp, w, sizeof(w));
    if (used == 0)
        return fail(cp, "expected a pool entry name or a number at '%s'", cp->p);
    char *end;
    double v = strtod(w, &end);
    if (*end == '\0' && end != w) {
        if (!isfinite(v))
            return fail(cp, "'%s' is not a finite number", w);
        o->id = -1;
        o->num = v;
    } else {
        if (used >= POOL_NAME_MAX || is_keyword(w))
            return fail(cp, "expected a pool entry name or a number, got '%s'", w);
        o->id = pool_find(cp->pool, w);
        if (o->id < 0)
            return fail(cp, "no pool entry '%s'", w);
        o->num = 0;
    }
    cp->p += used;
    return 0;
}

static int new_node(struct cparse *cp)
{
    if (cp->c->n >= EVF_COND_NODES)
        return fail(cp, "condition too long (at most %s comparisons and operators)", "24");
    memset(&cp->c->node[cp->c->n], 0, sizeof(cp->c->node[0]));
    return cp->c->n++;
}

static int expr(struct cparse *cp);

static int factor(struct cparse *cp)
{
    skip_ws(cp);
    if (++cp->depth > EVF_COND_NODES)
        return fail(cp, "condition nested too deeply%s", "");
    if (*cp->p == '(') {
        cp->p++;
        int e = expr(cp);
        if (e < 0)
            return -1;
        skip_ws(cp);
        if (*cp->p != ')')
            return fail(cp, "expected ')' at '%s'", cp->p);
        cp->p++;
        cp->depth--;
        return e;
    }
    if (*cp->p == '!' && cp->p[1] != '=') {
        cp->p++;
    } else if (strncasecmp(cp->p, "not", 3) == 0 && !isalnum((unsigned char)cp->p[3]) &&
               cp->p[3] != '_' && cp->p[3] != '.') {
        cp->p += 3;
    } else {
        struct evf_operand l, r;
        if (operand(cp, &l) != 0)
            return -1;
        skip_ws(cp);
        static const char *const ops[] = {"<=", ">=", "==", "!=", "<", ">"};
        static const enum evf_cmp cmps[] = {EVF_LE, EVF_GE, EVF_EQ, EVF_NE, EVF_LT, EVF_GT};
        int k = 0;
        while (k < 6 && strncmp(cp->p, ops[k], strlen(ops[k])) != 0)
            k++;
        if (k == 6)
            return fail(cp, "expected a comparison (< <= > >= == !=) at '%s'", cp->p);
        cp->p += strlen(ops[k]);
        if (operand(cp, &r) != 0)
            return -1;
        int n = new_node(cp);
        if (n < 0)
            return -1;
        cp->c->node[n] = (struct evf_node){.kind = EVF_N_CMP, .cmp = cmps[k], .lhs = l, .rhs = r};
        cp->depth--;
        return n;
    }
    int a = factor(cp);
    if (a < 0)
        return -1;
    int n = new_node(cp);
    if (n < 0)
        return -1;
    cp->c->node[n] = (struct evf_node){.kind = EVF_N_NOT, .a = a};
    cp->depth--;
    return n;
}

/* Is the next token the logical word W (or its symbol S)? Consumes it when it is. */
static bool take(struct cparse *cp, const char *w, const char *s)
{
    skip_ws(cp);
    size_t wl = strlen(w);
    if (strncasecmp(cp->p, w, wl) == 0 && !isalnum((unsigned char)cp->p[wl]) && cp->p[wl] != '_') {
        cp->p += wl;
        return true;
    }
    if (strncmp(cp->p, s, 2) == 0) {
        cp->p += 2;
        return true;
    }
    return false;
}

static int binary(struct cparse *cp, bool is_or)
{
    int a = is_or ? binary(cp, false) : factor(cp);
    if (a < 0)
        return -1;
    while (is_or ? take(cp, "or", "||") : take(cp, "and", "&&")) {
        int b = is_or ? binary(cp, false) : factor(cp);
        if (b < 0)
            return -1;
        int n = new_node(cp);
        if (n < 0)
            return -1;
        cp->c->node[n] = (struct evf_node){.kind = is_or ? EVF_N_OR : EVF_N_AND, .a = a, .b = b};
        a = n;
    }
    return a;
}

static int expr(struct cparse *cp)
{
    return binary(cp, true);
}

int evf_cond_parse(const char *text, const struct pool *pool, struct evf_cond *c, char *why,
                   size_t whylen)
{
    struct cparse cp = {.p = text, .pool = pool, .c = c, .why = why, .whylen = whylen};
    c->n = 0;
    int root = expr(&cp);
    if (root < 0)
        return -1;
    skip_ws(&cp);
    if (*cp.p != '\0')
        return fail(&cp, "unexpected '%s' after the condition", cp.p);
    if (root != c->n - 1) /* the root is always the last node built */
        return fail(&cp, "internal: condition root %s", "misplaced");
    return 0;
}

static double value(const struct evf_operand *o, const struct pool *pool)
{
    return o->id >= 0 ? pool_reported(pool, o->id) : o->num;
}

static bool eval(const struct evf_cond *c, int i, const struct pool *pool)
{
    const struct evf_node *n = &c->node[i];
    switch (n->kind) {
    case EVF_N_AND:
        return eval(c, n->a, pool) && eval(c, n->b, pool);
    case EVF_N_OR:
        return eval(c, n->a, pool) || eval(c, n->b, pool);
    case EVF_N_NOT:
        return !eval(c, n->a, pool);
    case EVF_N_CMP:
        break;
    }
    /* An entry that is invalid (never written, or its source says so) satisfies no comparison. */
    if ((n->lhs.id >= 0 && !pool->e[n->lhs.id].valid) ||
        (n->rhs.id >= 0 && !pool->e[n->rhs.id].valid))
        return false;
    double l = value(&n->lhs, pool), r = value(&n->rhs, pool);
    switch (n->cmp) {
    case EVF_LT:
        return l < r;
    case EVF_LE:
        return l <= r;
    case EVF_GT:
        return l > r;
    case EVF_GE:
        return l >= r;
    case EVF_EQ:
        return l == r;
    case EVF_NE:
        return l != r;
    }
    return false;
}

bool evf_cond_eval(const struct evf_cond *c, const struct pool *pool)
{
    return c->n > 0 && eval(c, c->n - 1, pool);
}

void evf_cond_values(const struct evf_cond *c, const struct pool *pool, char *buf, size_t len)
{
    size_t off = 0;
    buf[0] = '\0';
    for (int i = 0; i < c->n && off < len; i++) {
        const struct evf_operand *ops[2] = {&c->node[i].lhs, &c->node[i].rhs};
        if (c->node[i].kind != EVF_N_CMP)
            continue;
        for (int k = 0; k < 2 && off < len; k++) {
            if (ops[k]->id < 0)
                continue;
            const struct pool_entry *e = &pool->e[ops[k]->id];
            off +=
                (size_t)snprintf(buf + off, len - off, "%s%s=%.10g%s", off > 0 ? " " : "", e->name,
                                 pool_reported(pool, ops[k]->id), e->valid ? "" : "(invalid)");
        }
    }
}

size_t evf_cond_values_max(const struct evf_cond *c, const struct pool *pool)
{
    size_t n = 1;
    for (int i = 0; i < c->n; i++) {
        const struct evf_operand *ops[2] = {&c->node[i].lhs, &c->node[i].rhs};
        for (int k = 0; k < 2 && c->node[i].kind == EVF_N_CMP; k++)
            if (ops[k]->id >= 0) /* " NAME=" + %.10g (at most 17) + "(invalid)" */
                n += 1 + strlen(pool->e[ops[k]->id].name) + 1 + 17 + 9;
    }
    return n;
}

bool evf_cond_touched(const struct evf_cond *c, const struct pool *pool, int64_t t_ns)
{
    for (int i = 0; i < c->n; i++) {
        const struct evf_node *n = &c->node[i];
        if (n->kind == EVF_N_CMP && ((n->lhs.id >= 0 && pool->e[n->lhs.id].t_ns >= t_ns) ||
                                     (n->rhs.id >= 0 && pool->e[n->rhs.id].t_ns >= t_ns)))
            return true;
    }
    return false;
}

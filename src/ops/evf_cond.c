/* Conditions of event files (`wait until`, `expect`): comparisons of pool entries and numbers
 * joined by and / or / not and parentheses, parsed once at load time into a small tree of pool
 * ids so that evaluating one in the tick does no name lookup and no allocation. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "kernel/sim.h"
#include "ops/evf.h"

struct cparse {
    const char *p;
    const struct pool *pool;
    const struct sim *s; /* the fleet NAME:ENTRY is looked up in; NULL: not yet */
    bool prefixed;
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
    while (*q != '\0' && (isalnum((unsigned char)*q) || *q == '_' || *q == '.' || *q == ':' ||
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
    char w[CFG_SCNAME_MAX + POOL_NAME_MAX + 8];
    size_t used = read_word(cp, w, sizeof(w));
    if (used == 0)
        return fail(cp, "expected a pool entry name or a number at '%s'", cp->p);
    if (used >= sizeof(w) - 1)
        return fail(cp, "expected a pool entry name or a number, got '%s...'", w);
    char *end;
    double v = strtod(w, &end);
    if (*end == '\0' && end != w) {
        if (!isfinite(v))
            return fail(cp, "'%s' is not a finite number", w);
        o->id = -1;
        o->sc = EVF_SC_FIRST;
        o->num = v;
    } else {
        const char *colon = strchr(w, ':'), *entry = colon != NULL ? colon + 1 : w;
        if (strlen(entry) >= POOL_NAME_MAX || is_keyword(w) || *entry == '\0' ||
            strchr(entry, ':') != NULL)
            return fail(cp, "expected a pool entry name or a number, got '%s'", w);
        o->num = 0;
        o->sc = EVF_SC_FIRST;
        const struct pool *pool = cp->pool;
        if (colon != NULL) { /* NAME:ENTRY, an entry of spacecraft NAME of the fleet */
            cp->prefixed = true;
            size_t n = (size_t)(colon - w);
            for (size_t i = 0; i < n; i++)
                if (!isalnum((unsigned char)w[i]) && w[i] != '_' && w[i] != '-')
                    return fail(cp, "'%s': a spacecraft name is letters, digits, '_' and '-'", w);
            if (n == 0 || n >= CFG_SCNAME_MAX)
                return fail(cp, "'%s': expected NAME:ENTRY", w);
            if (cp->s == NULL) {
                o->sc = EVF_SC_UNBOUND;
                o->id = -2;
                cp->p += used;
                return 0;
            }
            char name[CFG_SCNAME_MAX];
            snprintf(name, sizeof(name), "%.*s", (int)n, w);
            o->sc = sim_fleet_find(cp->s, name);
            if (o->sc < 0)
                return fail(cp, "no spacecraft '%s' in the fleet", name);
            pool = &sim_sc(cp->s, o->sc)->pool;
        }
        o->id = pool_find(pool, entry);
        if (o->id < 0)
            return fail(cp, "no pool entry '%s'", w);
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

int evf_cond_parse(const char *text, const struct pool *pool, const struct sim *s,
                   struct evf_cond *c, bool *prefixed, char *why, size_t whylen)
{
    struct cparse cp = {.p = text, .pool = pool, .s = s, .c = c, .why = why, .whylen = whylen};
    c->n = 0;
    int root = expr(&cp);
    if (prefixed != NULL)
        *prefixed = cp.prefixed;
    if (root < 0)
        return -1;
    skip_ws(&cp);
    if (*cp.p != '\0')
        return fail(&cp, "unexpected '%s' after the condition", cp.p);
    if (root != c->n - 1) /* the root is always the last node built */
        return fail(&cp, "internal: condition root %s", "misplaced");
    return 0;
}

/* The pool operand O reads: POOL, or that of the spacecraft its prefix named. NULL: unbound. */
static const struct pool *opool(const struct evf_operand *o, const struct pool *pool,
                                const struct sim *s)
{
    if (o->sc == EVF_SC_FIRST)
        return pool;
    if (o->sc < 0 || s == NULL || o->sc >= sim_fleet_count(s))
        return NULL;
    return &sim_sc(s, o->sc)->pool;
}

/* An operand that cannot be read now: an unbound or invalid entry (never written, or its source
 * says so). It satisfies no comparison. */
static bool unreadable(const struct evf_operand *o, const struct pool *pool, const struct sim *s)
{
    if (o->sc == EVF_SC_UNBOUND)
        return true;
    if (o->id < 0)
        return false;
    const struct pool *p = opool(o, pool, s);
    return p == NULL || !p->e[o->id].valid;
}

static double value(const struct evf_operand *o, const struct pool *pool, const struct sim *s)
{
    return o->id >= 0 ? pool_reported(opool(o, pool, s), o->id) : o->num;
}

static bool eval(const struct evf_cond *c, int i, const struct pool *pool, const struct sim *s)
{
    const struct evf_node *n = &c->node[i];
    switch (n->kind) {
    case EVF_N_AND:
        return eval(c, n->a, pool, s) && eval(c, n->b, pool, s);
    case EVF_N_OR:
        return eval(c, n->a, pool, s) || eval(c, n->b, pool, s);
    case EVF_N_NOT:
        return !eval(c, n->a, pool, s);
    case EVF_N_CMP:
        break;
    }
    if (unreadable(&n->lhs, pool, s) || unreadable(&n->rhs, pool, s))
        return false;
    double l = value(&n->lhs, pool, s), r = value(&n->rhs, pool, s);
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

bool evf_cond_eval(const struct evf_cond *c, const struct pool *pool, const struct sim *s)
{
    return c->n > 0 && eval(c, c->n - 1, pool, s);
}

void evf_cond_values(const struct evf_cond *c, const struct pool *pool, const struct sim *s,
                     char *buf, size_t len)
{
    size_t off = 0;
    buf[0] = '\0';
    for (int i = 0; i < c->n && off < len; i++) {
        const struct evf_operand *ops[2] = {&c->node[i].lhs, &c->node[i].rhs};
        if (c->node[i].kind != EVF_N_CMP)
            continue;
        for (int k = 0; k < 2 && off < len; k++) {
            const struct pool *p = opool(ops[k], pool, s);
            if (ops[k]->id < 0 || p == NULL)
                continue;
            const struct pool_entry *e = &p->e[ops[k]->id];
            const char *sc = ops[k]->sc >= 0 ? sim_sc(s, ops[k]->sc)->cfg.sc_name : "";
            off += (size_t)snprintf(buf + off, len - off, "%s%s%s%s=%.10g%s", off > 0 ? " " : "",
                                    sc, sc[0] != '\0' ? ":" : "", e->name,
                                    pool_reported(p, ops[k]->id), e->valid ? "" : "(invalid)");
        }
    }
}

size_t evf_cond_values_max(const struct evf_cond *c, const struct pool *pool)
{
    size_t n = 1;
    for (int i = 0; i < c->n; i++) {
        const struct evf_operand *ops[2] = {&c->node[i].lhs, &c->node[i].rhs};
        for (int k = 0; k < 2 && c->node[i].kind == EVF_N_CMP; k++)
            if (ops[k]->sc != EVF_SC_FIRST) /* " SC:NAME=" + %.10g + "(invalid)" at most */
                n += 1 + CFG_SCNAME_MAX + POOL_NAME_MAX + 1 + 17 + 9;
            else if (ops[k]->id >= 0) /* " NAME=" + %.10g (at most 17) + "(invalid)" */
                n += 1 + strlen(pool->e[ops[k]->id].name) + 1 + 17 + 9;
    }
    return n;
}

static bool written(const struct evf_operand *o, const struct pool *pool, const struct sim *s,
                    int64_t t_ns)
{
    const struct pool *p = o->id >= 0 ? opool(o, pool, s) : NULL;
    return p != NULL && p->e[o->id].t_ns >= t_ns;
}

bool evf_cond_touched(const struct evf_cond *c, const struct pool *pool, const struct sim *s,
                      int64_t t_ns)
{
    for (int i = 0; i < c->n; i++) {
        const struct evf_node *n = &c->node[i];
        if (n->kind == EVF_N_CMP &&
            (written(&n->lhs, pool, s, t_ns) || written(&n->rhs, pool, s, t_ns)))
            return true;
    }
    return false;
}

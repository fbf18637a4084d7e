/* The control-language parser: splits one line into words (quotes, escapes, comments), finds the
 * command in the grammar table and checks every argument and option against its kind, so that the
 * executor only ever sees well-formed commands. Every error names the command and what was wrong,
 * in the forms listed in docs/control-language.md. */
#include "ctl/cl.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

struct lexer {
    const char *s;
    size_t pos, end;
};

struct token {
    char text[CL_TOKEN_MAX];
    bool quoted;
    size_t col; /* 1-based column where the token starts, for messages */
};

/* The error context: the command word that prefixes every message. */
struct perr {
    char *buf;
    size_t len;
    char verb[40];
};

static void fail(struct perr *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void fail(struct perr *e, const char *fmt, ...)
{
    if (e->len == 0)
        return;
    int n = 0;
    if (e->verb[0] != '\0')
        n = snprintf(e->buf, e->len, "%s: ", e->verb);
    if (n < 0 || (size_t)n >= e->len)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->buf + n, e->len - (size_t)n, fmt, ap);
    va_end(ap);
}

static bool is_space(char c)
{
    return c == ' ' || c == '\t';
}

/* Next word of the line: 1 with tok filled, 0 at the end or at a comment, -1 on error. */
static int lex_next(struct lexer *lx, struct token *tok, struct perr *e)
{
    while (lx->pos < lx->end && is_space(lx->s[lx->pos]))
        lx->pos++;
    if (lx->pos >= lx->end || lx->s[lx->pos] == '#')
        return 0;
    size_t n = 0;
    tok->col = lx->pos + 1;
    tok->quoted = lx->s[lx->pos] == '"';
    if (tok->quoted) {
        lx->pos++;
        for (;;) {
            if (lx->pos >= lx->end) {
                fail(e, "unterminated quoted string (opened at column %zu)", tok->col);
                return -1;
            }
            char c = lx->s[lx->pos++];
            if (c == '"')
                break;
            if (c == '\\') {
                char d = lx->pos < lx->end ? lx->s[lx->pos] : '\0';
                if (d != '"' && d != '\\') {
                    fail(e, "unknown escape at column %zu (only \\\" and \\\\ are escapes)",
                         lx->pos);
                    return -1;
                }
                c = d;
                lx->pos++;
            }
            if (n + 1 >= CL_TOKEN_MAX) {
                fail(e, "word at column %zu is longer than %d characters", tok->col,
                     CL_TOKEN_MAX - 1);
                return -1;
            }
            tok->text[n++] = c;
        }
        if (lx->pos < lx->end && !is_space(lx->s[lx->pos]) && lx->s[lx->pos] != '#') {
            fail(e, "a quoted string must be followed by a space (column %zu)", lx->pos + 1);
            return -1;
        }
    } else {
        while (lx->pos < lx->end && !is_space(lx->s[lx->pos]) && lx->s[lx->pos] != '#') {
            char c = lx->s[lx->pos];
            if (c == '"') {
                fail(e, "unexpected '\"' inside a word at column %zu (quote the whole word)",
                     lx->pos + 1);
                return -1;
            }
            if (n + 1 >= CL_TOKEN_MAX) {
                fail(e, "word at column %zu is longer than %d characters", tok->col,
                     CL_TOKEN_MAX - 1);
                return -1;
            }
            tok->text[n++] = c;
            lx->pos++;
        }
    }
    tok->text[n] = '\0';
    return 1;
}

static const struct cl_optspec *find_opt(const struct cl_verbspec *v, const char *name)
{
    for (int i = 0; i < v->nopts; i++) {
        if (strcasecmp(v->opts[i].name, name) == 0)
            return &v->opts[i];
    }
    return NULL;
}

static void unknown_option(const struct cl_verbspec *v, const char *name, struct perr *e)
{
    if (v->nopts == 0) {
        fail(e, "unknown option '--%s' (%s takes no options)", name, v->word);
        return;
    }
    const char *cands[CL_SPEC_OPTS];
    for (int i = 0; i < v->nopts; i++)
        cands[i] = v->opts[i].name;
    const char *s = cl_closest_word(name, cands, v->nopts);
    if (s != NULL) {
        fail(e, "unknown option '--%s' (did you mean '--%s'?)", name, s);
        return;
    }
    char list[128] = "";
    for (int i = 0; i < v->nopts; i++) {
        size_t n = strlen(list);
        snprintf(list + n, sizeof(list) - n, "%s--%s", i ? ", " : "", v->opts[i].name);
    }
    fail(e, "unknown option '--%s' (options: %s)", name, list);
}

/* Handles "--name", "--name=VALUE" or "--name VALUE" (taking the next word). */
static int parse_option(const struct cl_verbspec *v, const struct token *t, struct lexer *lx,
                        struct cl_cmd *out, struct perr *e)
{
    char name[CL_TOKEN_MAX];
    snprintf(name, sizeof(name), "%s", t->text + 2);
    char *eq = strchr(name, '=');
    if (eq != NULL)
        *eq = '\0';
    const struct cl_optspec *o = find_opt(v, name);
    if (o == NULL) {
        unknown_option(v, name, e);
        return -1;
    }
    if (cl_get_opt(out, o->name) != NULL) {
        fail(e, "option --%s is given twice", o->name);
        return -1;
    }
    if (out->nopts >= CL_MAX_OPTS) {
        fail(e, "too many options (at most %d)", CL_MAX_OPTS);
        return -1;
    }
    struct cl_opt *opt = &out->opts[out->nopts];
    memset(opt, 0, sizeof(*opt));
    snprintf(opt->name, sizeof(opt->name), "%s", o->name);
    if (o->arg == NULL) {
        if (eq != NULL) {
            fail(e, "option --%s takes no value", o->name);
            return -1;
        }
        out->nopts++;
        return 0;
    }
    if (eq != NULL) {
        snprintf(opt->value, sizeof(opt->value), "%s", t->text + 2 + (size_t)(eq - name) + 1);
    } else {
        struct token val;
        int r = lex_next(lx, &val, e);
        if (r < 0)
            return -1;
        if (r == 0 || (!val.quoted && strncmp(val.text, "--", 2) == 0)) {
            fail(e, "option --%s needs a value (%s)", o->name, o->arg);
            return -1;
        }
        memcpy(opt->value, val.text, sizeof(opt->value));
    }
    char why[CL_TOKEN_MAX + 160];
    if (cl_check_value(o->kind, o->min, o->max, opt->value, &opt->num, why, sizeof(why)) < 0) {
        fail(e, "--%s: %s", o->name, why);
        return -1;
    }
    out->nopts++;
    return 0;
}

static bool sc_name_ok(const char *p, size_t n)
{
    if (n == 0 || n >= CL_SC_MAX)
        return false;
    for (size_t i = 0; i < n; i++)
        if (!isalnum((unsigned char)p[i]) && p[i] != '_' && p[i] != '-')
            return false;
    return true;
}

/* Notes the spacecraft a command addresses; every prefix of one command must name the same. */
static int note_sc(struct cl_cmd *out, const char *name, size_t n, struct perr *e)
{
    char sc[CL_SC_MAX];
    snprintf(sc, sizeof(sc), "%.*s", (int)n, name);
    if (out->sc[0] != '\0' && strcmp(out->sc, sc) != 0) {
        fail(e, "one command addresses one spacecraft: '%s' and '%s' given", out->sc, sc);
        return -1;
    }
    memcpy(out->sc, sc, sizeof(sc));
    return 0;
}

static int parse_arg(const struct cl_verbspec *v, const struct token *t0, struct cl_cmd *out,
                     struct perr *e)
{
    /* A pool name or pattern may carry its spacecraft: SC:FDM.ALT (docs/fleet.md). */
    struct token tk = *t0;
    const struct token *t = &tk;
    int ai = out->nargs < v->nargs ? out->nargs : v->nargs - 1;
    if (ai >= 0 && (v->args[ai].kind == CL_K_NAME || v->args[ai].kind == CL_K_PATTERN ||
                    (v->verb == CL_TC && out->nargs == 0))) {
        const char *colon = strchr(tk.text, ':');
        if (colon != NULL && sc_name_ok(tk.text, (size_t)(colon - tk.text))) {
            if (note_sc(out, tk.text, (size_t)(colon - tk.text), e) < 0)
                return -1;
            memmove(tk.text, colon + 1, strlen(colon + 1) + 1);
        }
    }
    int i = out->nargs;
    const struct cl_argspec *a = NULL;
    if (i < v->nargs)
        a = &v->args[i];
    else if (v->nargs > 0 && (v->args[v->nargs - 1].flags & CL_REPEAT))
        a = &v->args[v->nargs - 1];
    if (a == NULL) {
        fail(e, "unexpected argument '%s' (usage: %s)", t->text, v->synopsis);
        return -1;
    }
    if (i >= CL_MAX_ARGS) {
        fail(e, "too many arguments (at most %d)", CL_MAX_ARGS);
        return -1;
    }
    memcpy(out->args[i], t->text, sizeof(out->args[i]));
    char why[CL_TOKEN_MAX + 160];
    if (cl_check_value(a->kind, a->min, a->max, out->args[i], &out->num[i], why, sizeof(why)) < 0) {
        /* Name the argument only where the word alone does not say which one it was. */
        if (v->nargs > 1)
            fail(e, "%s: %s", a->name, why);
        else
            fail(e, "%s", why);
        return -1;
    }
    out->nargs++;
    return 0;
}

static int check_complete(const struct cl_verbspec *v, const struct cl_cmd *out, struct perr *e)
{
    if (v->alt_opt != NULL) {
        bool alt = cl_get_opt(out, v->alt_opt) != NULL;
        if (alt && out->nargs > 0) {
            fail(e, "give %s or --%s, not both", v->args[0].name, v->alt_opt);
            return -1;
        }
        if (alt)
            return 0;
        if (out->nargs == 0) {
            fail(e, "missing %s or --%s (usage: %s)", v->args[0].name, v->alt_opt, v->synopsis);
            return -1;
        }
    }
    for (int i = out->nargs; i < v->nargs; i++) {
        if (v->args[i].flags & CL_OPTIONAL)
            continue;
        fail(e, "missing %s (usage: %s)", v->args[i].name, v->synopsis);
        return -1;
    }
    return 0;
}

/* The first word as typed, for prefixing errors found before the line could be split. */
static void first_word(const char *line, size_t end, char *buf, size_t len)
{
    size_t i = 0, n = 0;
    while (i < end && is_space(line[i]))
        i++;
    while (i < end && n + 1 < len && line[i] > ' ' && line[i] != 0x7f && line[i] != '"' &&
           line[i] != '#')
        buf[n++] = line[i++];
    buf[n] = '\0';
    const struct cl_verbspec *v = cl_lookup(buf);
    if (v != NULL)
        snprintf(buf, len, "%s", v->word);
}

int cl_parse(const char *line, struct cl_cmd *out, char *err, size_t errlen)
{
    struct perr e = {err, errlen, ""};
    if (errlen > 0)
        err[0] = '\0';
    memset(out, 0, sizeof(*out));

    size_t end = strnlen(line, CL_LINE_MAX + 3);
    if (end > 0 && line[end - 1] == '\n') {
        end--;
        if (end > 0 && line[end - 1] == '\r')
            end--;
    }
    first_word(line, end < 64 ? end : 64, e.verb, sizeof(e.verb));
    if (end > CL_LINE_MAX) {
        fail(&e, "line is longer than %d bytes", CL_LINE_MAX);
        return -1;
    }
    for (size_t i = 0; i < end; i++) {
        unsigned char c = (unsigned char)line[i];
        if ((c < 0x20 && c != '\t') || c == 0x7f) {
            fail(&e, "control character 0x%02x at column %zu", c, i + 1);
            return -1;
        }
    }

    struct lexer lx = {line, 0, end};
    struct token t;
    int r = lex_next(&lx, &t, &e);
    if (r <= 0)
        return r == 0 ? 1 : -1;
    /* "SC: command ..." addresses spacecraft SC of a fleet. */
    size_t tl = strlen(t.text);
    if (!t.quoted && tl > 1 && t.text[tl - 1] == ':' && sc_name_ok(t.text, tl - 1)) {
        note_sc(out, t.text, tl - 1, &e);
        r = lex_next(&lx, &t, &e);
        if (r <= 0) {
            if (r == 0)
                fail(&e, "'%s' names a spacecraft: a command must follow", out->sc);
            return -1;
        }
    }
    const struct cl_verbspec *v = cl_lookup(t.text);
    if (v == NULL) {
        snprintf(e.verb, sizeof(e.verb), "%.32s", t.text);
        const char *s = cl_suggest_verb(t.text);
        if (s != NULL)
            fail(&e, "unknown command (did you mean '%s'?)", s);
        else
            fail(&e, "unknown command (try 'help')");
        return -1;
    }
    snprintf(e.verb, sizeof(e.verb), "%s", v->word);
    out->verb = v->verb;

    while ((r = lex_next(&lx, &t, &e)) > 0) {
        bool option = !t.quoted && strncmp(t.text, "--", 2) == 0;
        if (option ? parse_option(v, &t, &lx, out, &e) < 0 : parse_arg(v, &t, out, &e) < 0)
            return -1;
    }
    if (r < 0)
        return -1;
    return check_complete(v, out, &e);
}

const struct cl_opt *cl_get_opt(const struct cl_cmd *c, const char *name)
{
    for (int i = 0; i < c->nopts; i++) {
        if (strcmp(c->opts[i].name, name) == 0)
            return &c->opts[i];
    }
    return NULL;
}

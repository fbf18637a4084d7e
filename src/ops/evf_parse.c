/* Loading an event file: reads the file and its includes line by line, parses time tags, waits,
 * expectations and commands, and checks all of them against the grammar and the pool, so that a
 * malformed file is refused (naming file, line and reason) before any line runs. */
#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "ctl/cl.h"
#include "kernel/model.h"
#include "kernel/sim.h"
#include "kernel/simtime.h"
#include "ops/evf.h"
#include "util/fconf.h"

int evf_parse_duration(const char *text, int64_t *ns)
{
    double part[3];
    int n = 0;
    const char *p = text;
    if (*p == '\0')
        return -1;
    for (;;) {
        char *end;
        if (!isdigit((unsigned char)*p) && *p != '.')
            return -1;
        part[n++] = strtod(p, &end);
        p = end;
        if (*p == 's' && p[1] == '\0' && n == 1)
            p++;
        if (*p == '\0')
            break;
        if (*p != ':' || n == 3)
            return -1;
        p++;
    }
    double s = n == 1   ? part[0]
               : n == 2 ? part[0] * 60 + part[1]
                        : part[0] * 3600 + part[1] * 60 + part[2];
    /* Minutes and seconds fields below 60 in the clock form, as a reader expects. */
    if (n >= 2 && (part[n - 1] >= 60 || (n == 3 && part[1] >= 60)))
        return -1;
    if (!isfinite(s) || s < 0 || s > 1e9)
        return -1;
    *ns = (int64_t)llround(s * 1e9);
    return 0;
}

struct loader {
    struct evf_prog *p;
    const char *root; /* the file directory (util/fconf.h) */
    const struct pool *pool;
    const struct simtime_epoch *epoch;
    char *err;
    size_t errlen;
    const char *stack[EVF_MAX_DEPTH];
    int depth;
};

/* Returns 0, -1 past EVF_MAX_LINES, -2 out of memory. */
static int add_line(struct loader *ld, struct evf_line *l)
{
    struct evf_prog *p = ld->p;
    if (p->n >= EVF_MAX_LINES)
        return -1;
    if (p->n == p->cap) {
        int cap = p->cap > 0 ? p->cap * 2 : 64;
        struct evf_line *nl = realloc(p->line, sizeof(*nl) * (size_t)cap);
        if (nl == NULL)
            return -2;
        p->line = nl;
        p->cap = cap;
    }
    p->line[p->n++] = *l;
    return 0;
}

/* Splits "COND timeout D" at the last ' KEYWORD ': returns the duration text or NULL. */
static char *split_keyword(char *body, const char *kw)
{
    size_t kl = strlen(kw);
    char *found = NULL;
    for (char *q = body; (q = strstr(q, kw)) != NULL; q += kl)
        if (q > body && isspace((unsigned char)q[-1]) && isspace((unsigned char)q[kl]))
            found = q;
    if (found == NULL)
        return NULL;
    char *end = found - 1;
    while (end > body && isspace((unsigned char)*end))
        *end-- = '\0';
    char *d = found + kl;
    while (isspace((unsigned char)*d))
        d++;
    return d;
}

/* Cuts TEXT at a '#' that starts a word (a comment, as in the control language). */
static void strip_comment(char *text)
{
    for (char *q = text; *q != '\0'; q++) {
        if (*q == '#' && (q == text || isspace((unsigned char)q[-1]))) {
            *q = '\0';
            while (q > text && isspace((unsigned char)q[-1]))
                *--q = '\0';
            return;
        }
    }
}

static const char *const refused[] = {"init", "shutdown", "watch", "unwatch", "event"};

static int load_file(struct loader *ld, const char *path, const char *from, int from_line);

static int parse_line(struct loader *ld, int file, int lineno, char *s, char *why, size_t whylen)
{
    struct evf_line l = {.file = file, .lineno = lineno, .timeout_ns = -1};
    char shown[CL_LINE_MAX];
    /* The time tag. */
    if (*s == '+' || (*s == 'T' && s[1] == '+') || *s == '@') {
        char *tag = s;
        while (*s != '\0' && !isspace((unsigned char)*s))
            s++;
        if (*s != '\0')
            *s++ = '\0';
        while (isspace((unsigned char)*s))
            s++;
        if (*tag == '@') {
            char e[200];
            l.tag = EVF_ABS;
            if (simtime_from_utc(ld->epoch, tag + 1, &l.tag_ns, e, sizeof(e)) != 0) {
                snprintf(why, whylen, "time tag '%.40s': %s", tag, e);
                return -1;
            }
        } else {
            l.tag = *tag == '+' ? EVF_AFTER_PREV : EVF_FROM_START;
            if (evf_parse_duration(tag + (*tag == '+' ? 1 : 2), &l.tag_ns) != 0) {
                snprintf(why, whylen,
                         "time tag '%.40s': expected +DURATION, T+DURATION or @UTC, with DURATION "
                         "in seconds or [HH:]MM:SS[.sss]",
                         tag);
                return -1;
            }
        }
        if (*s == '\0') {
            snprintf(why, whylen, "time tag '%.40s' without a command", tag);
            return -1;
        }
    }
    char word[32] = "";
    size_t wl = 0;
    while (s[wl] != '\0' && !isspace((unsigned char)s[wl]) && wl + 1 < sizeof(word)) {
        word[wl] = s[wl];
        wl++;
    }
    word[wl] = '\0';
    char *rest = s + wl;
    while (isspace((unsigned char)*rest))
        rest++;
    if (strcasecmp(word, "include") == 0 || strcasecmp(word, "wait") == 0 ||
        strcasecmp(word, "expect") == 0)
        strip_comment(rest); /* commands keep theirs: cl_parse knows quoting */
    if (strcasecmp(word, "include") == 0) {
        if (l.tag != EVF_NEXT) {
            snprintf(why, whylen, "include takes no time tag");
            return -1;
        }
        if (*rest == '\0') {
            snprintf(why, whylen, "include: expected a file name");
            return -1;
        }
        /* Relative to the including file's folder. */
        char inc[512];
        const char *base = ld->p->files[file];
        const char *slash = strrchr(base, '/');
        if (rest[0] == '/' || slash == NULL)
            snprintf(inc, sizeof(inc), "%s", rest);
        else
            snprintf(inc, sizeof(inc), "%.*s/%s", (int)(slash - base), base, rest);
        return load_file(ld, inc, ld->p->files[file], lineno) == 0 ? 0 : -2;
    }
    if (strcasecmp(word, "wait") == 0 || strcasecmp(word, "expect") == 0) {
        bool is_wait = strcasecmp(word, "wait") == 0;
        l.kind = is_wait ? EVF_WAIT : EVF_EXPECT;
        if (is_wait) {
            if (strncasecmp(rest, "until", 5) != 0 || !isspace((unsigned char)rest[5])) {
                snprintf(why, whylen, "expected 'wait until CONDITION [timeout DURATION]'");
                return -1;
            }
            rest += 6;
        }
        const char *kw = is_wait ? "timeout" : "within";
        /* Reports show the line as written, timeout or window included. */
        snprintf(shown, sizeof(shown), "%s", rest);
        char *d = split_keyword(rest, kw);
        if (d != NULL && evf_parse_duration(d, &l.timeout_ns) != 0) {
            snprintf(why, whylen, "%s: expected seconds or [HH:]MM:SS[.sss], got '%s'", kw, d);
            return -1;
        }
        char cwhy[200];
        bool prefixed = false;
        if (evf_cond_parse(rest, ld->pool, NULL, &l.cond, &prefixed, cwhy, sizeof(cwhy)) != 0) {
            snprintf(why, whylen, "%s: %s", is_wait ? "wait until" : "expect", cwhy);
            return -1;
        }
        /* NAME:ENTRY is looked up in the fleet once the simulator lock is held. */
        if (prefixed && (l.cond_text = strdup(rest)) == NULL) {
            snprintf(why, whylen, "out of memory");
            return -1;
        }
    } else {
        l.kind = EVF_CMD;
        struct cl_cmd *cmd = malloc(sizeof(*cmd));
        char cerr[400];
        if (cmd == NULL) {
            snprintf(why, whylen, "out of memory");
            return -1;
        }
        int rc = cl_parse(s, cmd, cerr, sizeof(cerr));
        if (rc < 0)
            snprintf(why, whylen, "%s", cerr);
        for (size_t k = 0; rc == 0 && k < sizeof(refused) / sizeof(refused[0]); k++)
            if (strcmp(cl_verb_word(cmd->verb), refused[k]) == 0) {
                snprintf(why, whylen, "'%s' cannot run from an event file%s", refused[k],
                         k == 4 ? " (use include)" : "");
                rc = -1;
            }
        free(cmd);
        if (rc != 0)
            return -1;
        rest = s;
    }
    l.text = strdup(l.kind == EVF_CMD ? s : shown);
    if (l.kind != EVF_CMD) {
        /* Room for the longest report: its values, a prefix or an abort reason. */
        l.msg_cap = evf_cond_values_max(&l.cond, ld->pool) + 300;
        l.msg = malloc(l.msg_cap);
    }
    int added = l.text == NULL || (l.kind != EVF_CMD && l.msg == NULL) ? -2 : add_line(ld, &l);
    if (added != 0) {
        free(l.text);
        free(l.msg);
        free(l.cond_text);
        if (added == -1)
            snprintf(why, whylen, "more than %d lines (with includes): split the procedure",
                     EVF_MAX_LINES);
        else
            snprintf(why, whylen, "out of memory at line %d of the whole file", ld->p->n + 1);
        return -1;
    }
    return 0;
}

static int load_file(struct loader *ld, const char *path, const char *from, int from_line)
{
    struct evf_prog *p = ld->p;
    if (ld->depth >= EVF_MAX_DEPTH || p->nfiles >= EVF_MAX_FILES) {
        snprintf(ld->err, ld->errlen, "%s:%d: include: more than %d files or %d levels", from,
                 from_line, EVF_MAX_FILES, EVF_MAX_DEPTH);
        return -1;
    }
    char real[PATH_MAX], why_real[300];
    if (fconf_path(ld->root, path, false, real, sizeof(real), why_real, sizeof(why_real)) != 0)
        snprintf(real, sizeof(real), "%s", path);
    for (int i = 0; i < ld->depth; i++)
        if (strcmp(ld->stack[i], real) == 0) {
            snprintf(ld->err, ld->errlen, "%s:%d: include: '%s' includes itself", from, from_line,
                     path);
            return -1;
        }
    /* Read whole through the confinement rules (a FIFO is refused, never waited on), then
     * parsed from memory. The reason names the file, never what it holds. */
    char *text, why_open[600];
    size_t tlen;
    FILE *f = NULL;
    if (fconf_read(ld->root, path, EVF_MAX_BYTES, &text, &tlen, NULL, 0, why_open,
                   sizeof(why_open)) != 0 ||
        (f = fmemopen(text, tlen > 0 ? tlen : 1, "r")) == NULL) {
        if (f == NULL && text != NULL)
            free(text);
        if (from != NULL)
            snprintf(ld->err, ld->errlen, "%s:%d: include: %s", from, from_line, why_open);
        else
            snprintf(ld->err, ld->errlen, "event file %s", why_open);
        return -1;
    }
    int file = p->nfiles++;
    snprintf(p->files[file], sizeof(p->files[file]), "%s", path);
    char *key = strdup(real);
    ld->stack[ld->depth++] = key;
    char buf[CL_LINE_MAX + 2];
    int lineno = 0, rc = 0;
    while (rc == 0 && fgets(buf, sizeof(buf), f) != NULL) {
        lineno++;
        size_t n = strlen(buf);
        if (n > 0 && buf[n - 1] != '\n' && !feof(f)) {
            snprintf(ld->err, ld->errlen, "%s:%d: line longer than %d bytes", path, lineno,
                     CL_LINE_MAX);
            rc = -1;
            break;
        }
        while (n > 0 &&
               (buf[n - 1] == '\n' || buf[n - 1] == '\r' || isspace((unsigned char)buf[n - 1])))
            buf[--n] = '\0';
        char *s = buf;
        while (isspace((unsigned char)*s))
            s++;
        if (*s == '\0' || *s == '#')
            continue;
        char why[500];
        int lr = parse_line(ld, file, lineno, s, why, sizeof(why));
        if (lr == -1)
            snprintf(ld->err, ld->errlen, "%s:%d: %s", path, lineno, why);
        rc = lr;
    }
    fclose(f);
    free(text);
    free(key);
    ld->depth--;
    return rc == 0 ? 0 : -1;
}

struct evf_prog *evf_load(const char *root, const char *path, const struct pool *pool,
                          const struct simtime_epoch *epoch, char *err, size_t errlen)
{
    struct evf_prog *p = calloc(1, sizeof(*p));
    if (p == NULL) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    struct loader ld = {
        .p = p, .root = root, .pool = pool, .epoch = epoch, .err = err, .errlen = errlen};
    if (load_file(&ld, path, NULL, 0) != 0) {
        evf_free(p);
        return NULL;
    }
    return p;
}

int evf_check_prog(const struct evf_prog *p, const struct sim_core *core, char *err, size_t errlen)
{
    for (int i = 0; i < p->n; i++) {
        const struct evf_line *l = &p->line[i];
        if (l->kind != EVF_CMD)
            continue;
        struct cl_cmd *cmd = malloc(sizeof(*cmd));
        char why[600];
        int rc = cmd == NULL ? -1 : cl_parse(l->text, cmd, why, sizeof(why));
        if (cmd == NULL)
            snprintf(why, sizeof(why), "out of memory");
        else if (rc == 0)
            rc = evf_check_command(core, cmd, why, sizeof(why));
        free(cmd);
        if (rc != 0) {
            snprintf(err, errlen, "%s:%d: %s", p->files[l->file], l->lineno, why);
            return -1;
        }
    }
    return 0;
}

int evf_bind_fleet(struct evf_prog *p, const struct sim *s, char *err, size_t errlen)
{
    for (int i = 0; i < p->n; i++) {
        struct evf_line *l = &p->line[i];
        if (l->cond_text == NULL)
            continue;
        char why[300];
        if (evf_cond_parse(l->cond_text, &s->core->pool, s, &l->cond, NULL, why, sizeof(why)) !=
            0) {
            snprintf(err, errlen, "%s:%d: %s: %s", p->files[l->file], l->lineno,
                     l->kind == EVF_WAIT ? "wait until" : "expect", why);
            return -1;
        }
    }
    return 0;
}

struct evf_prog *evf_load_for(const char *root, const char *path, const struct sim *s, char *err,
                              size_t errlen)
{
    const struct sim_core *core = s->core;
    struct evf_prog *p = evf_load(root, path, &core->pool, &core->epoch, err, errlen);
    if (p != NULL &&
        (evf_check_prog(p, core, err, errlen) != 0 || evf_bind_fleet(p, s, err, errlen) != 0)) {
        evf_free(p);
        return NULL;
    }
    return p;
}

void evf_free(struct evf_prog *p)
{
    if (p == NULL)
        return;
    for (int i = 0; i < p->n; i++) {
        free(p->line[i].text);
        free(p->line[i].msg);
        free(p->line[i].cond_text);
    }
    free(p->line);
    free(p);
}

void evf_where(const struct evf_prog *p, const struct evf_line *l, char *buf, size_t len)
{
    snprintf(buf, len, "%s:%d", p->files[l->file], l->lineno);
}

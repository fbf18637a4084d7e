/* Help for the control language: "did you mean" suggestions for mistyped command and option words,
 * and the help text of one command, built from the grammar table so it cannot disagree with what
 * the parser accepts. */
#include "ctl/cl.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#define WORD_MAX 32 /* longer words get no suggestion: nothing in the grammar is that long */

/* Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
 * neighbours, the usual typing mistakes. Case is ignored. */
static int distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    int d[WORD_MAX + 1][WORD_MAX + 1];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= la; i++) {
        for (size_t j = 1; j <= lb; j++) {
            int cost = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
            int best = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < best)
                best = d[i][j - 1] + 1;
            if (d[i - 1][j - 1] + cost < best)
                best = d[i - 1][j - 1] + cost;
            if (i > 1 && j > 1 &&
                tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j - 2]) &&
                tolower((unsigned char)a[i - 2]) == tolower((unsigned char)b[j - 1]) &&
                d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    }
    return d[la][lb];
}

const char *cl_closest_word(const char *word, const char *const *cands, int n)
{
    size_t len = strlen(word);
    if (len == 0 || len > WORD_MAX)
        return NULL;
    /* A unique prefix of two or more letters ("sta" for status) is taken first. */
    const char *prefix = NULL;
    int nprefix = 0;
    for (int i = 0; i < n; i++) {
        if (len >= 2 && strlen(cands[i]) > len && strncasecmp(word, cands[i], len) == 0) {
            prefix = cands[i];
            nprefix++;
        }
    }
    if (nprefix == 1)
        return prefix;
    /* Short words allow one mistake, longer ones two: "pasue" -> pause, but "go" is nothing. */
    int limit = len <= 4 ? 1 : 2;
    const char *best = NULL;
    int bestd = limit + 1;
    for (int i = 0; i < n; i++) {
        if (strlen(cands[i]) > WORD_MAX)
            continue;
        int dd = distance(word, cands[i]);
        if (dd < bestd) {
            bestd = dd;
            best = cands[i];
        }
    }
    return best;
}

const char *cl_suggest_verb(const char *word)
{
    int n;
    const struct cl_verbspec *g = cl_grammar(&n);
    const char *cands[CL_NVERBS + 64];
    if (n > (int)(sizeof(cands) / sizeof(cands[0])))
        n = (int)(sizeof(cands) / sizeof(cands[0]));
    for (int i = 0; i < n; i++)
        cands[i] = g[i].word;
    return cl_closest_word(word, cands, n);
}

static const char *kind_text(enum cl_kind k)
{
    switch (k) {
    case CL_K_WORD:
        return "a word";
    case CL_K_NAME:
        return "a data-pool name";
    case CL_K_PATTERN:
        return "a pattern of pool names";
    case CL_K_NUMBER:
        return "a number";
    case CL_K_COUNT:
        return "a whole number";
    case CL_K_SPEED:
        return "a factor or 'max'";
    case CL_K_SEVERITY:
        return "debug, info, warning or error";
    case CL_K_VERB:
        return "a command word";
    case CL_K_FILE:
        return "a name or file path";
    }
    return "?";
}

int cl_help_text(const struct cl_verbspec *v, char *buf, size_t len)
{
    size_t used = 0;
    int n = snprintf(buf, len, "usage: %s\n%s%s\n%s", v->synopsis, v->summary,
                     v->instructor ? " (instructor command)" : "", v->help);
    if (n < 0)
        return n;
    used = (size_t)n;
    for (int i = 0; i < v->nopts; i++) {
        const struct cl_optspec *o = &v->opts[i];
        char range[64] = "";
        if (o->min < o->max)
            snprintf(range, sizeof(range), " from %g to %g", o->min, o->max);
        int k;
        if (o->arg != NULL)
            k = snprintf(used < len ? buf + used : NULL, used < len ? len - used : 0,
                         "\n--%s %s: %s%s", o->name, o->arg, kind_text(o->kind), range);
        else
            k = snprintf(used < len ? buf + used : NULL, used < len ? len - used : 0,
                         "\n--%s: a flag", o->name);
        if (k < 0)
            return k;
        used += (size_t)k;
    }
    return (int)used;
}

int cl_help_index_line(const struct cl_verbspec *v, char *buf, size_t len)
{
    return snprintf(buf, len, "%-32s %s", v->synopsis, v->summary);
}

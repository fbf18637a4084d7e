/* Checking one word against its argument kind (pool name, pattern, number, speed, severity ...)
 * for the parser: the rules of docs/control-language.md, "Argument kinds", and the wording of the
 * messages that say what was wrong. */
#include "ctl/cl.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "kernel/evlog.h"
#include "kernel/pool.h"

static void lower(char *s)
{
    for (; *s; s++)
        *s = (char)tolower((unsigned char)*s);
}

/* A finite decimal number: [+-] digits [. digits] [e [+-] digits]; no hex, no inf, no nan. */
static bool decimal_syntax(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (isdigit((unsigned char)s[i]))
        i++, digits++;
    if (s[i] == '.') {
        i++;
        while (isdigit((unsigned char)s[i]))
            i++, digits++;
    }
    if (digits == 0)
        return false;
    if (s[i] == 'e' || s[i] == 'E') {
        i++;
        if (s[i] == '+' || s[i] == '-')
            i++;
        if (!isdigit((unsigned char)s[i]))
            return false;
        while (isdigit((unsigned char)s[i]))
            i++;
    }
    return s[i] == '\0';
}

static bool pattern_ok(const char *s)
{
    if (*s == '\0')
        return false;
    for (; *s; s++) {
        char c = *s;
        if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || strchr("_.*?[]!-", c)))
            return false;
    }
    return true;
}

static bool has_lower(const char *s)
{
    for (; *s; s++) {
        if (islower((unsigned char)*s))
            return true;
    }
    return false;
}

int cl_check_value(enum cl_kind kind, double min, double max, char *text, double *num, char *why,
                   size_t whylen)
{
    *num = 0;
    switch (kind) {
    case CL_K_WORD:
        return 0;
    case CL_K_FILE:
        if (text[0] == '\0') {
            snprintf(why, whylen, "expected a name or file path, got an empty string");
            return -1;
        }
        return 0;
    case CL_K_NAME:
        if (pool_name_ok(text))
            return 0;
        if (strlen(text) >= POOL_NAME_MAX) {
            /* Long words are cut in the message so that it stays readable. */
            snprintf(why, whylen, "'%.60s%s' is not a pool name (at most %d characters)", text,
                     strlen(text) > 60 ? "..." : "", POOL_NAME_MAX - 1);
            return -1;
        }
        {
            char up[CL_TOKEN_MAX];
            snprintf(up, sizeof(up), "%s", text);
            for (char *p = up; *p; p++)
                *p = (char)toupper((unsigned char)*p);
            if (has_lower(text) && pool_name_ok(up))
                snprintf(why, whylen,
                         "'%s' is not a pool name (upper-case words joined by dots), did you "
                         "mean '%s'?",
                         text, up);
            else
                snprintf(why, whylen, "'%s' is not a pool name (upper-case words joined by dots)",
                         text);
        }
        return -1;
    case CL_K_PATTERN:
        if (pattern_ok(text))
            return 0;
        snprintf(why, whylen,
                 "'%s' is not a pattern of pool names (upper-case A-Z 0-9 _ . and the "
                 "wildcards * ? [...])",
                 text);
        return -1;
    case CL_K_NUMBER:
    case CL_K_SPEED: {
        bool is_max = kind == CL_K_SPEED && strcasecmp(text, "max") == 0;
        if (is_max) {
            lower(text);
            return 0;
        }
        bool ranged = min < max;
        double v = 0;
        bool ok = decimal_syntax(text);
        if (ok) {
            errno = 0;
            v = strtod(text, NULL);
            ok = isfinite(v) && (!ranged || (v >= min && v <= max));
        }
        if (ok) {
            *num = v;
            return 0;
        }
        if (kind == CL_K_SPEED)
            snprintf(why, whylen, "expected a number from %g to %g or 'max', got '%s'", min, max,
                     text);
        else if (ranged)
            snprintf(why, whylen, "expected a number from %g to %g, got '%s'", min, max, text);
        else
            snprintf(why, whylen, "expected a finite decimal number, got '%s'", text);
        return -1;
    }
    case CL_K_COUNT: {
        long long lo = 1, hi = INT32_MAX;
        if (min < max) {
            lo = (long long)min;
            hi = (long long)max;
        }
        bool ok = text[0] != '\0';
        for (const char *p = text; *p && ok; p++)
            ok = isdigit((unsigned char)*p);
        long long v = 0;
        if (ok) {
            errno = 0;
            v = strtoll(text, NULL, 10);
            ok = errno == 0 && v >= lo && v <= hi;
        }
        if (ok) {
            *num = (double)v;
            return 0;
        }
        snprintf(why, whylen, "expected a whole number from %lld to %lld, got '%s'", lo, hi, text);
        return -1;
    }
    case CL_K_SEVERITY: {
        enum ev_severity s;
        char low[16];
        snprintf(low, sizeof(low), "%s", text);
        lower(low);
        if (strlen(text) < sizeof(low) && ev_severity_parse(low, &s) == 0) {
            strcpy(text, low);
            *num = (double)s;
            return 0;
        }
        snprintf(why, whylen, "expected debug, info, warning or error, got '%s'", text);
        return -1;
    }
    case CL_K_VERB: {
        const struct cl_verbspec *v = cl_lookup(text);
        if (v != NULL) {
            strcpy(text, v->word);
            return 0;
        }
        const char *s = cl_suggest_verb(text);
        if (s != NULL)
            snprintf(why, whylen, "'%s' is not a command (did you mean '%s'?)", text, s);
        else
            snprintf(why, whylen, "'%s' is not a command (try 'help')", text);
        return -1;
    }
    }
    snprintf(why, whylen, "internal error: unknown argument kind %d", (int)kind);
    return -1;
}

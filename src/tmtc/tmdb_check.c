/* Semantic checks of the telemetry database: what a schema cannot say. Every failure names the
 * file, the line (yamlpos) and the field of the offending parameter. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "config/yamlpos.h"
#include "tmtc/tmdb_check.h"
#include "config/yamlload.h"

#define FRAME_BITS (TM_FRAME_WORDS * 8)

static int check_name(const struct tmdb *db, int i, char *err, size_t errlen)
{
    const struct tm_param *p = &db->p[i];
    char kp[64];
    snprintf(kp, sizeof(kp), "parameters[%d].name", i);
    for (const char *c = p->name; *c != '\0'; c++)
        if (!((*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_'))
            return yl_fail(err, errlen, db->path, kp,
                           "'%s': a telemetry name is A-Z, 0-9 and _ only", p->name);
    for (int j = 0; j < i; j++) {
        if (strcmp(db->p[j].name, p->name) == 0) {
            char kj[64];
            snprintf(kj, sizeof(kj), "parameters[%d]", j);
            return yl_fail(err, errlen, db->path, kp, "duplicate name '%s' (first at line %d)",
                           p->name, yamlpos_line(db->path, kj));
        }
    }
    snprintf(kp, sizeof(kp), "parameters[%d].source", i);
    if (!pool_name_ok(p->source))
        return yl_fail(err, errlen, db->path, kp,
                       "'%s' is not a data-pool name (upper-case words joined by dots)", p->source);
    return 0;
}

static int check_position(const struct tmdb *db, int i, char *err, size_t errlen)
{
    const struct tm_param *p = &db->p[i];
    char kp[64];
    snprintf(kp, sizeof(kp), "parameters[%d].word", i);
    if (p->word < TM_HEADER_WORDS)
        return yl_fail(err, errlen, db->path, kp,
                       "word %d is a header word (0-2 sync, 3 minor frame ID, 4-5 frame "
                       "counter); parameters start at word %d",
                       p->word, TM_HEADER_WORDS);
    int end = p->word * 8 + p->bit + p->bits;
    if (end > FRAME_BITS)
        return yl_fail(err, errlen, db->path, kp,
                       "%d bits from word %d bit %d run past the end of the %d-word frame", p->bits,
                       p->word, p->bit, TM_FRAME_WORDS);
    if (p->type == TM_RAW_FLOAT32 && (p->bits != 32 || p->bit != 0)) {
        snprintf(kp, sizeof(kp), "parameters[%d].bits", i);
        return yl_fail(err, errlen, db->path, kp,
                       "a float32 parameter occupies 4 whole words: bit 0, bits 32");
    }
    return 0;
}

/* Overlaps are checked frame by frame with one bit-owner map, so a prime parameter collides with
 * a subcommutated one only where both are present. */
static int check_overlaps(const struct tmdb *db, char *err, size_t errlen)
{
    int16_t owner[FRAME_BITS];
    for (int k = 0; k < TM_MINOR_FRAMES; k++) {
        for (int b = 0; b < FRAME_BITS; b++)
            owner[b] = -1;
        for (int i = 0; i < db->nparams; i++) {
            const struct tm_param *p = &db->p[i];
            if (!tm_param_in_frame(p, k))
                continue;
            int first = p->word * 8 + p->bit;
            for (int b = first; b < first + p->bits; b++) {
                if (owner[b] >= 0) {
                    char kp[64], kj[64];
                    snprintf(kp, sizeof(kp), "parameters[%d].word", i);
                    snprintf(kj, sizeof(kj), "parameters[%d]", owner[b]);
                    return yl_fail(err, errlen, db->path, kp,
                                   "'%s' overlaps '%s' (line %d) in minor frame %d at word %d "
                                   "bit %d",
                                   p->name, db->p[owner[b]].name, yamlpos_line(db->path, kj), k,
                                   b / 8, b % 8);
                }
                owner[b] = (int16_t)i;
            }
        }
    }
    return 0;
}

static double poly_slope(const struct tm_calib *c, double x)
{
    double d = 0.0;
    for (int i = c->n - 1; i >= 1; i--)
        d = d * x + (double)i * c->poly[i];
    return d;
}

/* A polynomial must be strictly monotonic over the raw range, or the inverse the formatter uses
 * would be ambiguous. Sampling the derivative at 1025 points finds any turning point wider than a
 * 1/1024 of the range; narrower ones would make the calibration useless anyway. */
static bool poly_monotonic(const struct tm_calib *c, double lo, double hi)
{
    int sign = 0;
    for (int s = 0; s <= 1024; s++) {
        double d = poly_slope(c, lo + (hi - lo) * s / 1024.0);
        int sg = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
        if (sg == 0 || (sign != 0 && sg != sign))
            return false;
        sign = sg;
    }
    return true;
}

static int check_calib(const struct tmdb *db, int i, char *err, size_t errlen)
{
    const struct tm_param *p = &db->p[i];
    const struct tm_calib *c = &p->cal;
    char kp[80];
    switch (c->kind) {
    case TM_CAL_POLY:
        snprintf(kp, sizeof(kp), "parameters[%d].calibration.poly", i);
        for (int k = 0; k < c->n; k++)
            if (!isfinite(c->poly[k]))
                return yl_fail(err, errlen, db->path, kp, "coefficient %d is not finite", k);
        if (p->type == TM_RAW_FLOAT32 && (c->n != 2 || c->poly[1] == 0.0))
            return yl_fail(err, errlen, db->path, kp,
                           "a float32 parameter takes a first-degree polynomial [c0, c1] with "
                           "c1 != 0");
        if (c->n < 2 || !poly_monotonic(c, (double)p->raw_min, (double)p->raw_max))
            return yl_fail(err, errlen, db->path, kp,
                           "not strictly monotonic over the raw range %lld to %lld (the "
                           "inverse would be ambiguous)",
                           (long long)p->raw_min, (long long)p->raw_max);
        break;
    case TM_CAL_TABLE:
        snprintf(kp, sizeof(kp), "parameters[%d].calibration.table", i);
        if (p->type == TM_RAW_FLOAT32)
            return yl_fail(err, errlen, db->path, kp, "a float32 parameter takes a poly");
        for (int k = 1; k < c->n; k++) {
            bool up = c->t_eng[1] > c->t_eng[0];
            if (!(c->t_raw[k] > c->t_raw[k - 1]) ||
                !(up ? c->t_eng[k] > c->t_eng[k - 1] : c->t_eng[k] < c->t_eng[k - 1])) {
                snprintf(kp, sizeof(kp), "parameters[%d].calibration.table[%d]", i, k);
                return yl_fail(err, errlen, db->path, kp,
                               "points must increase strictly in raw and be strictly "
                               "monotonic in eng");
            }
        }
        break;
    case TM_CAL_STATES:
        if (p->type == TM_RAW_FLOAT32) {
            snprintf(kp, sizeof(kp), "parameters[%d].calibration", i);
            return yl_fail(err, errlen, db->path, kp, "a float32 parameter has no states");
        }
        for (int k = 0; k < c->n; k++) {
            snprintf(kp, sizeof(kp), "parameters[%d].calibration.states[%d]", i, k);
            if (c->states[k].raw < p->raw_min || c->states[k].raw > p->raw_max)
                return yl_fail(err, errlen, db->path, kp, "raw %lld does not fit in %d %s bits",
                               (long long)c->states[k].raw, p->bits,
                               p->type == TM_RAW_SIGNED ? "signed" : "unsigned");
            for (int j = 0; j < k; j++)
                if (c->states[j].raw == c->states[k].raw ||
                    strcmp(c->states[j].name, c->states[k].name) == 0)
                    return yl_fail(err, errlen, db->path, kp, "state %lld '%s' repeats state %d",
                                   (long long)c->states[k].raw, c->states[k].name, j);
        }
        break;
    }
    return 0;
}

/* A context names another parameter of the database, one whose limits have no context (a
 * context is decided on plain values, never on another context). */
static int check_when(const struct tmdb *db, int i, char *err, size_t errlen)
{
    const struct tm_limits *l = &db->p[i].lim;
    char kp[80];
    if (l->nwhen > 0 && !l->has_soft && !l->has_hard) {
        snprintf(kp, sizeof(kp), "parameters[%d].limits.when", i);
        return yl_fail(err, errlen, db->path, kp, "a context without soft or hard limits");
    }
    for (int k = 0; k < l->nwhen; k++) {
        const struct tm_lim_when *w = &l->when[k];
        snprintf(kp, sizeof(kp), "parameters[%d].limits.when[%d].param", i, k);
        if (w->param < 0)
            return yl_fail(err, errlen, db->path, kp, "'%s' is not a parameter of this database",
                           w->name);
        if (w->param == i)
            return yl_fail(err, errlen, db->path, kp, "'%s' cannot be its own limits' context",
                           w->name);
        if (db->p[w->param].lim.nwhen > 0)
            return yl_fail(err, errlen, db->path, kp,
                           "'%s' has a limit context itself: name the parameters that one reads",
                           w->name);
        snprintf(kp, sizeof(kp), "parameters[%d].limits.when[%d].value", i, k);
        if (!isfinite(w->value))
            return yl_fail(err, errlen, db->path, kp, "must be a finite number");
    }
    return 0;
}

static int check_limits(const struct tmdb *db, int i, char *err, size_t errlen)
{
    const struct tm_limits *l = &db->p[i].lim;
    char kp[64];
    snprintf(kp, sizeof(kp), "parameters[%d].limits.soft", i);
    if (l->has_soft && !(l->soft_lo < l->soft_hi))
        return yl_fail(err, errlen, db->path, kp, "[%g, %g]: low must be below high", l->soft_lo,
                       l->soft_hi);
    snprintf(kp, sizeof(kp), "parameters[%d].limits.hard", i);
    if (l->has_hard && !(l->hard_lo < l->hard_hi))
        return yl_fail(err, errlen, db->path, kp, "[%g, %g]: low must be below high", l->hard_lo,
                       l->hard_hi);
    if (l->has_soft && l->has_hard && !(l->hard_lo <= l->soft_lo && l->soft_hi <= l->hard_hi))
        return yl_fail(err, errlen, db->path, kp, "[%g, %g] must enclose the soft limits [%g, %g]",
                       l->hard_lo, l->hard_hi, l->soft_lo, l->soft_hi);
    return 0;
}

int tmdb_check(const struct tmdb *db, char *err, size_t errlen)
{
    for (int i = 0; i < db->nparams; i++) {
        if (check_name(db, i, err, errlen) != 0 || check_position(db, i, err, errlen) != 0 ||
            check_calib(db, i, err, errlen) != 0 || check_limits(db, i, err, errlen) != 0)
            return -1;
    }
    for (int i = 0; i < db->nparams; i++)
        if (check_when(db, i, err, errlen) != 0)
            return -1;
    return check_overlaps(db, err, errlen);
}

int tmdb_check_sources(const struct tmdb *db, tmdb_have_fn have, void *ctx, char *err,
                       size_t errlen)
{
    for (int i = 0; i < db->nparams; i++) {
        if (!have(ctx, db->p[i].source)) {
            char kp[64];
            snprintf(kp, sizeof(kp), "parameters[%d].source", i);
            return yl_fail(err, errlen, db->path, kp,
                           "'%s' (for %s) is not an entry of the data pool: is its model in "
                           "the spacecraft's model list?",
                           db->p[i].source, db->p[i].name);
        }
    }
    return 0;
}

static bool pool_has(void *ctx, const char *name)
{
    return pool_find(ctx, name) >= 0;
}

int tmdb_check_pool(const struct tmdb *db, const struct pool *pool, char *err, size_t errlen)
{
    return tmdb_check_sources(db, pool_has, (void *)(uintptr_t)pool, err, errlen);
}

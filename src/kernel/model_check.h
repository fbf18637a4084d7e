/* Helpers for the models' state_ok hooks (kernel/model.h): the checks a snapshot's model state
 * passes before the simulation runs from it. Flags are read as bytes, since a byte other than 0
 * or 1 is not a C bool and reading it as one is undefined behaviour. */
#ifndef ARTSS_MODEL_CHECK_H
#define ARTSS_MODEL_CHECK_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

static inline bool mc_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return false;
    return true;
}

static inline bool mc_in(const int *v, size_t n, int lo, int hi)
{
    for (size_t i = 0; i < n; i++)
        if (v[i] < lo || v[i] > hi)
            return false;
    return true;
}

static inline bool mc_flags(const bool *v, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        unsigned char u;
        memcpy(&u, &v[i], 1);
        if (u > 1)
            return false;
    }
    return true;
}

/* The number of elements of a field that is a value or an array of them. */
#define MC_N(field, type)    (sizeof(field) / sizeof(type))
#define MC_FINITE(field)     mc_finite((const double *)&(field), MC_N(field, double))
#define MC_IN(field, lo, hi) mc_in((const int *)&(field), MC_N(field, int), lo, hi)
#define MC_FLAGS(field)      mc_flags((const bool *)&(field), MC_N(field, bool))

/* In a hook with parameters (char *why, size_t whylen): fails with the message when COND is
 * false. */
#define MC_REQUIRE(cond, ...)                                                                      \
    do {                                                                                           \
        if (!(cond)) {                                                                             \
            snprintf(why, whylen, __VA_ARGS__);                                                    \
            return -1;                                                                             \
        }                                                                                          \
    } while (0)

#endif

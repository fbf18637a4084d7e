/* Small helpers shared by the AOCS unit models (esa_, rma_, ssa_, hsa_, ace_, ryt_, mwa_, cps_,
 * akm_): pool vectors, clamps and the schema entries every unit's parameter table uses. */
#ifndef ARTSS_AOCS_UTIL_H
#define ARTSS_AOCS_UTIL_H

#include <math.h>
#include <stdio.h>

#include "kernel/model.h"

#define AOCS_DEG (M_PI / 180.0)
#define AOCS_RPM (2.0 * M_PI / 60.0)

/* Declares NAME_X/_Y/_Z (body-axis vectors, as the FDM's input lists expect). */
static inline int aocs_out3(struct model_setup *s, pool_id id[3], const char *base,
                            const char *unit)
{
    static const char *const sfx[3] = {"_X", "_Y", "_Z"};
    char n[POOL_NAME_MAX + 8];
    for (int i = 0; i < 3; i++) {
        snprintf(n, sizeof(n), "%s%s", base, sfx[i]);
        if (model_out(s, &id[i], n, unit) != 0)
            return -1;
    }
    return 0;
}

static inline int aocs_in3(struct model_setup *s, pool_id id[3], const char *base)
{
    static const char *const sfx[3] = {"_X", "_Y", "_Z"};
    char n[POOL_NAME_MAX + 8];
    for (int i = 0; i < 3; i++) {
        snprintf(n, sizeof(n), "%s%s", base, sfx[i]);
        if (model_in(s, &id[i], n) != 0)
            return -1;
    }
    return 0;
}

static inline void aocs_get3(const struct pool *p, const pool_id id[3], double v[3])
{
    for (int i = 0; i < 3; i++)
        v[i] = pool_get(p, id[i]);
}

static inline void aocs_put3(struct pool *p, const pool_id id[3], const double v[3], int64_t t_ns)
{
    for (int i = 0; i < 3; i++)
        pool_put(p, id[i], v[i], t_ns);
}

static inline double aocs_clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

static inline int aocs_range(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

/* The electrical draw of a unit [W] (its `power_w` key): every AOCS unit publishes what it takes
 * from the bus as UNIT.POWER, an EPS load (docs/models/eps.md), 0 while it is off. */
#define AOCS_POWER_W_MAX                    1000.0
#define AOCS_POWER_FIELD(key, type, member) CYAML_FIELD_FLOAT(key, CYAML_FLAG_DEFAULT, type, member)

/* Semantic check failure: names the field inside the section and the reason. */
#define AOCS_BAD(fld, ...)                                                                         \
    do {                                                                                           \
        snprintf(field, fieldlen, "%s", fld);                                                      \
        snprintf(why, whylen, __VA_ARGS__);                                                        \
        return -1;                                                                                 \
    } while (0)

#define AOCS_WHY(...)                                                                              \
    do {                                                                                           \
        snprintf(why, whylen, __VA_ARGS__);                                                        \
        return -1;                                                                                 \
    } while (0)

#endif

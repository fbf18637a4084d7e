/* Exponential atmosphere table: loading and density (see fdm_atmos.h). */
#include "models/fdm/fdm_atmos.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int fdm_atmos_load(const char *path, struct fdm_atmos *a, char *err, size_t errlen)
{
    memset(a, 0, sizeof(*a));
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open the atmosphere table", path);
        return -1;
    }
    char line[256];
    int ln = 0, rc = 0;
    while (fgets(line, sizeof(line), f)) {
        ln++;
        const char *s = line + strspn(line, " \t");
        if (*s == '#' || *s == '\n' || *s == '\r' || *s == '\0')
            continue;
        double h, r, sh;
        char extra;
        if (sscanf(s, "%lf %lf %lf %c", &h, &r, &sh, &extra) != 3) {
            snprintf(err, errlen, "%s:%d: expected 'h0_km rho0_kgm3 H_km'", path, ln);
            rc = -1;
            break;
        }
        if (a->n == FDM_ATMOS_MAX_BANDS) {
            snprintf(err, errlen, "%s:%d: more than %d bands", path, ln, FDM_ATMOS_MAX_BANDS);
            rc = -1;
            break;
        }
        if (!(r > 0.0) || !(sh > 0.0) || !isfinite(r) || !isfinite(sh) || !isfinite(h) ||
            (a->n == 0 && h != 0.0) || (a->n > 0 && !(h > a->h0_km[a->n - 1]))) {
            snprintf(err, errlen,
                     "%s:%d: bands start at 0 km and rise; density and scale height positive", path,
                     ln);
            rc = -1;
            break;
        }
        a->h0_km[a->n] = h;
        a->rho0[a->n] = r;
        a->scale_km[a->n] = sh;
        a->n++;
    }
    fclose(f);
    if (rc == 0 && a->n == 0) {
        snprintf(err, errlen, "%s: no bands", path);
        rc = -1;
    }
    if (rc != 0)
        a->n = 0;
    return rc;
}

double fdm_atmos_density(const struct fdm_atmos *a, double alt_km)
{
    if (a->n == 0 || !(alt_km <= FDM_ATMOS_TOP_KM))
        return 0.0;
    int i = 0;
    while (i + 1 < a->n && alt_km >= a->h0_km[i + 1])
        i++;
    /* Below 0 km (inside the Earth: never flown) the sea-level band continues. */
    return a->rho0[i] * exp(-(alt_km - a->h0_km[i]) / a->scale_km[i]);
}

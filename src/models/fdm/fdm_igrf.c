/* IGRF loading and synthesis. The field is -grad V with V the Schmidt semi-normalised expansion;
 * Legendre functions and their theta derivatives come from the standard three-term recursions. */
#include "models/fdm/fdm_igrf.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(FILE *f, char *err, size_t errlen, const char *path, int line, const char *why)
{
    snprintf(err, errlen, "%s:%d: %s", path, line, why);
    fclose(f);
    return -1;
}

int fdm_igrf_load(const char *path, struct fdm_igrf *m, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open IGRF coefficients: %s", path, strerror(errno));
        return -1;
    }
    memset(m, 0, sizeof(*m));
    char line[1024];
    int lineno = 0, stage = 0, nmin = 0, nmax = 0, nep = 0;
    int last_n = -1, last_m = -1;
    while (fgets(line, sizeof(line), f)) {
        lineno++;
        if (line[0] == '#')
            continue;
        char *p = line, *end;
        if (stage == 0) {
            if (sscanf(line, "%d %d %d", &nmin, &nmax, &nep) != 3 || nmin != 1 || nmax < 1 ||
                nmax > FDM_IGRF_NMAX || nep < 2 || nep > FDM_IGRF_EPOCHS)
                return fail(f, err, errlen, path, lineno,
                            "bad SHC header (want nmin=1, nmax<=13, 2..32 epochs)");
            m->nmax = nmax;
            m->nepochs = nep;
            stage = 1;
            continue;
        }
        if (stage == 1) {
            for (int k = 0; k < nep; k++) {
                m->epoch_yr[k] = strtod(p, &end);
                if (end == p || (k > 0 && m->epoch_yr[k] <= m->epoch_yr[k - 1]))
                    return fail(f, err, errlen, path, lineno, "bad or unordered epochs line");
                p = end;
            }
            stage = 2;
            continue;
        }
        long n = strtol(p, &end, 10);
        if (end == p)
            continue; /* blank line */
        p = end;
        long mm = strtol(p, &end, 10);
        if (end == p || n < 1 || n > nmax || mm < 0 || mm > n)
            return fail(f, err, errlen, path, lineno, "bad degree/order");
        p = end;
        /* For m > 0 the file gives g then h on two lines with the same n m. */
        int is_h = (n == last_n && mm == last_m && mm > 0);
        for (int k = 0; k < nep; k++) {
            double x = strtod(p, &end);
            if (end == p)
                return fail(f, err, errlen, path, lineno, "too few coefficient values");
            p = end;
            if (is_h)
                m->h[k][n][mm] = x;
            else
                m->g[k][n][mm] = x;
        }
        if (is_h) {
            last_n = -1;
            last_m = -1;
        } else {
            last_n = (int)n;
            last_m = (int)mm;
        }
    }
    fclose(f);
    if (stage < 2) {
        snprintf(err, errlen, "%s: no SHC header or epochs line", path);
        return -1;
    }
    return 0;
}

int fdm_igrf_at(const struct fdm_igrf *m, double year, int nmax, struct fdm_igrf_epoch *e)
{
    if (year < m->epoch_yr[0] || year > m->epoch_yr[m->nepochs - 1])
        return -1;
    int k = 0;
    while (k < m->nepochs - 2 && year > m->epoch_yr[k + 1])
        k++;
    double f = (year - m->epoch_yr[k]) / (m->epoch_yr[k + 1] - m->epoch_yr[k]);
    memset(e, 0, sizeof(*e));
    e->nmax = nmax < m->nmax ? nmax : m->nmax;
    e->year = year;
    for (int n = 1; n <= e->nmax; n++)
        for (int mm = 0; mm <= n; mm++) {
            e->g[n][mm] = m->g[k][n][mm] + f * (m->g[k + 1][n][mm] - m->g[k][n][mm]);
            e->h[n][mm] = m->h[k][n][mm] + f * (m->h[k + 1][n][mm] - m->h[k][n][mm]);
        }
    return 0;
}

void fdm_igrf_field(const struct fdm_igrf_epoch *e, const double r[3], double b[3])
{
    double p[FDM_IGRF_NMAX + 1][FDM_IGRF_NMAX + 1], dp[FDM_IGRF_NMAX + 1][FDM_IGRF_NMAX + 1];
    double rxy = sqrt(r[0] * r[0] + r[1] * r[1]);
    double rad = sqrt(rxy * rxy + r[2] * r[2]);
    double ct = r[2] / rad, st = rxy / rad;
    /* Keep sin(theta) away from zero so the east component stays finite over the poles. */
    if (st < 1e-10)
        st = 1e-10;
    double cph = rxy > 0.0 ? r[0] / rxy : 1.0, sph = rxy > 0.0 ? r[1] / rxy : 0.0;
    int nmax = e->nmax;

    p[0][0] = 1.0;
    dp[0][0] = 0.0;
    for (int n = 1; n <= nmax; n++) {
        if (n == 1) {
            p[1][1] = st;
            dp[1][1] = ct;
        } else {
            double k = sqrt((2.0 * n - 1.0) / (2.0 * n));
            p[n][n] = k * st * p[n - 1][n - 1];
            dp[n][n] = k * (ct * p[n - 1][n - 1] + st * dp[n - 1][n - 1]);
        }
        for (int m = 0; m < n; m++) {
            double den = sqrt((double)(n * n - m * m));
            double k2 = n >= 2 ? sqrt((double)((n - 1) * (n - 1) - m * m)) : 0.0;
            double pm2 = (n >= 2 && m <= n - 2) ? p[n - 2][m] : 0.0;
            double dpm2 = (n >= 2 && m <= n - 2) ? dp[n - 2][m] : 0.0;
            p[n][m] = ((2.0 * n - 1.0) * ct * p[n - 1][m] - k2 * pm2) / den;
            dp[n][m] = ((2.0 * n - 1.0) * (ct * dp[n - 1][m] - st * p[n - 1][m]) - k2 * dpm2) / den;
        }
    }

    double cm[FDM_IGRF_NMAX + 1], sm[FDM_IGRF_NMAX + 1];
    cm[0] = 1.0;
    sm[0] = 0.0;
    for (int m = 1; m <= nmax; m++) {
        cm[m] = cm[m - 1] * cph - sm[m - 1] * sph;
        sm[m] = sm[m - 1] * cph + cm[m - 1] * sph;
    }

    double ar = FDM_IGRF_RADIUS_M / rad, arn = ar * ar;
    double br = 0.0, bt = 0.0, bp = 0.0;
    for (int n = 1; n <= nmax; n++) {
        arn *= ar; /* (a/r)^(n+2) */
        double sr = 0.0, stt = 0.0, sp = 0.0;
        for (int m = 0; m <= n; m++) {
            double gc = e->g[n][m] * cm[m] + e->h[n][m] * sm[m];
            sr += gc * p[n][m];
            stt += gc * dp[n][m];
            sp += (double)m * (e->g[n][m] * sm[m] - e->h[n][m] * cm[m]) * p[n][m];
        }
        br += (double)(n + 1) * arn * sr;
        bt -= arn * stt;
        bp += arn * sp;
    }
    bp /= st;
    /* Spherical (r, theta, phi) unit vectors to Cartesian. */
    b[0] = br * st * cph + bt * ct * cph - bp * sph;
    b[1] = br * st * sph + bt * ct * sph + bp * cph;
    b[2] = br * ct - bt * st;
}

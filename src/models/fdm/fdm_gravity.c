/* Spherical-harmonic gravity: loading EGM96 coefficients and the Cunningham recursion for the
 * acceleration (Montenbruck & Gill, Satellite Orbits, sect. 3.2.4-3.2.5). Un-normalised
 * coefficients are safe to degree 12 in double precision; the loader refuses more. */
#include "models/fdm/fdm_gravity.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* (n+m)!/(n-m)! as a double (exact for the degrees we allow). */
static double fact_ratio(int n, int m)
{
    double r = 1.0;
    for (int k = n - m + 1; k <= n + m; k++)
        r *= (double)k;
    return r;
}

int fdm_gravity_load(const char *path, struct fdm_gravity *g, char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open gravity coefficients: %s", path, strerror(errno));
        return -1;
    }
    memset(g, 0, sizeof(*g));
    char line[256];
    int lineno = 0, have_header = 0;
    while (fgets(line, sizeof(line), f)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n')
            continue;
        if (strncmp(line, "POTFIELD", 8) == 0) {
            int nn, mm, one;
            if (sscanf(line + 8, "%d %d %d %lf %lf", &nn, &mm, &one, &g->gm_m3s2, &g->r_m) != 5 ||
                g->gm_m3s2 <= 0.0 || g->r_m <= 0.0) {
                snprintf(err, errlen, "%s:%d: bad POTFIELD line (want: n m 1 GM R)", path, lineno);
                fclose(f);
                return -1;
            }
            have_header = 1;
            continue;
        }
        if (strncmp(line, "RECOEF", 6) != 0) {
            snprintf(err, errlen, "%s:%d: expected RECOEF or POTFIELD", path, lineno);
            fclose(f);
            return -1;
        }
        /* Fixed-width fields: the two numbers may touch ("2.4E-06-1.4E-06"), strtod splits them. */
        char *p = line + 6, *end;
        long n = strtol(p, &end, 10);
        long m = strtol(end, &p, 10);
        double cnm = strtod(p, &end);
        double snm = 0.0;
        if (end == p || n < 0 || m < 0 || m > n) {
            snprintf(err, errlen, "%s:%d: bad RECOEF line (want: n m Cnm [Snm])", path, lineno);
            fclose(f);
            return -1;
        }
        if (m > 0) {
            p = end;
            snm = strtod(p, &end);
            if (end == p) {
                snprintf(err, errlen, "%s:%d: missing Snm", path, lineno);
                fclose(f);
                return -1;
            }
        }
        if (n > FDM_GRAV_NMAX)
            continue;
        int ni = (int)n, mi = (int)m;
        double norm = sqrt((mi == 0 ? 1.0 : 2.0) * (2.0 * ni + 1.0) / fact_ratio(ni, mi));
        g->c[ni][mi] = cnm * norm;
        g->s[ni][mi] = snm * norm;
        if (ni == 2 && mi == 0)
            g->cbar20 = cnm;
        if (ni > g->nmax)
            g->nmax = ni;
    }
    fclose(f);
    if (!have_header) {
        snprintf(err, errlen, "%s: no POTFIELD header with GM and R", path);
        return -1;
    }
    if (g->nmax < 2) {
        snprintf(err, errlen, "%s: no coefficients of degree 2 or more", path);
        return -1;
    }
    g->c[0][0] = 1.0;
    return 0;
}

/* V_nm and W_nm (M&G eq. 3.29-3.31) for degrees 0..nmax and orders 0..mmax. */
static void vw_table(const struct fdm_gravity *g, int nmax, int mmax, const double r[3],
                     double v[FDM_GRAV_NMAX + 2][FDM_GRAV_NMAX + 2],
                     double w[FDM_GRAV_NMAX + 2][FDM_GRAV_NMAX + 2])
{
    double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    double rr = g->r_m / r2;
    double x0 = r[0] * rr, y0 = r[1] * rr, z0 = r[2] * rr, rho = g->r_m * rr;
    v[0][0] = g->r_m / sqrt(r2);
    w[0][0] = 0.0;
    for (int m = 0; m <= mmax; m++) {
        if (m > 0) {
            double k = 2.0 * m - 1.0;
            v[m][m] = k * (x0 * v[m - 1][m - 1] - y0 * w[m - 1][m - 1]);
            w[m][m] = k * (x0 * w[m - 1][m - 1] + y0 * v[m - 1][m - 1]);
        }
        if (m + 1 <= nmax) {
            v[m + 1][m] = (2.0 * m + 1.0) * z0 * v[m][m];
            w[m + 1][m] = (2.0 * m + 1.0) * z0 * w[m][m];
        }
        for (int n = m + 2; n <= nmax; n++) {
            double a = (2.0 * n - 1.0) / (double)(n - m), b = (double)(n + m - 1) / (double)(n - m);
            v[n][m] = a * z0 * v[n - 1][m] - b * rho * v[n - 2][m];
            w[n][m] = a * z0 * w[n - 1][m] - b * rho * w[n - 2][m];
        }
    }
}

void fdm_gravity_accel(const struct fdm_gravity *g, int n, int m, const double r[3], double a[3])
{
    double v[FDM_GRAV_NMAX + 2][FDM_GRAV_NMAX + 2], w[FDM_GRAV_NMAX + 2][FDM_GRAV_NMAX + 2];
    if (m > n)
        m = n;
    vw_table(g, n + 1, m + 1, r, v, w);
    double ax = 0.0, ay = 0.0, az = 0.0;
    for (int j = 0; j <= m; j++) {
        for (int i = j; i <= n; i++) {
            double c = g->c[i][j], s = g->s[i][j];
            if (j == 0) {
                ax -= c * v[i + 1][1];
                ay -= c * w[i + 1][1];
                az -= (double)(i + 1) * c * v[i + 1][0];
            } else {
                double f = (double)(i - j + 2) * (double)(i - j + 1);
                ax += 0.5 * ((-c * v[i + 1][j + 1] - s * w[i + 1][j + 1]) +
                             f * (c * v[i + 1][j - 1] + s * w[i + 1][j - 1]));
                ay += 0.5 * ((-c * w[i + 1][j + 1] + s * v[i + 1][j + 1]) +
                             f * (-c * w[i + 1][j - 1] + s * v[i + 1][j - 1]));
                az += (double)(i - j + 1) * (-c * v[i + 1][j] - s * w[i + 1][j]);
            }
        }
    }
    double k = g->gm_m3s2 / (g->r_m * g->r_m);
    a[0] = k * ax;
    a[1] = k * ay;
    a[2] = k * az;
}

double fdm_gravity_potential(const struct fdm_gravity *g, int n, int m, const double r[3])
{
    double v[FDM_GRAV_NMAX + 2][FDM_GRAV_NMAX + 2], w[FDM_GRAV_NMAX + 2][FDM_GRAV_NMAX + 2];
    if (m > n)
        m = n;
    vw_table(g, n, m, r, v, w);
    double u = 0.0;
    for (int j = 0; j <= m; j++)
        for (int i = j; i <= n; i++)
            u += g->c[i][j] * v[i][j] + g->s[i][j] * w[i][j];
    return g->gm_m3s2 / g->r_m * u;
}

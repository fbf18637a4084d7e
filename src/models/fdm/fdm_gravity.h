/* The Earth's gravity field from spherical-harmonic coefficients (EGM96 as distributed, fully
 * normalised), evaluated in the Earth-fixed frame (ITRS) with the Cunningham V/W recursions. */
#ifndef ARTSS_FDM_GRAVITY_H
#define ARTSS_FDM_GRAVITY_H

#include <stddef.h>

#define FDM_GRAV_NMAX 12 /* the highest degree the shipped coefficient file carries */

struct fdm_gravity {
    double gm_m3s2; /* GM of the model [m^3/s^2] */
    double r_m;     /* reference radius [m] */
    int nmax;       /* highest degree read from the file */
    /* Un-normalised C_nm, S_nm (converted once at load so the recursion needs no factors). */
    double c[FDM_GRAV_NMAX + 1][FDM_GRAV_NMAX + 1];
    double s[FDM_GRAV_NMAX + 1][FDM_GRAV_NMAX + 1];
    double cbar20; /* the normalised C20 as read, for J2 = -sqrt(5) C20 */
};

/* Reads an EGM96-style ".cof" file (POTFIELD header with GM and R, then RECOEF n m Cnm Snm lines,
 * fully normalised). Returns 0, or -1 with a reason naming the file and line. */
int fdm_gravity_load(const char *path, struct fdm_gravity *g, char *err, size_t errlen);

/* Acceleration [m/s^2] in ITRS at r_itrs_m, using degrees 0..n and orders 0..min(m, n).
 * Degree 0 is the central term, so this is the full gravitational acceleration. */
void fdm_gravity_accel(const struct fdm_gravity *g, int n, int m, const double r_itrs_m[3],
                       double a_itrs[3]);

/* The potential [m^2/s^2] at r_itrs_m with the same truncation (for tests and energy checks). */
double fdm_gravity_potential(const struct fdm_gravity *g, int n, int m, const double r_itrs_m[3]);

#endif

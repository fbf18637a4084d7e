/* The International Geomagnetic Reference Field (IGRF-14, Schmidt semi-normalised Gauss
 * coefficients in nT) read from the published SHC file, and the field at a point in ITRS. */
#ifndef ARTSS_FDM_IGRF_H
#define ARTSS_FDM_IGRF_H

#include <stddef.h>

#define FDM_IGRF_NMAX   13
#define FDM_IGRF_EPOCHS 32
#define FDM_IGRF_NCOEF  (FDM_IGRF_NMAX * (FDM_IGRF_NMAX + 2)) /* g and h for n = 1..13 */

struct fdm_igrf {
    int nmax;
    int nepochs;
    double epoch_yr[FDM_IGRF_EPOCHS];
    /* g[k][n][m], h[k][n][m] at epoch k [nT]; the last epoch of IGRF-14 (2030) is the 2025 model
     * advanced by five years of secular variation, so linear interpolation between epochs gives
     * the main field plus secular variation everywhere. */
    double g[FDM_IGRF_EPOCHS][FDM_IGRF_NMAX + 1][FDM_IGRF_NMAX + 1];
    double h[FDM_IGRF_EPOCHS][FDM_IGRF_NMAX + 1][FDM_IGRF_NMAX + 1];
};

/* Coefficients interpolated to one date, the form the field evaluation uses. */
struct fdm_igrf_epoch {
    int nmax;
    double year;
    double g[FDM_IGRF_NMAX + 1][FDM_IGRF_NMAX + 1];
    double h[FDM_IGRF_NMAX + 1][FDM_IGRF_NMAX + 1];
};

#define FDM_IGRF_RADIUS_M 6371200.0 /* the IGRF reference radius */

/* Reads an SHC file (header line "nmin nmax nepochs ...", an epochs line, then "n m v1 v2 ..."
 * lines, g before h for m > 0). Returns 0, or -1 with a reason naming file and line. */
int fdm_igrf_load(const char *path, struct fdm_igrf *m, char *err, size_t errlen);

/* Interpolates the coefficients to decimal year `year` and truncates them at degree nmax.
 * Returns 0, or -1 when the year lies outside the file's span. */
int fdm_igrf_at(const struct fdm_igrf *m, double year, int nmax, struct fdm_igrf_epoch *e);

/* The field [nT] in ITRS Cartesian axes at geocentric r_itrs_m (spherical Earth geometry, as the
 * IGRF is defined). */
void fdm_igrf_field(const struct fdm_igrf_epoch *e, const double r_itrs_m[3], double b_itrs_nt[3]);

#endif

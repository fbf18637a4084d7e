/* Atmospheric density for drag below 1000 km: the piecewise exponential model of the U.S.
 * Standard Atmosphere 1976 (0-25 km) and CIRA-72 (25-1000 km), loaded from a data file
 * (data/env/atmosphere_exp.txt). Altitude is above a spherical Earth of the gravity model's
 * radius; mean solar activity, no diurnal bulge (docs/leop.md, "Atmosphere"). */
#ifndef ARTSS_FDM_ATMOS_H
#define ARTSS_FDM_ATMOS_H

#include <stddef.h>

#define FDM_ATMOS_MAX_BANDS 40
#define FDM_ATMOS_TOP_KM    1000.0 /* no density above this altitude */

struct fdm_atmos {
    int n; /* 0: no atmosphere loaded */
    double h0_km[FDM_ATMOS_MAX_BANDS], rho0[FDM_ATMOS_MAX_BANDS], scale_km[FDM_ATMOS_MAX_BANDS];
};

/* Loads the table; bands must start at 0 km, rise strictly and have positive densities and
 * scale heights. Returns 0, or -1 with the file, line and reason in err. */
int fdm_atmos_load(const char *path, struct fdm_atmos *a, char *err, size_t errlen);

/* Density [kg/m^3] at altitude alt_km (0 above FDM_ATMOS_TOP_KM or without a table). */
double fdm_atmos_density(const struct fdm_atmos *a, double alt_km);

#endif

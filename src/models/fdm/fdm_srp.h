/* Solar radiation pressure: the conical Earth shadow (umbra and penumbra, as the fraction of the
 * solar disc visible) and the SRP force of a cannonball or a flat plate. */
#ifndef ARTSS_FDM_SRP_H
#define ARTSS_FDM_SRP_H

#define FDM_R_SUN_M   6.957e8   /* nominal solar radius (IAU 2015 B3) */
#define FDM_R_EARTH_M 6378137.0 /* WGS84 equatorial radius, the shadowing body's radius */
#define FDM_P_SUN_1AU 4.56e-6   /* solar radiation pressure at 1 au [N/m^2] (1367 W/m^2 / c) */
#define FDM_AU_M      1.495978707e11

enum fdm_srp_kind { FDM_SRP_CANNONBALL = 0, FDM_SRP_FLAT_PLATE = 1 };

struct fdm_srp_surface {
    int kind;           /* enum fdm_srp_kind */
    double area_m2;     /* cross-section (cannonball) or plate area */
    double cr;          /* cannonball: radiation pressure coefficient (1 absorbs, 2 mirrors) */
    double spec, diff;  /* flat plate: specular and diffuse reflectivity (absorbed: the rest) */
    double normal_b[3]; /* flat plate: unit normal in body axes (lit on either side) */
};

/* Fraction of the solar disc seen from r_m (geocentric) with the Sun at s_m: 1 in sunlight, 0 in
 * umbra, in between in penumbra. */
double fdm_shadow(const double r_m[3], const double s_m[3]);

/* SRP force [N] in the frame of the inputs, at unit illumination: sun_dir is the unit vector from
 * the spacecraft to the Sun, dist_m the Sun distance, normal the plate normal in the same frame
 * (ignored for a cannonball). */
void fdm_srp_force(const struct fdm_srp_surface *s, const double sun_dir[3], double dist_m,
                   const double normal[3], double f[3]);

#endif

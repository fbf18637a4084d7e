/* Shadow function (conical, Montenbruck & Gill sect. 3.4.2) and SRP force models. */
#include "models/fdm/fdm_srp.h"

#include <math.h>

#include "models/fdm/fdm_vec.h"

double fdm_shadow(const double r[3], const double s[3])
{
    double d[3];
    v3_sub(s, r, d);
    double dn = v3_norm(d), rn = v3_norm(r);
    /* Cheap exit on the sunward side of the Earth: no shadow is possible there. */
    if (v3_dot(r, d) >= 0.0)
        return 1.0;
    double a = asin(FDM_R_SUN_M / dn);   /* apparent radius of the Sun */
    double b = asin(FDM_R_EARTH_M / rn); /* apparent radius of the Earth */
    double cc = -v3_dot(r, d) / (rn * dn);
    if (cc > 1.0)
        cc = 1.0;
    double c = acos(cc); /* angle between the two centres */
    if (c >= a + b)
        return 1.0;
    if (c <= b - a)
        return 0.0;
    if (c <= a - b)
        return 1.0 - (b * b) / (a * a); /* annular: cannot happen near the Earth, kept for rigor */
    double x = (c * c + a * a - b * b) / (2.0 * c);
    double y2 = a * a - x * x;
    double y = y2 > 0.0 ? sqrt(y2) : 0.0;
    double xa = x / a, cb = (c - x) / b;
    if (xa > 1.0)
        xa = 1.0;
    if (xa < -1.0)
        xa = -1.0;
    if (cb > 1.0)
        cb = 1.0;
    if (cb < -1.0)
        cb = -1.0;
    double area = a * a * acos(xa) + b * b * acos(cb) - c * y;
    double nu = 1.0 - area / (M_PI * a * a);
    return nu < 0.0 ? 0.0 : (nu > 1.0 ? 1.0 : nu);
}

void fdm_srp_force(const struct fdm_srp_surface *s, const double u[3], double dist_m,
                   const double n[3], double f[3])
{
    double p = FDM_P_SUN_1AU * (FDM_AU_M / dist_m) * (FDM_AU_M / dist_m);
    if (s->kind == FDM_SRP_CANNONBALL) {
        v3_scale(u, -p * s->cr * s->area_m2, f);
        return;
    }
    double cth = v3_dot(n, u);
    double nn[3];
    /* A plate is lit on whichever face sees the Sun; the force pushes that face. */
    v3_scale(n, cth >= 0.0 ? 1.0 : -1.0, nn);
    cth = fabs(cth);
    double k = -p * s->area_m2 * cth;
    for (int i = 0; i < 3; i++)
        f[i] = k * ((1.0 - s->spec) * u[i] + 2.0 * (s->spec * cth + s->diff / 3.0) * nn[i]);
}

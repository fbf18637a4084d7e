/* Force model and RK4 integrator for the orbit (see fdm_orbit.h). */
#include "models/fdm/fdm_orbit.h"

#include <math.h>

#include "models/fdm/fdm_vec.h"

#define GM_GEO_RATE 7.292115146706979e-5 /* angular rate of a geostationary orbit [rad/s] */

void fdm_orbit_accel(const struct fdm_force_model *fm, struct fdm_orbit_caches *c,
                     const struct fdm_orbit_load *ld, double t_s, const double x[6], double a[3],
                     double *illum)
{
    const double *r = x;
    double m[3][3], ri[3], ai[3];
    fdm_earth_itrs(&c->earth, &c->time, t_s, m, NULL);
    m3_mul_v(m, r, ri);
    fdm_gravity_accel(fm->grav, fm->degree, fm->order, ri, ai);
    m3t_mul_v(m, ai, a);

    double sun[3], moon[3], ab[3];
    if (fm->sun || fm->moon || fm->srp) {
        fdm_ephem_eval(&c->ephem, &c->time, t_s, sun, fm->moon ? moon : NULL);
        if (fm->sun) {
            fdm_third_body(FDM_GM_SUN, sun, r, ab);
            v3_axpy(a, 1.0, ab, a);
        }
        if (fm->moon) {
            fdm_third_body(FDM_GM_MOON, moon, r, ab);
            v3_axpy(a, 1.0, ab, a);
        }
    }
    double nu = 1.0;
    if (fm->srp) {
        nu = fm->shadow ? fdm_shadow(r, sun) : 1.0;
        if (nu > 0.0) {
            double d[3], u[3], n[3], f[3];
            v3_sub(sun, r, d);
            double dn = v3_norm(d);
            v3_scale(d, 1.0 / dn, u);
            m3_mul_v(ld->body2gcrs, fm->surf.normal_b, n);
            fdm_srp_force(&fm->surf, u, dn, n, f);
            v3_axpy(a, nu / ld->mass_kg, f, a);
        }
    }
    if (illum)
        *illum = nu;
    if (fm->atm && fm->cd_area_m2 > 0.0) {
        /* Altitude over a sphere of the gravity model's radius: below 1000 km only, where the
         * oblateness (21 km pole to equator) matters less than the density model's own spread. */
        double alt_km = (v3_norm(r) - fm->grav->r_m) * 1e-3;
        double rho = fdm_atmos_density(fm->atm, alt_km);
        if (rho > 0.0) {
            const double we = 7.292115e-5; /* Earth rotation about the GCRS z axis [rad/s] */
            double vr[3] = {x[3] + we * r[1], x[4] - we * r[0], x[5]};
            double k = -0.5 * rho * fm->cd_area_m2 / ld->mass_kg * v3_norm(vr);
            v3_axpy(a, k, vr, a);
        }
    }
    v3_axpy(a, 1.0, ld->a_thrust_gcrs, a);
}

void fdm_orbit_rk4(const struct fdm_force_model *fm, struct fdm_orbit_caches *c,
                   const struct fdm_orbit_load *ld, double t_s, double h, double x[6],
                   const double a0[3], double a_end[3])
{
    double k1v[3], k2v[3], k3v[3], k4v[3], k2r[3], k3r[3], k4r[3], y[6];
    v3_copy(a0, k1v);
    for (int i = 0; i < 3; i++) {
        y[i] = x[i] + 0.5 * h * x[3 + i];
        y[3 + i] = x[3 + i] + 0.5 * h * k1v[i];
    }
    v3_copy(y + 3, k2r);
    fdm_orbit_accel(fm, c, ld, t_s + 0.5 * h, y, k2v, NULL);
    for (int i = 0; i < 3; i++) {
        y[i] = x[i] + 0.5 * h * k2r[i];
        y[3 + i] = x[3 + i] + 0.5 * h * k2v[i];
    }
    v3_copy(y + 3, k3r);
    fdm_orbit_accel(fm, c, ld, t_s + 0.5 * h, y, k3v, NULL);
    for (int i = 0; i < 3; i++) {
        y[i] = x[i] + h * k3r[i];
        y[3 + i] = x[3 + i] + h * k3v[i];
    }
    v3_copy(y + 3, k4r);
    fdm_orbit_accel(fm, c, ld, t_s + h, y, k4v, NULL);
    for (int i = 0; i < 3; i++) {
        x[i] += h / 6.0 * (x[3 + i] + 2.0 * k2r[i] + 2.0 * k3r[i] + k4r[i]);
        x[3 + i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
    }
    fdm_orbit_accel(fm, c, ld, t_s + h, x, a_end, NULL);
}

double fdm_orbit_step_for(const double x[6], double base_s)
{
    double h[3];
    v3_cross(x, x + 3, h);
    double r2 = v3_dot(x, x);
    double w = v3_norm(h) / r2; /* local angular rate */
    double s = base_s;
    if (w > GM_GEO_RATE)
        s = base_s * GM_GEO_RATE / w;
    double ticks = floor(s / 0.01);
    return ticks < 1.0 ? 0.01 : ticks * 0.01;
}

void fdm_orbit_propagate(const struct fdm_force_model *fm, struct fdm_orbit_caches *c,
                         const struct fdm_orbit_load *ld, double *t_s, double x[6], double t_end_s,
                         double base_s)
{
    double a[3];
    fdm_orbit_accel(fm, c, ld, *t_s, x, a, NULL);
    while (*t_s < t_end_s) {
        double h = fdm_orbit_step_for(x, base_s);
        if (*t_s + h > t_end_s)
            h = t_end_s - *t_s;
        fdm_orbit_rk4(fm, c, ld, *t_s, h, x, a, a);
        *t_s += h;
    }
}

/* Mass-property sets, internal momentum changes and the nutation damper (see fdm_mass.h). */
#include "models/fdm/fdm_mass.h"

#include <math.h>
#include <string.h>

#include "models/fdm/fdm_params.h"
#include "models/fdm/fdm_vec.h"

/* -M (r~ r~) = M (|r|^2 E - r r^T): the paper's mass-offset term of H. */
static void add_offset(double i[3][3], double m, const double r[3])
{
    double r2 = v3_dot(r, r);
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            i[a][b] += m * ((a == b ? r2 : 0.0) - r[a] * r[b]);
}

int fdm_mass_model(const struct fdm_params *p, const struct fdm_inertia *in, double mtot,
                   struct fdm_att_model *a)
{
    /* System inertia about the system centre of mass (body at the origin of body axes). */
    memset(a, 0, sizeof(*a));
    a->nwheels = (int)p->n_wheels;
    double mw = 0.0, cm[3] = {0, 0, 0};
    for (int w = 0; w < a->nwheels; w++) {
        mw += p->wheels[w].mass_kg;
        v3_axpy(cm, p->wheels[w].mass_kg, p->wheels[w].position_m, cm);
    }
    double mbody = mtot - mw;
    v3_scale(cm, 1.0 / mtot, cm);
    double ib[3][3] = {
        {in->xx, in->xy, in->xz}, {in->xy, in->yy, in->yz}, {in->xz, in->yz, in->zz}};
    memcpy(a->i_sys, ib, sizeof(ib));
    double rb[3];
    v3_scale(cm, -1.0, rb);
    add_offset(a->i_sys, mbody, rb);
    for (int w = 0; w < a->nwheels; w++) {
        const struct fdm_wheel_params *wp = &p->wheels[w];
        v3_unit(wp->spin_axis, a->axis0_b[w]);
        v3_unit(wp->pivot_axis, a->pivot_b[w]);
        a->js[w] = wp->spin_inertia_kgm2;
        const double *u = a->axis0_b[w];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                a->i_sys[i][j] +=
                    wp->transverse_inertia_kgm2 * ((i == j ? 1.0 : 0.0) - u[i] * u[j]) +
                    wp->spin_inertia_kgm2 * u[i] * u[j];
        double rw[3];
        v3_sub(wp->position_m, cm, rw);
        add_offset(a->i_sys, wp->mass_kg, rw);
    }
    struct fdm_att_geom g;
    double zero[FDM_MAX_WHEELS] = {0};
    return fdm_att_geom(a, zero, &g);
}

void fdm_mass_body(const struct fdm_params *p, int set, double liquid_kg, double akm_kg,
                   struct fdm_inertia *o)
{
    const struct fdm_mass_set *s = &p->mass_sets[set];
    const struct fdm_inertia *i0 = &s->inertia, *il = &s->propellant_inertia, *ia = &s->akm_inertia;
    o->xx = i0->xx + liquid_kg * il->xx + akm_kg * ia->xx;
    o->yy = i0->yy + liquid_kg * il->yy + akm_kg * ia->yy;
    o->zz = i0->zz + liquid_kg * il->zz + akm_kg * ia->zz;
    o->xy = i0->xy + liquid_kg * il->xy + akm_kg * ia->xy;
    o->xz = i0->xz + liquid_kg * il->xz + akm_kg * ia->xz;
    o->yz = i0->yz + liquid_kg * il->yz + akm_kg * ia->yz;
}

void fdm_att_set_momentum(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                          struct fdm_att_state *s, const double h_new[3])
{
    double hw[FDM_MAX_WHEELS], rhs[3];
    for (int w = 0; w < m->nwheels; w++)
        hw[w] = m->js[w] * (v3_dot(g->axis_b[w], s->w_b) + s->ws[w]);
    v3_copy(h_new, rhs);
    for (int w = 0; w < m->nwheels; w++)
        v3_axpy(rhs, -hw[w], g->axis_b[w], rhs);
    m3_mul_v(g->ieff_inv, rhs, s->w_b);
    for (int w = 0; w < m->nwheels; w++)
        s->ws[w] = hw[w] / m->js[w] - v3_dot(g->axis_b[w], s->w_b);
}

void fdm_damper_step(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                     struct fdm_att_state *s, double tau_s, double dt)
{
    double h[3], hu[3], wu[3];
    fdm_att_momentum(m, g, s, h);
    double hn = v3_norm(h), wn = v3_norm(s->w_b);
    if (!(tau_s > 0.0) || hn < 1e-12 || wn < 1e-12)
        return;
    v3_scale(h, 1.0 / hn, hu);
    v3_scale(s->w_b, 1.0 / wn, wu);
    /* The body rate's direction across the momentum direction; the momentum moves the other
     * way (dE = w . dH < 0). */
    double perp[3], hu2[3];
    v3_axpy(wu, -v3_dot(wu, hu), hu, perp);
    v3_axpy(hu, -dt / tau_s, perp, hu2);
    v3_unit(hu2, hu2);
    /* The rotation R (body axes) that takes hu to hu2; the new GCRS->body matrix is R A, so that
     * the inertial momentum A^T h stays where it was. */
    double ax[3];
    v3_cross(hu, hu2, ax);
    double sn = v3_norm(ax), cs = v3_dot(hu, hu2);
    if (sn < 1e-15)
        return;
    v3_scale(ax, 1.0 / sn, ax);
    double r[3][3], a[3][3], ra[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            r[i][j] = cs * (i == j ? 1.0 : 0.0) + (1.0 - cs) * ax[i] * ax[j];
    /* + sin [k]x : R v = v cos + (k x v) sin + k (k.v)(1 - cos) */
    r[0][1] -= sn * ax[2];
    r[0][2] += sn * ax[1];
    r[1][0] += sn * ax[2];
    r[1][2] -= sn * ax[0];
    r[2][0] -= sn * ax[1];
    r[2][1] += sn * ax[0];
    q_to_dcm(s->q, a);
    m3_mul(M3C(r), M3C(a), ra);
    dcm_to_q(M3C(ra), s->q);
    q_normalize(s->q);
    double hnew[3];
    v3_scale(hu2, hn, hnew);
    fdm_att_set_momentum(m, g, s, hnew);
}

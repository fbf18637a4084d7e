/* Rigid body with momentum wheels on pivots: equations of motion and RK4 step. */
#include "models/fdm/fdm_attitude.h"

#include <math.h>
#include <string.h>

#include "models/fdm/fdm_vec.h"

/* Rodrigues rotation of v about unit axis k by angle a. */
static void rotate(const double v[3], const double k[3], double a, double out[3])
{
    double c = cos(a), s = sin(a), kv[3];
    v3_cross(k, v, kv);
    double kd = v3_dot(k, v) * (1.0 - c);
    for (int i = 0; i < 3; i++)
        out[i] = v[i] * c + kv[i] * s + k[i] * kd;
}

int fdm_att_geom(const struct fdm_att_model *m, const double pivot_rad[], struct fdm_att_geom *g)
{
    double ieff[3][3];
    memcpy(ieff, m->i_sys, sizeof(ieff));
    for (int w = 0; w < m->nwheels; w++) {
        g->pivot_rad[w] = pivot_rad[w];
        rotate(m->axis0_b[w], m->pivot_b[w], pivot_rad[w], g->axis_b[w]);
        v3_unit(g->axis_b[w], g->axis_b[w]);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                ieff[i][j] -= m->js[w] * g->axis_b[w][i] * g->axis_b[w][j];
    }
    return m3_inv(M3C(ieff), g->ieff_inv) > 0.0 ? 0 : -1;
}

void fdm_att_momentum(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                      const struct fdm_att_state *s, double h[3])
{
    m3_mul_v(m->i_sys, s->w_b, h);
    for (int w = 0; w < m->nwheels; w++)
        v3_axpy(h, m->js[w] * s->ws[w], g->axis_b[w], h);
}

double fdm_att_energy(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                      const struct fdm_att_state *s)
{
    double iw[3];
    m3_mul_v(m->i_sys, s->w_b, iw);
    double e = 0.5 * v3_dot(s->w_b, iw);
    for (int w = 0; w < m->nwheels; w++)
        e += m->js[w] * s->ws[w] * (v3_dot(g->axis_b[w], s->w_b) + 0.5 * s->ws[w]);
    return e;
}

int fdm_att_set_pivot(const struct fdm_att_model *m, struct fdm_att_geom *g,
                      struct fdm_att_state *s, const double pivot_rad[])
{
    double h[3], hw[FDM_MAX_WHEELS];
    fdm_att_momentum(m, g, s, h);
    for (int w = 0; w < m->nwheels; w++)
        hw[w] = m->js[w] * (v3_dot(g->axis_b[w], s->w_b) + s->ws[w]);
    if (fdm_att_geom(m, pivot_rad, g) != 0)
        return -1;
    double rhs[3];
    v3_copy(h, rhs);
    for (int w = 0; w < m->nwheels; w++)
        v3_axpy(rhs, -hw[w], g->axis_b[w], rhs);
    m3_mul_v(M3C(g->ieff_inv), rhs, s->w_b);
    for (int w = 0; w < m->nwheels; w++)
        s->ws[w] = hw[w] / m->js[w] - v3_dot(g->axis_b[w], s->w_b);
    return 0;
}

struct deriv {
    double dq[4], dw[3], dws[FDM_MAX_WHEELS];
};

static void derivs(const struct fdm_att_model *m, const struct fdm_att_geom *g, const double q[4],
                   const double w[3], const double ws[], const double text[3], const double tm[],
                   struct deriv *d)
{
    double h[3], wxh[3], rhs[3];
    m3_mul_v(m->i_sys, w, h);
    for (int k = 0; k < m->nwheels; k++)
        v3_axpy(h, m->js[k] * ws[k], g->axis_b[k], h);
    v3_cross(w, h, wxh);
    for (int i = 0; i < 3; i++)
        rhs[i] = text[i] - wxh[i];
    for (int k = 0; k < m->nwheels; k++)
        v3_axpy(rhs, -tm[k], g->axis_b[k], rhs);
    m3_mul_v(g->ieff_inv, rhs, d->dw);
    for (int k = 0; k < m->nwheels; k++)
        d->dws[k] = tm[k] / m->js[k] - v3_dot(g->axis_b[k], d->dw);
    /* q' = 1/2 q (x) (0, w): q rotates body vectors into GCRS. */
    d->dq[0] = 0.5 * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]);
    d->dq[1] = 0.5 * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]);
    d->dq[2] = 0.5 * (q[0] * w[1] - q[1] * w[2] + q[3] * w[0]);
    d->dq[3] = 0.5 * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0]);
}

void fdm_att_step(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                  struct fdm_att_state *s, const double text[3], const double tm[], double dt)
{
    struct deriv k[4];
    double q[4], w[3], ws[FDM_MAX_WHEELS];
    static const double c[3] = {0.5, 0.5, 1.0};
    int nw = m->nwheels;
    derivs(m, g, s->q, s->w_b, s->ws, text, tm, &k[0]);
    for (int st = 0; st < 3; st++) {
        double h = c[st] * dt;
        for (int i = 0; i < 4; i++)
            q[i] = s->q[i] + h * k[st].dq[i];
        for (int i = 0; i < 3; i++)
            w[i] = s->w_b[i] + h * k[st].dw[i];
        for (int i = 0; i < nw; i++)
            ws[i] = s->ws[i] + h * k[st].dws[i];
        derivs(m, g, q, w, ws, text, tm, &k[st + 1]);
    }
    double f = dt / 6.0;
    for (int i = 0; i < 4; i++)
        s->q[i] += f * (k[0].dq[i] + 2.0 * k[1].dq[i] + 2.0 * k[2].dq[i] + k[3].dq[i]);
    for (int i = 0; i < 3; i++)
        s->w_b[i] += f * (k[0].dw[i] + 2.0 * k[1].dw[i] + 2.0 * k[2].dw[i] + k[3].dw[i]);
    for (int i = 0; i < nw; i++)
        s->ws[i] += f * (k[0].dws[i] + 2.0 * k[1].dws[i] + 2.0 * k[2].dws[i] + k[3].dws[i]);
    q_normalize(s->q);
}

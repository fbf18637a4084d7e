/* Elements and local frames (see fdm_elements.h). */
#include "models/fdm/fdm_elements.h"

#include <math.h>

#include "models/fdm/fdm_vec.h"

static double wrap2pi(double a)
{
    a = fmod(a, 2.0 * M_PI);
    return a < 0.0 ? a + 2.0 * M_PI : a;
}

void fdm_rv2kep(double gm, const double x[6], struct fdm_kepler *k)
{
    const double *r = x, *v = x + 3;
    double h[3], n[3], e[3], rv;
    v3_cross(r, v, h);
    double rn = v3_norm(r), v2 = v3_dot(v, v), hn = v3_norm(h);
    rv = v3_dot(r, v);
    for (int i = 0; i < 3; i++)
        e[i] = ((v2 - gm / rn) * r[i] - rv * v[i]) / gm;
    n[0] = -h[1];
    n[1] = h[0];
    n[2] = 0.0;
    double nn = v3_norm(n), en = v3_norm(e);
    k->ecc = en;
    k->sma_m = 1.0 / (2.0 / rn - v2 / gm);
    k->inc_rad = acos(h[2] / hn);
    const double eps = 1e-11;
    k->raan_rad = nn > eps * hn ? wrap2pi(atan2(n[1], n[0])) : 0.0;
    /* Reference direction in the orbit plane from which AOP is counted: the node, or x. */
    double p[3], q[3], hu[3];
    v3_scale(h, 1.0 / hn, hu);
    if (nn > eps * hn)
        v3_scale(n, 1.0 / nn, p);
    else {
        p[0] = 1.0;
        p[1] = 0.0;
        p[2] = 0.0;
    }
    v3_cross(hu, p, q);
    double aol = atan2(v3_dot(r, q), v3_dot(r, p)); /* argument of latitude */
    if (en > eps) {
        k->aop_rad = wrap2pi(atan2(v3_dot(e, q), v3_dot(e, p)));
        k->ta_rad = wrap2pi(aol - k->aop_rad);
    } else {
        k->aop_rad = 0.0;
        k->ta_rad = wrap2pi(aol);
    }
}

void fdm_kep2rv(double gm, const struct fdm_kepler *k, double x[6])
{
    double p = k->sma_m * (1.0 - k->ecc * k->ecc);
    double ct = cos(k->ta_rad), st = sin(k->ta_rad);
    double rn = p / (1.0 + k->ecc * ct);
    double rp[3] = {rn * ct, rn * st, 0.0};
    double vk = sqrt(gm / p);
    double vp[3] = {-vk * st, vk * (k->ecc + ct), 0.0};
    double cO = cos(k->raan_rad), sO = sin(k->raan_rad), cw = cos(k->aop_rad), sw = sin(k->aop_rad),
           ci = cos(k->inc_rad), si = sin(k->inc_rad);
    double m[3][3] = {{cO * cw - sO * sw * ci, -cO * sw - sO * cw * ci, sO * si},
                      {sO * cw + cO * sw * ci, -sO * sw + cO * cw * ci, -cO * si},
                      {sw * si, cw * si, ci}};
    m3_mul_v(M3C(m), rp, x);
    m3_mul_v(M3C(m), vp, x + 3);
}

void fdm_lo_frame(const double x[6], double lo[3][3])
{
    double h[3];
    v3_cross(x, x + 3, h);
    for (int i = 0; i < 3; i++) {
        lo[2][i] = -x[i];
        lo[1][i] = -h[i];
    }
    v3_unit(lo[2], lo[2]);
    v3_unit(lo[1], lo[1]);
    v3_cross(lo[1], lo[2], lo[0]);
}

void fdm_rpy(const double gb[3][3], const double lo[3][3], double rpy[3])
{
    /* M = (GCRS->body) (GCRS->LO)^T = LO->body = R1(r) R2(p) R3(y). */
    double m[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m[i][j] = gb[i][0] * lo[j][0] + gb[i][1] * lo[j][1] + gb[i][2] * lo[j][2];
    double s = -m[0][2];
    if (s > 1.0)
        s = 1.0;
    if (s < -1.0)
        s = -1.0;
    rpy[1] = asin(s);
    rpy[0] = atan2(m[1][2], m[2][2]);
    rpy[2] = atan2(m[0][1], m[0][0]);
}

void fdm_rpy_to_dcm(const double rpy[3], const double lo[3][3], double gb[3][3])
{
    double cr = cos(rpy[0]), sr = sin(rpy[0]), cp = cos(rpy[1]), sp = sin(rpy[1]), cy = cos(rpy[2]),
           sy = sin(rpy[2]);
    /* R1(r) R2(p) R3(y) with frame-rotation matrices. */
    double m[3][3] = {{cp * cy, cp * sy, -sp},
                      {sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, sr * cp},
                      {cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp}};
    m3_mul(M3C(m), lo, gb);
}

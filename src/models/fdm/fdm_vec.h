/* Small 3-vector, 3x3-matrix and quaternion helpers for the flight dynamics model. Inline so that
 * the 10 ms attitude step costs no calls. Quaternions are scalar first, Hamilton product. */
#ifndef ARTSS_FDM_VEC_H
#define ARTSS_FDM_VEC_H

#include <math.h>

/* C11 will not pass a double[3][3] where a const double[3][3] is expected; this says it is fine. */
#define M3C(m) ((const double(*)[3])(m))

static inline double v3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double v3_norm(const double a[3])
{
    return sqrt(v3_dot(a, a));
}

static inline void v3_cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

static inline void v3_scale(const double a[3], double s, double out[3])
{
    out[0] = a[0] * s;
    out[1] = a[1] * s;
    out[2] = a[2] * s;
}

/* out = a + s*b */
static inline void v3_axpy(const double a[3], double s, const double b[3], double out[3])
{
    out[0] = a[0] + s * b[0];
    out[1] = a[1] + s * b[1];
    out[2] = a[2] + s * b[2];
}

static inline void v3_sub(const double a[3], const double b[3], double out[3])
{
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}

static inline void v3_copy(const double a[3], double out[3])
{
    out[0] = a[0];
    out[1] = a[1];
    out[2] = a[2];
}

static inline void v3_unit(const double a[3], double out[3])
{
    double n = v3_norm(a);
    v3_scale(a, n > 0.0 ? 1.0 / n : 0.0, out);
}

/* out = M a */
static inline void m3_mul_v_(const double m[3][3], const double a[3], double out[3])
{
    double x = m[0][0] * a[0] + m[0][1] * a[1] + m[0][2] * a[2];
    double y = m[1][0] * a[0] + m[1][1] * a[1] + m[1][2] * a[2];
    double z = m[2][0] * a[0] + m[2][1] * a[1] + m[2][2] * a[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* out = M^T a */
static inline void m3t_mul_v_(const double m[3][3], const double a[3], double out[3])
{
    double x = m[0][0] * a[0] + m[1][0] * a[1] + m[2][0] * a[2];
    double y = m[0][1] * a[0] + m[1][1] * a[1] + m[2][1] * a[2];
    double z = m[0][2] * a[0] + m[1][2] * a[1] + m[2][2] * a[2];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

/* Hamilton product out = a (x) b. */
static inline void q_mul(const double a[4], const double b[4], double out[4])
{
    double w = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    double x = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    double y = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    double z = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
    out[0] = w;
    out[1] = x;
    out[2] = y;
    out[3] = z;
}

static inline void q_normalize(double q[4])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; i++)
        q[i] /= n;
}

/* The direction cosine matrix A (v_body = A v_gcrs) of the GCRS-to-body quaternion q. The
 * quaternion rotates body axes into the inertial frame (v_gcrs = q v_body q*), so A is the
 * transpose of that rotation. */
static inline void q_to_dcm(const double q[4], double a[3][3])
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    a[0][0] = w * w + x * x - y * y - z * z;
    a[0][1] = 2.0 * (x * y + w * z);
    a[0][2] = 2.0 * (x * z - w * y);
    a[1][0] = 2.0 * (x * y - w * z);
    a[1][1] = w * w - x * x + y * y - z * z;
    a[1][2] = 2.0 * (y * z + w * x);
    a[2][0] = 2.0 * (x * z + w * y);
    a[2][1] = 2.0 * (y * z - w * x);
    a[2][2] = w * w - x * x - y * y + z * z;
}

/* Inverse of q_to_dcm (Shepperd's method: picks the largest component for accuracy). */
static inline void dcm_to_q(const double a[3][3], double q[4])
{
    double tr = a[0][0] + a[1][1] + a[2][2];
    if (tr > a[0][0] && tr > a[1][1] && tr > a[2][2]) {
        double s = 2.0 * sqrt(1.0 + tr);
        q[0] = 0.25 * s;
        q[1] = (a[1][2] - a[2][1]) / s;
        q[2] = (a[2][0] - a[0][2]) / s;
        q[3] = (a[0][1] - a[1][0]) / s;
    } else if (a[0][0] > a[1][1] && a[0][0] > a[2][2]) {
        double s = 2.0 * sqrt(1.0 + a[0][0] - a[1][1] - a[2][2]);
        q[0] = (a[1][2] - a[2][1]) / s;
        q[1] = 0.25 * s;
        q[2] = (a[0][1] + a[1][0]) / s;
        q[3] = (a[2][0] + a[0][2]) / s;
    } else if (a[1][1] > a[2][2]) {
        double s = 2.0 * sqrt(1.0 + a[1][1] - a[0][0] - a[2][2]);
        q[0] = (a[2][0] - a[0][2]) / s;
        q[1] = (a[0][1] + a[1][0]) / s;
        q[2] = 0.25 * s;
        q[3] = (a[1][2] + a[2][1]) / s;
    } else {
        double s = 2.0 * sqrt(1.0 + a[2][2] - a[0][0] - a[1][1]);
        q[0] = (a[0][1] - a[1][0]) / s;
        q[1] = (a[2][0] + a[0][2]) / s;
        q[2] = (a[1][2] + a[2][1]) / s;
        q[3] = 0.25 * s;
    }
    if (q[0] < 0.0)
        for (int i = 0; i < 4; i++)
            q[i] = -q[i];
}

static inline void m3_mul_(const double a[3][3], const double b[3][3], double out[3][3])
{
    double t[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            out[i][j] = t[i][j];
}

/* Inverse of a 3x3 matrix by cofactors; returns the determinant (0: singular, out untouched). */
static inline double m3_inv_(const double m[3][3], double out[3][3])
{
    double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    if (det == 0.0)
        return 0.0;
    double id = 1.0 / det;
    out[0][0] = c00 * id;
    out[1][0] = c01 * id;
    out[2][0] = c02 * id;
    out[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * id;
    out[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * id;
    out[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * id;
    out[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * id;
    out[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * id;
    out[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * id;
    return det;
}

#define m3_mul_v(m, a, out)  m3_mul_v_(M3C(m), a, out)
#define m3t_mul_v(m, a, out) m3t_mul_v_(M3C(m), a, out)
#define m3_inv(m, out)       m3_inv_(M3C(m), out)
#define m3_mul(a, b, out)    m3_mul_(M3C(a), M3C(b), out)

#endif

/* Telemetry calibrations, forward and inverse (see tm_calib.h). */
#include "tmtc/tm_calib.h"

#include <math.h>
#include <string.h>

static double poly_eval(const struct tm_calib *c, double x)
{
    double y = 0.0;
    for (int i = c->n - 1; i >= 0; i--)
        y = y * x + c->poly[i];
    return y;
}

static double table_eval(const struct tm_calib *c, double raw)
{
    if (raw <= c->t_raw[0])
        return c->t_eng[0];
    for (int i = 1; i < c->n; i++) {
        if (raw <= c->t_raw[i]) {
            double f = (raw - c->t_raw[i - 1]) / (c->t_raw[i] - c->t_raw[i - 1]);
            return c->t_eng[i - 1] + f * (c->t_eng[i] - c->t_eng[i - 1]);
        }
    }
    return c->t_eng[c->n - 1];
}

double tm_calib_eng(const struct tm_calib *c, int64_t raw)
{
    switch (c->kind) {
    case TM_CAL_POLY:
        return poly_eval(c, (double)raw);
    case TM_CAL_TABLE:
        return table_eval(c, (double)raw);
    case TM_CAL_STATES:
        break;
    }
    return (double)raw;
}

/* Rounds x to the nearest integer inside [lo, hi]; NaN gives lo clamped to 0 when 0 is inside,
 * so an undefined value never produces a random count. */
static int64_t clamp_round(double x, int64_t lo, int64_t hi)
{
    if (isnan(x))
        return lo <= 0 && hi >= 0 ? 0 : lo;
    if (x <= (double)lo)
        return lo;
    if (x >= (double)hi)
        return hi;
    int64_t r = (int64_t)llround(x);
    return r < lo ? lo : (r > hi ? hi : r);
}

/* Inverse of a polynomial that is monotonic over [lo, hi] (checked at load): bisection on the
 * integer counts, then the nearer of the two neighbours. At most 33 evaluations for 32 bits. */
static int64_t poly_inverse(const struct tm_calib *c, double eng, int64_t lo, int64_t hi)
{
    if (c->n == 2)
        return clamp_round((eng - c->poly[0]) / c->poly[1], lo, hi);
    if (isnan(eng))
        return clamp_round(eng, lo, hi);
    bool up = poly_eval(c, (double)hi) >= poly_eval(c, (double)lo);
    int64_t a = lo, b = hi;
    double fa = poly_eval(c, (double)a), fb = poly_eval(c, (double)b);
    if (up ? eng <= fa : eng >= fa)
        return a;
    if (up ? eng >= fb : eng <= fb)
        return b;
    while (b - a > 1) {
        int64_t m = a + (b - a) / 2;
        double fm = poly_eval(c, (double)m);
        if (up ? fm <= eng : fm >= eng)
            a = m, fa = fm;
        else
            b = m, fb = fm;
    }
    return fabs(fa - eng) <= fabs(fb - eng) ? a : b;
}

static double table_inverse(const struct tm_calib *c, double eng)
{
    bool up = c->t_eng[c->n - 1] > c->t_eng[0];
    if (up ? eng <= c->t_eng[0] : eng >= c->t_eng[0])
        return c->t_raw[0];
    for (int i = 1; i < c->n; i++) {
        if (up ? eng <= c->t_eng[i] : eng >= c->t_eng[i]) {
            double f = (eng - c->t_eng[i - 1]) / (c->t_eng[i] - c->t_eng[i - 1]);
            return c->t_raw[i - 1] + f * (c->t_raw[i] - c->t_raw[i - 1]);
        }
    }
    return c->t_raw[c->n - 1];
}

int64_t tm_calib_raw(const struct tm_calib *c, double eng, int64_t raw_min, int64_t raw_max)
{
    switch (c->kind) {
    case TM_CAL_POLY:
        return poly_inverse(c, eng, raw_min, raw_max);
    case TM_CAL_TABLE:
        return isnan(eng) ? clamp_round(eng, raw_min, raw_max)
                          : clamp_round(table_inverse(c, eng), raw_min, raw_max);
    case TM_CAL_STATES:
        break;
    }
    return clamp_round(eng, raw_min, raw_max);
}

double tm_calib_eng_f(const struct tm_calib *c, double raw)
{
    return c->kind == TM_CAL_POLY ? poly_eval(c, raw) : raw;
}

double tm_calib_raw_f(const struct tm_calib *c, double eng)
{
    if (c->kind != TM_CAL_POLY)
        return eng;
    return c->n >= 2 ? (eng - c->poly[0]) / c->poly[1] : eng;
}

const char *tm_calib_state(const struct tm_calib *c, int64_t raw)
{
    if (c->kind != TM_CAL_STATES)
        return NULL;
    for (int i = 0; i < c->n; i++)
        if (c->states[i].raw == raw)
            return c->states[i].name;
    return NULL;
}

double tm_param_eng(const struct tm_param *p, uint32_t bits)
{
    if (p->type == TM_RAW_FLOAT32) {
        float f;
        memcpy(&f, &bits, sizeof(f));
        return tm_calib_eng_f(&p->cal, (double)f);
    }
    int64_t raw = bits;
    if (p->type == TM_RAW_SIGNED && p->bits < 64 && (bits >> (p->bits - 1)) & 1u)
        raw -= (int64_t)1 << p->bits;
    return tm_calib_eng(&p->cal, raw);
}

uint32_t tm_param_raw(const struct tm_param *p, double eng)
{
    if (p->type == TM_RAW_FLOAT32) {
        /* Outside float range the IEEE conversion gives infinity, which is what the sensor
         * electronics of a float channel would also send. */
        float f = (float)tm_calib_raw_f(&p->cal, eng);
        uint32_t bits;
        memcpy(&bits, &f, sizeof(bits));
        return bits;
    }
    int64_t raw = tm_calib_raw(&p->cal, eng, p->raw_min, p->raw_max);
    uint64_t mask = p->bits >= 32 ? 0xFFFFFFFFull : ((1ull << p->bits) - 1u);
    return (uint32_t)((uint64_t)raw & mask);
}

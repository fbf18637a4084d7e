/* Earth sensor assembly (paper IV.1.B): roll and pitch of the Earth centre in body axes, as two
 * pencil-beam bolometers scanning east-west across the Earth measure them, with Gaussian noise,
 * a bias, a quantised output, a linear field of view and validity (Earth in view, no Sun or Moon
 * in the scanned field). Runs at the 250 ms subsystem rate. */
#include "kernel/model_check.h"
#include <erfa.h>
#include <erfam.h>
#include <string.h>

#include "kernel/evlog.h"
#include "kernel/rng.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"
#include "models/fdm/fdm_vec.h"

struct esa_params {
    double noise_deg; /* 1 sigma per axis */
    double bias_roll_deg, bias_pitch_deg;
    double fov_deg;           /* linear range: |roll|, |pitch| above it = Earth not seen */
    double sun_intrusion_deg; /* E/W extent of the scans from the boresight (Earth + margin) */
    double moon_intrusion_deg;
    double resolution_deg; /* output quantum */
    double chord_deg;      /* the two beams scan chords this far north and south */
    double beam_deg;       /* half-width of a beam plus the Sun's or Moon's radius */
    double power_w;        /* electrical draw while on (ESA.POWER, an EPS load) */
};

struct esa_io {
    pool_id nadir[3], sun[3], r[3], q[4], illum;
    pool_id roll, pitch, valid, pitch_valid, earth, sun_intr, moon_intr, on, power;
};

struct esa_state {
    struct rng rng;
    int on;
    double noise_factor;    /* anomaly: noise increase */
    double bias_add_deg[2]; /* anomaly: bias (roll, pitch) */
    int loss_of_earth;      /* anomaly */
    double moon_gcrs_m[3];  /* geocentric Moon, refreshed every MOON_REFRESH_NS */
    int64_t moon_t_ns;
};

/* The geocentric Moon moves 0.09 deg in 10 min: far below any intrusion margin. */
#define MOON_REFRESH_NS (600LL * 1000000000LL)

static const cyaml_schema_field_t esa_fields[] = {
    CYAML_FIELD_FLOAT("noise_deg", CYAML_FLAG_DEFAULT, struct esa_params, noise_deg),
    CYAML_FIELD_FLOAT("bias_roll_deg", CYAML_FLAG_DEFAULT, struct esa_params, bias_roll_deg),
    CYAML_FIELD_FLOAT("bias_pitch_deg", CYAML_FLAG_DEFAULT, struct esa_params, bias_pitch_deg),
    CYAML_FIELD_FLOAT("fov_deg", CYAML_FLAG_DEFAULT, struct esa_params, fov_deg),
    CYAML_FIELD_FLOAT("sun_intrusion_deg", CYAML_FLAG_DEFAULT, struct esa_params,
                      sun_intrusion_deg),
    CYAML_FIELD_FLOAT("moon_intrusion_deg", CYAML_FLAG_DEFAULT, struct esa_params,
                      moon_intrusion_deg),
    CYAML_FIELD_FLOAT("resolution_deg", CYAML_FLAG_DEFAULT, struct esa_params, resolution_deg),
    CYAML_FIELD_FLOAT("chord_deg", CYAML_FLAG_DEFAULT, struct esa_params, chord_deg),
    CYAML_FIELD_FLOAT("beam_deg", CYAML_FLAG_DEFAULT, struct esa_params, beam_deg),
    AOCS_POWER_FIELD("power_w", struct esa_params, power_w),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct esa_params *p = pv;
    if (!aocs_range(p->noise_deg, 0.0, 1.0))
        AOCS_BAD("noise_deg", "must be between 0 and 1 deg");
    if (!aocs_range(p->bias_roll_deg, -1.0, 1.0) || !aocs_range(p->bias_pitch_deg, -1.0, 1.0))
        AOCS_BAD("bias_roll_deg", "biases must be within +-1 deg");
    if (!aocs_range(p->fov_deg, 0.1, 20.0))
        AOCS_BAD("fov_deg", "must be between 0.1 and 20 deg");
    if (!aocs_range(p->sun_intrusion_deg, 0.0, 90.0) ||
        !aocs_range(p->moon_intrusion_deg, 0.0, 90.0))
        AOCS_BAD("sun_intrusion_deg", "intrusion angles must be between 0 and 90 deg");
    if (!aocs_range(p->resolution_deg, 0.0, 0.1))
        AOCS_BAD("resolution_deg", "must be between 0 (none) and 0.1 deg");
    if (!aocs_range(p->chord_deg, 0.0, 8.0) || !aocs_range(p->beam_deg, 0.1, 5.0))
        AOCS_BAD("chord_deg", "chord_deg 0..8 deg (inside the Earth disc), beam_deg 0.1..5 deg");
    if (!aocs_range(p->power_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("power_w", "must be 0 to %g W", AOCS_POWER_W_MAX);
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct esa_io *io = iov;
    (void)pv;
    int rc = aocs_in3(s, io->nadir, "FDM.NADIR_B");
    rc |= aocs_in3(s, io->sun, "FDM.SUN_B");
    rc |= aocs_in3(s, io->r, "FDM.R_ECI");
    rc |= model_in(s, &io->illum, "FDM.ILLUM");
    static const char *const qn[4] = {"FDM.Q0", "FDM.Q1", "FDM.Q2", "FDM.Q3"};
    for (int i = 0; i < 4; i++)
        rc |= model_in(s, &io->q[i], qn[i]);
    rc |= model_out(s, &io->roll, "ESA.ROLL", "deg");
    rc |= model_out(s, &io->pitch, "ESA.PITCH", "deg");
    rc |= model_out(s, &io->valid, "ESA.VALID", "");
    rc |= model_out(s, &io->pitch_valid, "ESA.PITCH_VALID", "");
    rc |= model_out(s, &io->earth, "ESA.EARTH_PRESENT", "");
    rc |= model_out(s, &io->sun_intr, "ESA.SUN_INTRUSION", "");
    rc |= model_out(s, &io->moon_intr, "ESA.MOON_INTRUSION", "");
    rc |= model_out(s, &io->on, "ESA.ON", "");
    rc |= model_out(s, &io->power, "ESA.POWER", "W");
    return rc ? -1 : 0;
}

static void moon_update(struct esa_state *st, const struct model_ctx *ctx)
{
    double d1, d2, pv[2][3];
    simtime_tt(ctx->time, ctx->t_ns, &d1, &d2);
    eraMoon98(d1, d2, pv);
    for (int i = 0; i < 3; i++)
        st->moon_gcrs_m[i] = pv[0][i] * ERFA_DAU;
    st->moon_t_ns = ctx->t_ns;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct esa_state *st = sv;
    (void)pv, (void)iv, (void)iov, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    rng_seed(&st->rng, ctx->seed);
    st->on = 1;
    st->noise_factor = 1.0;
    moon_update(st, ctx);
    return 0;
}

static int blinded(const struct esa_params *p, const double u[3], double extent_deg)
{
    if (u[2] <= cos(extent_deg * AOCS_DEG))
        return 0;
    double ns = asin(aocs_clamp(u[1], -1.0, 1.0)) / AOCS_DEG;
    return (fabs(ns + p->chord_deg) < p->beam_deg ? 1 : 0) |
           (fabs(ns - p->chord_deg) < p->beam_deg ? 2 : 0);
}

static double quantise(double v, double q)
{
    return q > 0.0 ? q * round(v / q) : v;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct esa_state *st = sv;
    const struct esa_params *p = pv;
    const struct esa_io *io = iov;
    struct pool *pool = ctx->pool;
    int64_t t = ctx->t_ns;
    if (ctx->t_ns - st->moon_t_ns >= MOON_REFRESH_NS)
        moon_update(st, ctx);
    double n[3], sun[3];
    aocs_get3(pool, io->nadir, n);
    aocs_get3(pool, io->sun, sun);
    /* LO->body = R1(roll) R2(pitch) R3(yaw) puts nadir at (-sin p, sin r cos p, cos r cos p):
     * the scan geometry gives these two angles and nothing about yaw. */
    double roll = atan2(n[1], n[2]) / AOCS_DEG;
    double pitch = asin(aocs_clamp(-n[0], -1.0, 1.0)) / AOCS_DEG;
    int earth =
        n[2] > 0.0 && fabs(roll) <= p->fov_deg && fabs(pitch) <= p->fov_deg && !st->loss_of_earth;
    /* A body (unit vector u, body axes) blinds the beams whose chord it lies on: within the E/W
     * scan extent of the boresight and within beam_deg of the chord's north/south offset
     * (beam 0 north = -y, beam 1 south = +y). Behind the Earth (eclipse) the Sun is hidden. */
    int lit = pool_get(pool, io->illum) > 0.0;
    double r[3], q[4], a[3][3], d[3], u[3], mb[3];
    aocs_get3(pool, io->r, r);
    for (int i = 0; i < 4; i++)
        q[i] = pool_get(pool, io->q[i]);
    q_to_dcm(q, a);
    for (int i = 0; i < 3; i++)
        d[i] = st->moon_gcrs_m[i] - r[i] * 1e3;
    v3_unit(d, u);
    m3_mul_v(a, u, mb);
    int sun_beams = lit ? blinded(p, sun, p->sun_intrusion_deg) : 0;
    int moon_beams = blinded(p, mb, p->moon_intrusion_deg);
    int beams = sun_beams | moon_beams;
    int sun_in = sun_beams != 0, moon_in = moon_beams != 0;
    /* Roll needs both chords (their lengths differ with roll); pitch comes from either. */
    int valid = st->on && earth && !beams;
    int pitch_ok = st->on && earth && beams != 3;
    double s = p->noise_deg * st->noise_factor;
    double mr = 0.0, mp = 0.0;
    double n0 = rng_gauss(&st->rng), n1 = rng_gauss(&st->rng);
    if (valid)
        mr = quantise(roll + p->bias_roll_deg + st->bias_add_deg[0] + s * n0, p->resolution_deg);
    if (pitch_ok) {
        mp = quantise(pitch + p->bias_pitch_deg + st->bias_add_deg[1] + s * n1, p->resolution_deg);
    }
    pool_put(pool, io->roll, mr, t);
    pool_put(pool, io->pitch, mp, t);
    pool_put(pool, io->valid, valid, t);
    pool_put(pool, io->pitch_valid, pitch_ok, t);
    pool_put(pool, io->earth, st->on && earth, t);
    pool_put(pool, io->sun_intr, st->on && sun_in, t);
    pool_put(pool, io->moon_intr, st->on && moon_in, t);
    pool_put(pool, io->on, st->on, t);
    pool_put(pool, io->power, st->on ? p->power_w : 0.0, t);
}

static const char *const esa_commands[] = {"power"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct esa_state *st = sv;
    (void)pv, (void)iov;
    if (cmd->handler != 0)
        AOCS_WHY("esa has no handler %d", cmd->handler);
    st->on = cmd->value != 0.0;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "esa", NULL, "ESA %s",
                 st->on ? "on" : "off");
    return 0;
}

static const struct model_anomaly_param noise_args[] = {{"factor", "", 5.0, 1.0, 100.0}};
static const struct model_anomaly_param bias_args[] = {{"roll_deg", "deg", 0.1, -2.0, 2.0},
                                                       {"pitch_deg", "deg", 0.0, -2.0, 2.0}};
static const struct model_anomaly esa_anomalies[] = {
    {"noise_increase", "ESA noise multiplied by a factor (detector degradation)", noise_args, 1},
    {"bias", "ESA roll and pitch bias added to the measured angles", bias_args, 2},
    {"loss_of_earth", "ESA loses the Earth (no Earth presence, outputs invalid)", NULL, 0},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct esa_state *st = sv;
    (void)pv;
    switch (index) {
    case 0:
        st->noise_factor = inject ? args[0] : 1.0;
        break;
    case 1:
        st->bias_add_deg[0] = inject ? args[0] : 0.0;
        st->bias_add_deg[1] = inject ? args[1] : 0.0;
        break;
    case 2:
        st->loss_of_earth = inject;
        break;
    default:
        AOCS_WHY("esa has no anomaly %d", index);
    }
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "esa", NULL, "anomaly %s %s",
                 esa_anomalies[index].name, inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct esa_state *st = state;
    MC_REQUIRE(MC_IN(st->on, 0, 1) && MC_IN(st->loss_of_earth, 0, 1), "flags out of range");
    MC_REQUIRE(MC_FINITE(st->noise_factor) && MC_FINITE(st->bias_add_deg) &&
                   MC_FINITE(st->moon_gcrs_m),
               "sensor state not finite");
    (void)params;
    return 0;
}

const struct model_def esa_model = {
    .name = "esa",
    .title = "Earth sensor assembly: roll and pitch to the Earth centre",
    .period_ns = MS_TO_NS(250),
    .params_size = sizeof(struct esa_params),
    .params_fields = esa_fields,
    .check_params = check,
    .state_size = sizeof(struct esa_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct esa_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = esa_commands,
    .ncommands = 1,
    .command = command,
    .anomalies = esa_anomalies,
    .nanomalies = 3,
    .anomaly = anomaly,
};

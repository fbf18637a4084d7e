/* Apogee kick motor (paper IV.1.D): a solid motor fired once in transfer orbit, at an apogee.
 * Thrust follows the motor's thrust-time profile (spacecraft data, linear between points), the
 * mass flow is the nominal thrust over Isp g0, the thrust line is tilted by misalignment_deg from
 * its nominal direction and offset from the centre of mass by lever_m (the misalignment torque
 * the spin must live with). The grain is what the FDM's mass set holds at the start
 * (FDM.AKM_PROPELLANT); the burn ends at the profile's end or when the grain is gone.
 *
 * Firing is gated by apogee pass: the model counts apogee passes from the FDM's true anomaly, and
 * ignition (AKM_FIRE now, or at the time AKM_FIRE_TIME set) needs the motor armed and the current
 * pass at or after the one AKM_APOGEE authorised; an early fire is refused and logged. Every
 * 10 ms (the burn's start and end fall on ticks, as the FDM honours thrust on/off). */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"
#include "models/fdm/fdm_vec.h"

#define G0          9.80665
#define AKM_MAX_PTS 32

struct akm_point {
    double t_s, thrust_n;
};

struct akm_params {
    struct akm_point profile[AKM_MAX_PTS]; /* thrust-time profile from ignition */
    unsigned n_profile;
    double isp_s;
    double direction[3];     /* nominal thrust direction on the spacecraft, body */
    double misalignment_deg; /* tilt of the thrust line ... */
    double misalign_axis[3]; /* ... about this body axis */
    double lever_m[3];       /* thrust line offset from the centre of mass */
    double fire_window_deg;  /* an apogee pass starts this much true anomaly before apogee */
};

struct akm_io {
    pool_id grain_in, ta_in;
    pool_id force[3], torque[3], mdot, state, burnt_out, burn_t, thrust, left, apogees, pass, auth,
        fire_at;
};

enum { AKM_SAFE = 0, AKM_ARMED = 1, AKM_BURNING = 2, AKM_SPENT = 3 };

struct akm_state {
    int state;
    double burn_t_s, left_kg;
    double dir_b[3]; /* unit thrust direction with the misalignment */
    int apogees;     /* apogee passes completed since the start */
    int auth_pass;   /* first pass at which a fire is allowed (0: none authorised) */
    int have_ta;
    double prev_ta_deg;
    double fire_at_s;  /* timed ignition (simulation time), 0: none */
    double isp_factor; /* < 1 with the under-performance anomaly */
    double thrust_n;
};

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t pt_fields[] = {
    CYAML_FIELD_FLOAT("t_s", CYAML_FLAG_DEFAULT, struct akm_point, t_s),
    CYAML_FIELD_FLOAT("thrust_n", CYAML_FLAG_DEFAULT, struct akm_point, thrust_n), CYAML_FIELD_END};
static const cyaml_schema_value_t pt_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct akm_point, pt_fields)};
static const cyaml_schema_field_t akm_fields[] = {
    CYAML_FIELD_SEQUENCE_COUNT("thrust_profile", CYAML_FLAG_DEFAULT, struct akm_params, profile,
                               n_profile, &pt_entry, 2, AKM_MAX_PTS),
    CYAML_FIELD_FLOAT("isp_s", CYAML_FLAG_DEFAULT, struct akm_params, isp_s),
    CYAML_FIELD_SEQUENCE_FIXED("direction", CYAML_FLAG_DEFAULT, struct akm_params, direction,
                               &f64_entry, 3),
    CYAML_FIELD_FLOAT("misalignment_deg", CYAML_FLAG_DEFAULT, struct akm_params, misalignment_deg),
    CYAML_FIELD_SEQUENCE_FIXED("misalign_axis", CYAML_FLAG_DEFAULT, struct akm_params,
                               misalign_axis, &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("lever_m", CYAML_FLAG_DEFAULT, struct akm_params, lever_m,
                               &f64_entry, 3),
    CYAML_FIELD_FLOAT("fire_window_deg", CYAML_FLAG_DEFAULT, struct akm_params, fire_window_deg),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct akm_params *p = pv;
    if (p->profile[0].t_s != 0.0)
        AOCS_BAD("thrust_profile[0].t_s", "the profile starts at ignition, t_s 0");
    for (unsigned i = 0; i < p->n_profile; i++) {
        char f[48];
        snprintf(f, sizeof(f), "thrust_profile[%u]", i);
        if (!aocs_range(p->profile[i].thrust_n, 0.0, 1e6) ||
            !aocs_range(p->profile[i].t_s, 0.0, 1000.0))
            AOCS_BAD(f, "thrust_n 0..1e6 N, t_s 0..1000 s");
        if (i > 0 && !(p->profile[i].t_s > p->profile[i - 1].t_s))
            AOCS_BAD(f, "times must rise");
    }
    if (!aocs_range(p->isp_s, 100.0, 400.0))
        AOCS_BAD("isp_s", "must be 100..400 s");
    if (v3_norm(p->direction) < 1e-6 || v3_norm(p->misalign_axis) < 1e-6)
        AOCS_BAD("direction", "direction and misalign_axis must be non-zero");
    if (!aocs_range(p->misalignment_deg, 0.0, 5.0))
        AOCS_BAD("misalignment_deg", "must be 0..5 deg");
    for (int k = 0; k < 3; k++)
        if (!aocs_range(p->lever_m[k], -1.0, 1.0))
            AOCS_BAD("lever_m", "components within +-1 m");
    if (!aocs_range(p->fire_window_deg, 1.0, 90.0))
        AOCS_BAD("fire_window_deg", "must be 1..90 deg");
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct akm_io *io = iov;
    (void)pv;
    int rc = model_in(s, &io->grain_in, "FDM.AKM_PROPELLANT");
    rc |= model_in(s, &io->ta_in, "FDM.TA");
    rc |= aocs_out3(s, io->force, "AKM.FORCE_B", "N");
    rc |= aocs_out3(s, io->torque, "AKM.TORQUE_B", "N m");
    rc |= model_out(s, &io->mdot, "AKM.MASS_FLOW", "kg/s");
    rc |= model_out(s, &io->state, "AKM.STATE", "");
    rc |= model_out(s, &io->burnt_out, "AKM.BURNT_OUT", "");
    rc |= model_out(s, &io->burn_t, "AKM.BURN_TIME", "s");
    rc |= model_out(s, &io->thrust, "AKM.THRUST", "N");
    rc |= model_out(s, &io->left, "AKM.PROPELLANT", "kg");
    rc |= model_out(s, &io->apogees, "AKM.APOGEE_COUNT", "");
    rc |= model_out(s, &io->pass, "AKM.APOGEE_PASS", "");
    rc |= model_out(s, &io->auth, "AKM.APOGEE_AUTH", "");
    rc |= model_out(s, &io->fire_at, "AKM.FIRE_TIME", "s");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct akm_state *st = sv;
    const struct akm_params *p = pv;
    const struct akm_io *io = iov;
    (void)iv, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    st->left_kg = pool_get(ctx->pool, io->grain_in);
    if (!(st->left_kg > 0.0))
        st->left_kg = 0.0;
    st->state = st->left_kg > 0.0 ? AKM_SAFE : AKM_SPENT;
    st->isp_factor = 1.0;
    /* Rodrigues rotation of the nominal direction by the misalignment about its axis. */
    double d[3], k[3], kxd[3];
    v3_unit(p->direction, d);
    v3_unit(p->misalign_axis, k);
    v3_cross(k, d, kxd);
    double a = p->misalignment_deg * AOCS_DEG, kd = v3_dot(k, d);
    for (int i = 0; i < 3; i++)
        st->dir_b[i] = d[i] * cos(a) + kxd[i] * sin(a) + k[i] * kd * (1 - cos(a));
    return 0;
}

/* The profile's thrust at time t after ignition (0 past its end). */
static double profile_at(const struct akm_params *p, double t)
{
    for (unsigned i = 1; i < p->n_profile; i++)
        if (t < p->profile[i].t_s) {
            const struct akm_point *a = &p->profile[i - 1], *b = &p->profile[i];
            return a->thrust_n + (b->thrust_n - a->thrust_n) * (t - a->t_s) / (b->t_s - a->t_s);
        }
    return 0.0;
}

/* The apogee pass the spacecraft is in: passes completed, plus one inside the window before the
 * next apogee. */
static int current_pass(const struct akm_state *st, const struct akm_params *p)
{
    int in_window =
        st->have_ta && st->prev_ta_deg >= 180.0 - p->fire_window_deg && st->prev_ta_deg < 180.0;
    return st->apogees + in_window;
}

/* Ignition if allowed; otherwise the reason (logged by the caller). */
static int ignite(struct akm_state *st, const struct akm_params *p, const struct model_ctx *ctx,
                  char *why, size_t whylen)
{
    if (st->state == AKM_SPENT)
        AOCS_WHY("the AKM is spent");
    if (st->state != AKM_ARMED)
        AOCS_WHY("the AKM is not armed");
    if (st->auth_pass < 1)
        AOCS_WHY("no apogee pass authorised (AKM_APOGEE)");
    int pass = current_pass(st, p);
    if (pass < st->auth_pass) {
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "akm", NULL,
                     "AKM fire refused: apogee pass %d is before the authorised pass %d", pass,
                     st->auth_pass);
        AOCS_WHY("apogee pass %d is before the authorised pass %d", pass, st->auth_pass);
    }
    st->state = AKM_BURNING;
    st->burn_t_s = 0.0;
    st->fire_at_s = 0.0;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "akm", NULL,
                 "AKM ignition at apogee pass %d", pass);
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct akm_state *st = sv;
    const struct akm_params *p = pv;
    const struct akm_io *io = iov;
    double dt = NS_TO_S(ctx->dt_ns), now = NS_TO_S(ctx->t_ns);
    static const double zero[3] = {0, 0, 0};

    double ta = pool_get(ctx->pool, io->ta_in);
    if (st->have_ta && st->prev_ta_deg < 180.0 && ta >= 180.0 && ta - st->prev_ta_deg < 90.0)
        st->apogees++;
    st->prev_ta_deg = ta;
    st->have_ta = 1;

    if (st->fire_at_s > 0.0 && now >= st->fire_at_s - 1e-9) {
        char why[160];
        if (ignite(st, p, ctx, why, sizeof(why)) != 0) {
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "akm", NULL,
                         "timed AKM fire refused: %s", why);
            st->fire_at_s = 0.0;
        }
    }
    double f_nom = 0.0, mdot = 0.0;
    int burning = st->state == AKM_BURNING;
    if (burning) {
        f_nom = profile_at(p, st->burn_t_s);
        mdot = fmin(f_nom / (p->isp_s * G0), st->left_kg / dt);
        st->burn_t_s += dt;
        st->left_kg = fmax(0.0, st->left_kg - mdot * dt);
        if (st->burn_t_s >= p->profile[p->n_profile - 1].t_s - 1e-9 || st->left_kg <= 0.0) {
            st->state = AKM_SPENT;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "akm", NULL,
                         "AKM burn out after %.2f s, %.1f kg of grain left", st->burn_t_s,
                         st->left_kg);
        }
    }
    /* Thrust from the mass actually burnt this tick (the grain may end inside it), times the
     * Isp factor of an under-performing motor. */
    st->thrust_n = mdot * p->isp_s * G0 * st->isp_factor;
    double f[3], tq[3];
    v3_scale(st->dir_b, st->thrust_n, f);
    v3_cross(p->lever_m, f, tq);
    aocs_put3(ctx->pool, io->force, burning ? f : zero, ctx->t_ns);
    aocs_put3(ctx->pool, io->torque, burning ? tq : zero, ctx->t_ns);
    pool_put(ctx->pool, io->mdot, mdot, ctx->t_ns);
    pool_put(ctx->pool, io->state, st->state, ctx->t_ns);
    /* Burnt out: spent after a burn (a motor spent from the start never burnt out here). */
    pool_put(ctx->pool, io->burnt_out, st->state == AKM_SPENT && st->burn_t_s > 0.0, ctx->t_ns);
    pool_put(ctx->pool, io->burn_t, st->burn_t_s, ctx->t_ns);
    pool_put(ctx->pool, io->thrust, st->thrust_n, ctx->t_ns);
    pool_put(ctx->pool, io->left, st->left_kg, ctx->t_ns);
    pool_put(ctx->pool, io->apogees, st->apogees, ctx->t_ns);
    pool_put(ctx->pool, io->pass, current_pass(st, p), ctx->t_ns);
    pool_put(ctx->pool, io->auth, st->auth_pass, ctx->t_ns);
    pool_put(ctx->pool, io->fire_at, st->fire_at_s, ctx->t_ns);
}

enum { CMD_ARM, CMD_FIRE, CMD_APOGEE, CMD_FIRE_TIME };
static const char *const akm_commands[] = {"arm", "fire", "apogee", "fire_time"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct akm_state *st = sv;
    const struct akm_params *p = pv;
    (void)iov;
    if (st->state == AKM_SPENT)
        AOCS_WHY("the AKM is spent");
    if (st->state == AKM_BURNING)
        AOCS_WHY("the AKM is burning");
    double v = cmd->value;
    switch (cmd->handler) {
    case CMD_ARM:
        st->state = v != 0.0 ? AKM_ARMED : AKM_SAFE;
        if (v == 0.0)
            st->fire_at_s = 0.0; /* safing cancels a timed fire */
        break;
    case CMD_FIRE:
        return ignite(st, p, ctx, why, whylen);
    case CMD_APOGEE:
        if (!(v >= 1.0 && v <= 99.0) || v != floor(v))
            AOCS_WHY("apogee pass %g: 1..99", v);
        st->auth_pass = (int)v;
        break;
    case CMD_FIRE_TIME:
        if (!(v >= 0.0) || (v > 0.0 && v <= NS_TO_S(ctx->t_ns)))
            AOCS_WHY("fire time %g s: 0 cancels, otherwise a future simulation time", v);
        st->fire_at_s = v;
        break;
    default:
        AOCS_WHY("akm has no handler %d", cmd->handler);
    }
    return 0;
}

static const struct model_anomaly_param perf_arg[] = {
    {"isp_factor", "delivered over nominal specific impulse", 0.9, 0.3, 1.0}};
static const struct model_anomaly akm_anomalies[] = {
    {"underperformance", "the motor delivers less impulse per kg of grain (lower apogee boost)",
     perf_arg, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct akm_state *st = sv;
    (void)pv;
    if (index != 0)
        AOCS_WHY("akm has no anomaly %d", index);
    st->isp_factor = inject ? (args ? args[0] : perf_arg[0].def) : 1.0;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "akm", NULL,
                 "anomaly underperformance %s (%.2f)", inject ? "injected" : "cleared",
                 st->isp_factor);
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct akm_state *st = state;
    MC_REQUIRE(st->state >= AKM_SAFE && st->state <= AKM_SPENT, "motor state %d", st->state);
    MC_REQUIRE(st->apogees >= 0 && st->apogees < 100000 && st->auth_pass >= 0 &&
                   st->auth_pass <= 99 && MC_IN(st->have_ta, 0, 1),
               "apogee counters out of range");
    MC_REQUIRE(MC_FINITE(st->burn_t_s) && MC_FINITE(st->left_kg) && st->left_kg >= 0.0 &&
                   MC_FINITE(st->dir_b) && MC_FINITE(st->prev_ta_deg) && MC_FINITE(st->fire_at_s) &&
                   st->fire_at_s >= 0.0 && MC_FINITE(st->isp_factor) && st->isp_factor >= 0.3 &&
                   st->isp_factor <= 1.0 && MC_FINITE(st->thrust_n),
               "burn state not finite");
    (void)params;
    return 0;
}

const struct model_def akm_model = {
    .name = "akm",
    .title = "Apogee kick motor: thrust profile, mass flow, misalignment torque, apogee gating",
    .period_ns = MODEL_TICK_NS,
    .params_size = sizeof(struct akm_params),
    .params_fields = akm_fields,
    .check_params = check,
    .state_size = sizeof(struct akm_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct akm_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = akm_commands,
    .ncommands = 4,
    .command = command,
    .anomalies = akm_anomalies,
    .nanomalies = 1,
    .anomaly = anomaly,
};

/* Momentum wheel assemblies with pivots (paper IV.1.D, eqs. 7 to 10), two wheels. Each wheel's
 * drive electronics close a speed loop on the demand (from the ACE or the ground): summing
 * amplifier V_A = K_A (K_C V_C + V_bias - K_F w) within +-va_limit, power amplifier with current
 * feedback into the motor whose impedance Z falls with speed (eq. 10), back-EMF, viscous and
 * Coulomb friction (eqs. 7, 8). The net torque goes to the FDM's wheel dynamics. The pivot tilts
 * the wheel about roll at pivot_rate_dps to its commanded angle, electrically limited to
 * +-pivot_limit_deg; static trim. Spin-up mode (the LEOP dual-spin turn, docs/leop.md): the
 * ground demand ramps from the wheel's speed to a target at spinup_rate_rpm_s, so the wheel
 * takes up momentum slowly enough for the body to follow. Runs at 250 ms: the closed speed loop's
 * time constant is ~2.3 s (docs/models/aocs.md), so holding the torque for 250 ms changes it by <
 * 11 %. */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"

#define NW 2

struct mwa_params {
    double k_t, k_b, r_ohm, tau_s, a_fb, g_amp, k_a, k_c, k_f, v_bias, va_limit;
    double f_v, t_coulomb;
    double max_rpm;
    double pivot_limit_deg, pivot_rate_dps;
    double spinup_rate_rpm_s; /* ramp of the spin-up mode */
    double power_w;           /* drive electronics of one wheel while on */
    double drive_efficiency;  /* motor electrical power / bus power of the power amplifier */
    unsigned power_on[NW];
    unsigned n_power_on;
};

struct mwa_io {
    pool_id ace_demand, speed[NW];
    pool_id torque[NW], pivot[NW], demand[NW], current[NW], on[NW], source[NW], power[NW];
};

struct mwa_state {
    int on[NW], ground[NW];
    double gnd_demand_rpm[NW];
    double pivot_deg[NW], pivot_target_deg[NW];
    int failed[NW], pivot_stuck[NW];
    double friction_factor[NW];
    int ramp[NW]; /* spin-up mode: the ground demand ramps to ramp_target_rpm */
    double ramp_target_rpm[NW];
};

static const cyaml_schema_value_t u_entry = {CYAML_VALUE_UINT(CYAML_FLAG_DEFAULT, unsigned)};
#define F(n) CYAML_FIELD_FLOAT(#n, CYAML_FLAG_DEFAULT, struct mwa_params, n)
static const cyaml_schema_field_t mwa_fields[] = {
    F(k_t),
    F(k_b),
    F(r_ohm),
    F(tau_s),
    F(a_fb),
    F(g_amp),
    F(k_a),
    F(k_c),
    F(k_f),
    F(v_bias),
    F(va_limit),
    F(f_v),
    F(t_coulomb),
    F(max_rpm),
    F(pivot_limit_deg),
    F(pivot_rate_dps),
    F(spinup_rate_rpm_s),
    AOCS_POWER_FIELD("power_w", struct mwa_params, power_w),
    F(drive_efficiency),
    CYAML_FIELD_SEQUENCE_COUNT("power_on", CYAML_FLAG_DEFAULT, struct mwa_params, power_on,
                               n_power_on, &u_entry, NW, NW),
    CYAML_FIELD_END};
#undef F

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct mwa_params *p = pv;
    if (!aocs_range(p->k_t, 1e-4, 10.0) || !aocs_range(p->k_b, 0.0, 10.0))
        AOCS_BAD("k_t", "k_t 1e-4..10 N m/A, k_b 0..10 V s/rad");
    if (!aocs_range(p->r_ohm, 0.01, 1000.0) || !aocs_range(p->tau_s, 0.0, 1.0))
        AOCS_BAD("r_ohm", "r_ohm 0.01..1000, tau_s 0..1 s");
    if (!aocs_range(p->a_fb, 0.0, 1000.0) || !aocs_range(p->g_amp, 0.0, 1000.0) ||
        !aocs_range(p->k_a, 0.0, 1e5) || !aocs_range(p->k_c, 1e-6, 1e3) ||
        !aocs_range(p->k_f, 1e-6, 10.0))
        AOCS_BAD("k_a", "amplifier gains must be positive and finite (k_c, k_f > 0)");
    if (!aocs_range(p->va_limit, 0.0, 1000.0) || !aocs_range(p->v_bias, -100.0, 100.0))
        AOCS_BAD("va_limit", "va_limit 0..1000 V, v_bias within +-100 V");
    if (!aocs_range(p->f_v, 0.0, 1.0) || !aocs_range(p->t_coulomb, 0.0, 1.0))
        AOCS_BAD("f_v", "friction coefficients 0..1");
    if (!aocs_range(p->max_rpm, 100.0, 20000.0))
        AOCS_BAD("max_rpm", "must be 100..20000 rpm");
    if (!aocs_range(p->pivot_limit_deg, 0.0, 10.0) || !aocs_range(p->pivot_rate_dps, 1e-4, 10.0))
        AOCS_BAD("pivot_limit_deg", "pivot_limit_deg 0..10, pivot_rate_dps 1e-4..10");
    if (!aocs_range(p->spinup_rate_rpm_s, 0.01, 1000.0))
        AOCS_BAD("spinup_rate_rpm_s", "must be 0.01..1000 rpm/s");
    if (!aocs_range(p->power_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("power_w", "must be 0 to %g W", AOCS_POWER_W_MAX);
    if (!aocs_range(p->drive_efficiency, 0.1, 1.0))
        AOCS_BAD("drive_efficiency", "must be 0.1 to 1");
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct mwa_io *io = iov;
    (void)pv;
    int rc = model_in(s, &io->ace_demand, "ACE.WHEEL_DEMAND");
    for (int w = 0; w < NW; w++) {
        char n[32], fs[32];
        snprintf(fs, sizeof(fs), "FDM.MWA%d_SPEED", w + 1);
        rc |= model_in(s, &io->speed[w], fs);
#define OUT(id, what, unit)                                                                        \
    snprintf(n, sizeof(n), "MWA.MWA%d_" what, w + 1);                                              \
    rc |= model_out(s, &io->id[w], n, unit)
        OUT(torque, "TORQUE", "N m");
        OUT(pivot, "PIVOT", "deg");
        OUT(demand, "DEMAND", "rpm");
        OUT(current, "CURRENT", "A");
        OUT(on, "ON", "");
        OUT(source, "SOURCE", "");
        OUT(power, "POWER", "W");
#undef OUT
    }
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct mwa_state *st = sv;
    const struct mwa_params *p = pv;
    (void)iv, (void)iov, (void)ctx, (void)err, (void)errlen;
    memset(st, 0, sizeof(*st));
    for (int w = 0; w < NW; w++) {
        st->on[w] = p->power_on[w] != 0;
        st->friction_factor[w] = 1.0;
    }
    return 0;
}

/* Eqs. 8 to 10 for one wheel at speed w [rad/s] and demand wd [rad/s]: net torque, current. */
static double wheel_torque(const struct mwa_params *p, const struct mwa_state *st, int k, double w,
                           double wd, double *current)
{
    double fr = st->friction_factor[k];
    double friction = fr * (p->f_v * w + (w > 0.0 ? p->t_coulomb : (w < 0.0 ? -p->t_coulomb : 0)));
    *current = 0.0;
    if (!st->on[k] || st->failed[k])
        return -friction;
    double vc = p->k_f * wd / p->k_c; /* the demand as a command voltage */
    double va =
        aocs_clamp(p->k_a * (p->k_c * vc + p->v_bias - p->k_f * w), -p->va_limit, p->va_limit);
    if (fabs(w) >= p->max_rpm * AOCS_RPM && va * w > 0.0)
        va = 0.0; /* overspeed protection: no drive further out */
    double x = 24.0 * fabs(w) * p->tau_s / M_PI;
    double z = x > 1e-9 ? p->r_ohm / (1.0 + x * exp(-1.0 / x - 1.0)) : p->r_ohm;
    /* eq. 10 writes exp(-pi/(24 w tau) - 1) = exp(-1/x - 1) with x = 24 w tau / pi */
    double i = (p->g_amp * va - p->k_b * w) / (z + p->a_fb * p->g_amp);
    *current = i;
    return p->k_t * i - friction;
}

/* Bus power of one wheel [W]: the electronics while on, plus the motor's electrical input
 * I (I R + K_B w) (copper loss and the mechanical power K_B w I) through the power amplifier's
 * efficiency. Braking (I opposing w beyond the copper loss) returns nothing to the bus: the
 * amplifier dissipates it, so the motor term is never negative. */
static double wheel_power(const struct mwa_params *p, const struct mwa_state *st, int k, double w,
                          double i)
{
    if (!st->on[k])
        return 0.0;
    double motor = i * (i * p->r_ohm + p->k_b * w);
    return p->power_w + (motor > 0.0 ? motor / p->drive_efficiency : 0.0);
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct mwa_state *st = sv;
    const struct mwa_params *p = pv;
    const struct mwa_io *io = iov;
    struct pool *pool = ctx->pool;
    double dt = NS_TO_S(ctx->dt_ns);
    double ace = pool_get(pool, io->ace_demand);
    for (int k = 0; k < NW; k++) {
        if (st->ramp[k]) {
            double d = st->ramp_target_rpm[k] - st->gnd_demand_rpm[k],
                   mx = p->spinup_rate_rpm_s * dt;
            st->gnd_demand_rpm[k] += aocs_clamp(d, -mx, mx);
            if (fabs(d) <= mx) {
                st->ramp[k] = 0;
                evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "mwa", NULL,
                             "MWA%d spin-up: demand at %.0f rpm", k + 1, st->ramp_target_rpm[k]);
            }
        }
        double wd_rpm = st->ground[k] ? st->gnd_demand_rpm[k] : ace;
        double cur;
        double w_rad = pool_get(pool, io->speed[k]) * AOCS_RPM;
        double tq = wheel_torque(p, st, k, w_rad, wd_rpm * AOCS_RPM, &cur);
        if (!st->pivot_stuck[k]) {
            double d = st->pivot_target_deg[k] - st->pivot_deg[k], mx = p->pivot_rate_dps * dt;
            st->pivot_deg[k] += aocs_clamp(d, -mx, mx);
        }
        pool_put(pool, io->torque[k], tq, ctx->t_ns);
        pool_put(pool, io->pivot[k], st->pivot_deg[k], ctx->t_ns);
        pool_put(pool, io->demand[k], st->on[k] ? wd_rpm : 0.0, ctx->t_ns);
        pool_put(pool, io->current[k], cur, ctx->t_ns);
        pool_put(pool, io->on[k], st->on[k], ctx->t_ns);
        pool_put(pool, io->source[k], st->ramp[k] ? 2 : st->ground[k], ctx->t_ns);
        pool_put(pool, io->power[k], wheel_power(p, st, k, w_rad, cur), ctx->t_ns);
    }
}

/* Handler index = 2 * function + wheel. */
static const char *const mwa_commands[] = {"power1",      "power2",      "speed_gnd1", "speed_gnd2",
                                           "speed_ace1",  "speed_ace2",  "pivot1",     "pivot2",
                                           "pivot_zero1", "pivot_zero2", "spinup1",    "spinup2"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct mwa_state *st = sv;
    const struct mwa_params *p = pv;
    const struct mwa_io *io = iov;
    if (cmd->handler < 0 || cmd->handler >= 12)
        AOCS_WHY("mwa has no handler %d", cmd->handler);
    int k = cmd->handler % 2;
    double v = cmd->value;
    switch (cmd->handler / 2) {
    case 0:
        st->on[k] = v != 0.0;
        break;
    case 1:
        if (!aocs_range(v, -p->max_rpm, p->max_rpm))
            AOCS_WHY("speed %g rpm beyond +-%g", v, p->max_rpm);
        st->ground[k] = 1;
        st->ramp[k] = 0;
        st->gnd_demand_rpm[k] = v;
        break;
    case 2:
        st->ground[k] = 0;
        st->ramp[k] = 0;
        break;
    case 3:
        if (fabs(v) > p->pivot_limit_deg)
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "mwa", NULL,
                         "MWA%d pivot %.3f deg: electrical limit %.2f deg", k + 1, v,
                         p->pivot_limit_deg);
        st->pivot_target_deg[k] = aocs_clamp(v, -p->pivot_limit_deg, p->pivot_limit_deg);
        break;
    case 4:
        st->pivot_target_deg[k] = 0.0;
        break;
    default:
        if (!aocs_range(v, -p->max_rpm, p->max_rpm))
            AOCS_WHY("speed %g rpm beyond +-%g", v, p->max_rpm);
        if (!st->on[k])
            AOCS_WHY("MWA%d is off", k + 1);
        st->ground[k] = 1;
        st->ramp[k] = 1;
        st->ramp_target_rpm[k] = v;
        st->gnd_demand_rpm[k] = pool_get(ctx->pool, io->speed[k]);
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "mwa", NULL,
                     "MWA%d spin-up: %.0f to %.0f rpm at %g rpm/s", k + 1, st->gnd_demand_rpm[k], v,
                     p->spinup_rate_rpm_s);
        break;
    }
    return 0;
}

static const struct model_anomaly_param wheel_arg[] = {{"wheel", "1 or 2", 1, 1, 2}};
static const struct model_anomaly_param friction_args[] = {{"wheel", "1 or 2", 1, 1, 2},
                                                           {"factor", "", 5.0, 1.0, 100.0}};
static const struct model_anomaly mwa_anomalies[] = {
    {"wheel_failure", "motor drive fails: no drive torque, the wheel runs down on friction",
     wheel_arg, 1},
    {"friction_increase", "bearing friction (viscous and Coulomb) multiplied by factor",
     friction_args, 2},
    {"pivot_stuck", "pivot mechanism stuck at its current angle", wheel_arg, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct mwa_state *st = sv;
    (void)pv;
    int k = args && args[0] > 1.5 ? 1 : 0;
    if (!inject && !args) { /* clear on both wheels */
        for (int w = 0; w < NW; w++) {
            if (index == 0)
                st->failed[w] = 0;
            else if (index == 1)
                st->friction_factor[w] = 1.0;
            else if (index == 2)
                st->pivot_stuck[w] = 0;
        }
        return 0;
    }
    switch (index) {
    case 0:
        st->failed[k] = inject;
        break;
    case 1:
        st->friction_factor[k] = inject ? args[1] : 1.0;
        break;
    case 2:
        st->pivot_stuck[k] = inject;
        break;
    default:
        AOCS_WHY("mwa has no anomaly %d", index);
    }
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "mwa", NULL, "anomaly %s MWA%d %s",
                 mwa_anomalies[index].name, k + 1, inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct mwa_state *st = state;
    MC_REQUIRE(MC_IN(st->on, 0, 1) && MC_IN(st->ground, 0, 1) && MC_IN(st->failed, 0, 1) &&
                   MC_IN(st->pivot_stuck, 0, 1) && MC_IN(st->ramp, 0, 1),
               "wheel flags out of range");
    MC_REQUIRE(MC_FINITE(st->gnd_demand_rpm) && MC_FINITE(st->pivot_deg) &&
                   MC_FINITE(st->pivot_target_deg) && MC_FINITE(st->friction_factor) &&
                   MC_FINITE(st->ramp_target_rpm),
               "wheel state not finite");
    (void)params;
    return 0;
}

const struct model_def mwa_model = {
    .name = "mwa",
    .title = "Momentum wheel assemblies with pivots: drive electronics and motor",
    .period_ns = MS_TO_NS(250),
    .params_size = sizeof(struct mwa_params),
    .params_fields = mwa_fields,
    .check_params = check,
    .state_size = sizeof(struct mwa_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct mwa_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = mwa_commands,
    .ncommands = 12,
    .command = command,
    .anomalies = mwa_anomalies,
    .nanomalies = 3,
    .anomaly = anomaly,
};

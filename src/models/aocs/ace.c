/* Attitude control electronics (paper IV.1.C), operational phase, at the 250 ms subsystem rate.
 *
 * Normal mode: momentum-bias control. Pitch from the ESA through wheel speed demands (PI on the
 * filtered ESA pitch); roll/yaw by magnetic torquing: the roll/yaw torquer is pulse-width
 * modulated with a polarity from the filtered ESA roll, and its skewed dipole gives the yaw torque
 * that damps the roll/yaw (orbit-rate) coupling, so no yaw sensor is needed.
 * Stationkeeping N/S and E/W: auxiliary active control with REA pulses on roll and yaw from the
 * RMA estimates (bias calibrated and ESA-updated as the paper gives), pitch still from the ESA
 * through the wheel; an N/S burn fires the enabled EHT pair through the CPS.
 * Earth acquisition and pitch capture (the end of the LEOP, docs/leop.md): the wheel demand held
 * while the body turns slowly about pitch until the ESA sees the Earth; then the pitch loop
 * alone captures it, and once the pitch stays within capture_deg for capture_s the ACE hands
 * over to normal mode by itself. No Earth within acq_timeout_s is reported (the search goes on).
 * Outputs are actuator commands; the actuators act on them on their next step. */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"

#define ESA_AVG_N   32 /* 8 s of 250 ms samples */
#define OMEGA_ORBIT 7.2921159e-5
#define MAX_SELECT  4

struct ace_params {
    double pitch_kp;       /* wheel rad/s per rad of pitch */
    double pitch_ki;       /* wheel rad/s per rad s */
    double pitch_filter_s; /* first-order filter on the ESA pitch */
    double wheel_min_rpm, wheel_max_rpm;
    double roll_filter_s;    /* filter on the ESA roll for magnetic torquing */
    double ryt_gain_per_deg; /* PWM duty per degree of filtered roll (signed: design sign) */
    double ryt_pwm_period_s;
    double nutation_gain_s; /* seconds of band-passed ESA roll rate added to the roll (0: none) */
    double sk_kp_nm_rad, sk_kd_nms_rad, sk_ki_nm_rads; /* roll/yaw PID in stationkeeping */
    double rea_torque_nm; /* torque of one selected REA set about its axis (table value) */
    unsigned rea_roll_pos[MAX_SELECT], rea_roll_neg[MAX_SELECT];
    unsigned rea_yaw_pos[MAX_SELECT], rea_yaw_neg[MAX_SELECT];
    unsigned n_rp, n_rn, n_yp, n_yn;
    double cal_window_s; /* 8 s */
    double nutation_period_s;
    unsigned default_interval_s;   /* ESA update of the roll gyro, at ACE switch-on */
    double acq_confirm_s;          /* Earth seen this long: acquired */
    double acq_timeout_s;          /* no Earth for this long: acquisition failure reported */
    double capture_deg, capture_s; /* pitch within capture_deg for capture_s: normal mode */
    double power_w;                /* electrical draw while on (ACE.POWER, an EPS load) */
};

struct ace_io {
    pool_id esa_roll, esa_pitch, esa_valid, esa_pitch_valid, rma_rate[2], rma_ready[2], wheel_speed;
    pool_id on, mode, wheel_demand, ryt_cmd, rea_on[CPS_NUM_REA], eht_cmd, roll_est, yaw_est,
        bias[2], cal_state, interval, esa_avg, burn_left, pitch_int, acq_state, acq_time, power;
};

/* ACE.ACQ_STATE */
enum { ACQ_NONE = 0, ACQ_SEARCHING = 1, ACQ_CAPTURING = 2, ACQ_DONE = 3, ACQ_FAILED = 4 };

enum { CAL_IDLE = 0, CAL_RUNNING = 1, CAL_DONE = 2 };

struct ace_state {
    int on, mode;
    double pitch_f, pitch_int, wheel_ref_rads, demand_rads;
    double roll_f;
    double nut_bp, nut_lp, nut_bp_pwm; /* nutation band-pass of the ESA roll; bp at the last duty */
    double pwm_phase_s, pwm_duty;
    double esa_ring[ESA_AVG_N];
    double esa_sum;
    int esa_n, esa_i;
    /* RMA bias calibration and estimates (deg, deg/s). */
    int cal;
    double cal_t_s, cal_sum[2][2]; /* [window][axis] */
    double bias_dps[2];
    double est_deg[2];
    unsigned interval_s;
    double since_update_s;
    double imp_acc[2]; /* REA impulse accumulators, roll and yaw [N m s] */
    double sk_int[2];  /* integral of the roll and yaw estimates [rad s] */
    int eht_pair;      /* 1 odd, 2 even */
    double burn_left_s;
    int acq;                                  /* ACQ_* */
    double acq_t_s, acq_seen_s, capture_in_s; /* time searching, Earth seen, pitch captured */
};

static const cyaml_schema_value_t u_entry = {CYAML_VALUE_UINT(CYAML_FLAG_DEFAULT, unsigned)};
static const cyaml_schema_field_t ace_fields[] = {
    CYAML_FIELD_FLOAT("pitch_kp", CYAML_FLAG_DEFAULT, struct ace_params, pitch_kp),
    CYAML_FIELD_FLOAT("pitch_ki", CYAML_FLAG_DEFAULT, struct ace_params, pitch_ki),
    CYAML_FIELD_FLOAT("pitch_filter_s", CYAML_FLAG_DEFAULT, struct ace_params, pitch_filter_s),
    CYAML_FIELD_FLOAT("wheel_min_rpm", CYAML_FLAG_DEFAULT, struct ace_params, wheel_min_rpm),
    CYAML_FIELD_FLOAT("wheel_max_rpm", CYAML_FLAG_DEFAULT, struct ace_params, wheel_max_rpm),
    CYAML_FIELD_FLOAT("roll_filter_s", CYAML_FLAG_DEFAULT, struct ace_params, roll_filter_s),
    CYAML_FIELD_FLOAT("ryt_gain_per_deg", CYAML_FLAG_DEFAULT, struct ace_params, ryt_gain_per_deg),
    CYAML_FIELD_FLOAT("ryt_pwm_period_s", CYAML_FLAG_DEFAULT, struct ace_params, ryt_pwm_period_s),
    CYAML_FIELD_FLOAT("sk_kp_nm_rad", CYAML_FLAG_DEFAULT, struct ace_params, sk_kp_nm_rad),
    CYAML_FIELD_FLOAT("sk_kd_nms_rad", CYAML_FLAG_DEFAULT, struct ace_params, sk_kd_nms_rad),
    CYAML_FIELD_FLOAT("sk_ki_nm_rads", CYAML_FLAG_DEFAULT, struct ace_params, sk_ki_nm_rads),
    CYAML_FIELD_FLOAT("rea_torque_nm", CYAML_FLAG_DEFAULT, struct ace_params, rea_torque_nm),
    CYAML_FIELD_SEQUENCE_COUNT("rea_roll_pos", CYAML_FLAG_DEFAULT, struct ace_params, rea_roll_pos,
                               n_rp, &u_entry, 1, MAX_SELECT),
    CYAML_FIELD_SEQUENCE_COUNT("rea_roll_neg", CYAML_FLAG_DEFAULT, struct ace_params, rea_roll_neg,
                               n_rn, &u_entry, 1, MAX_SELECT),
    CYAML_FIELD_SEQUENCE_COUNT("rea_yaw_pos", CYAML_FLAG_DEFAULT, struct ace_params, rea_yaw_pos,
                               n_yp, &u_entry, 1, MAX_SELECT),
    CYAML_FIELD_SEQUENCE_COUNT("rea_yaw_neg", CYAML_FLAG_DEFAULT, struct ace_params, rea_yaw_neg,
                               n_yn, &u_entry, 1, MAX_SELECT),
    CYAML_FIELD_FLOAT("nutation_gain_s", CYAML_FLAG_OPTIONAL, struct ace_params, nutation_gain_s),
    CYAML_FIELD_FLOAT("cal_window_s", CYAML_FLAG_DEFAULT, struct ace_params, cal_window_s),
    CYAML_FIELD_FLOAT("nutation_period_s", CYAML_FLAG_DEFAULT, struct ace_params,
                      nutation_period_s),
    CYAML_FIELD_UINT("default_interval_s", CYAML_FLAG_DEFAULT, struct ace_params,
                     default_interval_s),
    CYAML_FIELD_FLOAT("acq_confirm_s", CYAML_FLAG_DEFAULT, struct ace_params, acq_confirm_s),
    CYAML_FIELD_FLOAT("acq_timeout_s", CYAML_FLAG_DEFAULT, struct ace_params, acq_timeout_s),
    CYAML_FIELD_FLOAT("capture_deg", CYAML_FLAG_DEFAULT, struct ace_params, capture_deg),
    CYAML_FIELD_FLOAT("capture_s", CYAML_FLAG_DEFAULT, struct ace_params, capture_s),
    AOCS_POWER_FIELD("power_w", struct ace_params, power_w),
    CYAML_FIELD_END};

static int valid_interval(unsigned s)
{
    return s == 64 || s == 128 || s == 256 || s == 8192;
}

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct ace_params *p = pv;
    if (!aocs_range(p->pitch_kp, 0.0, 1e4) || !aocs_range(p->pitch_ki, 0.0, 1e3))
        AOCS_BAD("pitch_kp", "pitch_kp 0..1e4, pitch_ki 0..1e3");
    if (!aocs_range(p->pitch_filter_s, 0.0, 600.0) || !aocs_range(p->roll_filter_s, 0.0, 3600.0))
        AOCS_BAD("pitch_filter_s", "filters must be 0..600 s (pitch) and 0..3600 s (roll)");
    if (!(p->wheel_min_rpm < p->wheel_max_rpm) || !aocs_range(p->wheel_max_rpm, 0.0, 20000.0))
        AOCS_BAD("wheel_min_rpm", "needs wheel_min_rpm < wheel_max_rpm <= 20000");
    if (!aocs_range(p->ryt_gain_per_deg, -1e4, 1e4) || !aocs_range(p->ryt_pwm_period_s, 0.5, 600.0))
        AOCS_BAD("ryt_pwm_period_s", "must be 0.5..600 s (gain within +-1e4)");
    if (!aocs_range(p->nutation_gain_s, 0.0, 3600.0))
        AOCS_BAD("nutation_gain_s", "must be 0..3600 s");
    if (!aocs_range(p->sk_kp_nm_rad, 0.0, 1e5) || !aocs_range(p->sk_kd_nms_rad, 0.0, 1e6) ||
        !aocs_range(p->sk_ki_nm_rads, 0.0, 1e4))
        AOCS_BAD("sk_kp_nm_rad", "stationkeeping gains must be non-negative and finite");
    if (!aocs_range(p->rea_torque_nm, 1e-3, 1e3))
        AOCS_BAD("rea_torque_nm", "must be 0.001..1000 N m");
    const unsigned *sel[4] = {p->rea_roll_pos, p->rea_roll_neg, p->rea_yaw_pos, p->rea_yaw_neg};
    const unsigned ns[4] = {p->n_rp, p->n_rn, p->n_yp, p->n_yn};
    for (int k = 0; k < 4; k++)
        for (unsigned i = 0; i < ns[k]; i++)
            if (sel[k][i] < 1 || sel[k][i] > CPS_NUM_REA)
                AOCS_BAD("rea_roll_pos", "REA numbers must be 1..%d", CPS_NUM_REA);
    if (!aocs_range(p->cal_window_s, 0.25, 60.0) || !aocs_range(p->nutation_period_s, 1.0, 3600.0))
        AOCS_BAD("cal_window_s", "cal_window_s 0.25..60 s, nutation_period_s 1..3600 s");
    if (!valid_interval(p->default_interval_s))
        AOCS_BAD("default_interval_s", "must be 64, 128, 256 or 8192 s");
    if (!aocs_range(p->acq_confirm_s, 0.0, 600.0) || !aocs_range(p->acq_timeout_s, 1.0, 1e6))
        AOCS_BAD("acq_timeout_s", "acq_confirm_s 0..600 s, acq_timeout_s 1..1e6 s");
    if (!aocs_range(p->capture_deg, 0.001, 2.5) || !aocs_range(p->capture_s, 0.0, 3600.0))
        AOCS_BAD("capture_deg", "capture_deg 0.001..2.5 deg, capture_s 0..3600 s");
    if (!aocs_range(p->power_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("power_w", "must be 0 to %g W", AOCS_POWER_W_MAX);
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct ace_io *io = iov;
    (void)pv;
    int rc = model_in(s, &io->esa_roll, "ESA.ROLL");
    rc |= model_in(s, &io->esa_pitch, "ESA.PITCH");
    rc |= model_in(s, &io->esa_valid, "ESA.VALID");
    rc |= model_in(s, &io->esa_pitch_valid, "ESA.PITCH_VALID");
    rc |= model_in(s, &io->rma_rate[0], "RMA.ROLL_RATE");
    rc |= model_in(s, &io->rma_rate[1], "RMA.YAW_RATE");
    rc |= model_in(s, &io->rma_ready[0], "RMA.ROLL_READY");
    rc |= model_in(s, &io->rma_ready[1], "RMA.YAW_READY");
    rc |= model_in(s, &io->wheel_speed, "FDM.MWA1_SPEED");
    rc |= model_out(s, &io->on, "ACE.ON", "");
    rc |= model_out(s, &io->mode, "ACE.MODE", "");
    rc |= model_out(s, &io->wheel_demand, "ACE.WHEEL_DEMAND", "rpm");
    rc |= model_out(s, &io->ryt_cmd, "ACE.RYT_CMD", "");
    for (int i = 0; i < CPS_NUM_REA; i++) {
        char n[32];
        snprintf(n, sizeof(n), "ACE.REA%d_ON", i + 1);
        rc |= model_out(s, &io->rea_on[i], n, "s");
    }
    rc |= model_out(s, &io->eht_cmd, "ACE.EHT_CMD", "");
    rc |= model_out(s, &io->roll_est, "ACE.ROLL_EST", "deg");
    rc |= model_out(s, &io->yaw_est, "ACE.YAW_EST", "deg");
    rc |= model_out(s, &io->bias[0], "ACE.ROLL_BIAS", "deg/h");
    rc |= model_out(s, &io->bias[1], "ACE.YAW_BIAS", "deg/h");
    rc |= model_out(s, &io->cal_state, "ACE.CAL_STATE", "");
    rc |= model_out(s, &io->interval, "ACE.UPD_INTERVAL", "s");
    rc |= model_out(s, &io->esa_avg, "ACE.ESA_ROLL_AVG", "deg");
    rc |= model_out(s, &io->burn_left, "ACE.BURN_LEFT", "s");
    rc |= model_out(s, &io->pitch_int, "ACE.PITCH_INT", "deg s");
    rc |= model_out(s, &io->acq_state, "ACE.ACQ_STATE", "");
    rc |= model_out(s, &io->acq_time, "ACE.ACQ_TIME", "s");
    rc |= model_out(s, &io->power, "ACE.POWER", "W");
    return rc ? -1 : 0;
}

/* Switch-on defaults (paper): normal mode, update interval 256 s, no calibration, demand at the
 * measured wheel speed so that switching on does not kick the wheel. */
static void switch_on(struct ace_state *st, const struct ace_params *p, double wheel_rpm)
{
    memset(st, 0, sizeof(*st));
    st->on = 1;
    st->mode = ACE_MODE_NORMAL;
    st->interval_s = p->default_interval_s;
    st->wheel_ref_rads = st->demand_rads = wheel_rpm * AOCS_RPM;
    st->eht_pair = 1;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    const struct ace_io *io = iov;
    (void)iv, (void)err, (void)errlen;
    switch_on(sv, pv, pool_get(ctx->pool, io->wheel_speed));
    return 0;
}

static double lowpass(double y, double x, double tau, double dt)
{
    return tau > 0.0 ? y + (x - y) * (dt / (tau + dt)) : x;
}

/* A band-pass of the ESA roll centred on the nutation frequency (state-variable filter, Q = 1):
 * it passes the nutation with no phase shift and rejects the ESA noise above it and the slow
 * roll/yaw alignment below it (gain 0.003 at the 5.3 h period). */
static void nutation_filter(struct ace_state *st, const struct ace_params *p, double roll,
                            double dt)
{
    double w = 2.0 * M_PI / p->nutation_period_s;
    double hp = roll - st->nut_lp - st->nut_bp;
    st->nut_bp += w * dt * hp;
    st->nut_lp += w * dt * st->nut_bp;
}

static void esa_average(struct ace_state *st, double roll)
{
    if (st->esa_n == ESA_AVG_N)
        st->esa_sum -= st->esa_ring[st->esa_i];
    else
        st->esa_n++;
    st->esa_ring[st->esa_i] = roll;
    st->esa_sum += roll;
    st->esa_i = (st->esa_i + 1) % ESA_AVG_N;
}

/* Two windows of cal_window_s, the second starting half a nutation period after the first; the
 * bias is the mean of their average rates. Then roll from the 8 s ESA average, yaw zero. */
static void calibrate(struct ace_state *st, const struct ace_params *p, const double rate[2],
                      double dt, const struct model_ctx *ctx)
{
    double t0 = st->cal_t_s, t1 = st->cal_t_s + dt;
    st->cal_t_s = t1;
    double starts[2] = {0.0, 0.5 * p->nutation_period_s};
    for (int w = 0; w < 2; w++)
        if (t0 >= starts[w] - 1e-9 && t1 <= starts[w] + p->cal_window_s + 1e-9)
            for (int k = 0; k < 2; k++)
                st->cal_sum[w][k] += rate[k] * dt;
    if (t1 >= starts[1] + p->cal_window_s - 1e-9) {
        for (int k = 0; k < 2; k++)
            st->bias_dps[k] = 0.5 * (st->cal_sum[0][k] + st->cal_sum[1][k]) / p->cal_window_s;
        st->est_deg[0] = st->esa_n ? st->esa_sum / st->esa_n : 0.0;
        st->est_deg[1] = 0.0;
        st->since_update_s = 0.0;
        st->cal = CAL_DONE;
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "ace", NULL,
                     "RMA calibration done: bias roll %.4f yaw %.4f deg/h, roll %.4f deg",
                     st->bias_dps[0] * 3600.0, st->bias_dps[1] * 3600.0, st->est_deg[0]);
    }
}

/* Sigma-delta pulse selection: impulse demanded accumulates; a pulse (whole 10 ms ticks, at most
 * this step) fires once it reaches the minimum impulse bit. */
static void rea_axis(struct ace_state *st, const struct ace_params *p, int k, double torque,
                     double dt, double on[CPS_NUM_REA])
{
    const double bit = 0.01;
    st->imp_acc[k] += torque * dt;
    double t_on = fabs(st->imp_acc[k]) / p->rea_torque_nm;
    if (t_on < bit)
        return;
    t_on = fmin(floor(t_on / bit) * bit, dt);
    int pos = st->imp_acc[k] > 0.0;
    st->imp_acc[k] -= (pos ? 1.0 : -1.0) * t_on * p->rea_torque_nm;
    const unsigned *sel = k == 0 ? (pos ? p->rea_roll_pos : p->rea_roll_neg)
                                 : (pos ? p->rea_yaw_pos : p->rea_yaw_neg);
    unsigned n = k == 0 ? (pos ? p->n_rp : p->n_rn) : (pos ? p->n_yp : p->n_yn);
    for (unsigned i = 0; i < n; i++)
        on[sel[i] - 1] = fmax(on[sel[i] - 1], t_on);
}

/* Earth acquisition and pitch capture, one 250 ms step after the pitch loop. */
static void acquire(struct ace_state *st, const struct ace_params *p, int earth, double pitch_deg,
                    double dt, const struct model_ctx *ctx)
{
    st->acq_t_s += dt;
    if (st->mode == ACE_MODE_EARTH_ACQ) {
        st->acq_seen_s = earth ? st->acq_seen_s + dt : 0.0;
        if (st->acq_seen_s >= p->acq_confirm_s - 1e-9) {
            /* The pitch loop starts from the measured pitch (no filter lag) and the wheel
             * speed held, with no integral. */
            st->mode = ACE_MODE_PITCH_CAPTURE;
            st->acq = ACQ_CAPTURING;
            st->pitch_f = pitch_deg * AOCS_DEG;
            st->pitch_int = 0.0;
            st->wheel_ref_rads = st->demand_rads;
            st->capture_in_s = 0.0;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "ace", NULL,
                         "Earth acquired after %.0f s at pitch %.2f deg: pitch capture",
                         st->acq_t_s, pitch_deg);
        } else if (st->acq != ACQ_FAILED && st->acq_t_s >= p->acq_timeout_s) {
            st->acq = ACQ_FAILED;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "ace", NULL,
                         "Earth acquisition failed: no Earth in %.0f s (still searching)",
                         st->acq_t_s);
        }
        return;
    }
    if (!earth) {
        st->mode = ACE_MODE_EARTH_ACQ;
        st->acq = ACQ_SEARCHING;
        st->acq_seen_s = 0.0;
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "ace", NULL,
                     "Earth lost during pitch capture: searching again");
        return;
    }
    st->capture_in_s = fabs(st->pitch_f) < p->capture_deg * AOCS_DEG ? st->capture_in_s + dt : 0.0;
    if (st->capture_in_s >= p->capture_s - 1e-9) {
        st->mode = ACE_MODE_NORMAL;
        st->acq = ACQ_DONE;
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "ace", NULL,
                     "pitch captured (%.3f deg): handover to normal mode after %.0f s",
                     st->pitch_f / AOCS_DEG, st->acq_t_s);
    }
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct ace_state *st = sv;
    const struct ace_params *p = pv;
    const struct ace_io *io = iov;
    struct pool *pool = ctx->pool;
    int64_t t = ctx->t_ns;
    double dt = NS_TO_S(ctx->dt_ns);
    double on[CPS_NUM_REA] = {0};
    int ryt = 0, eht = 0;
    if (st->on) {
        int esa_ok = pool_get(pool, io->esa_valid) > 0.5;
        double er = pool_get(pool, io->esa_roll), ep = pool_get(pool, io->esa_pitch);
        int pitch_ok = pool_get(pool, io->esa_pitch_valid) > 0.5;
        if (esa_ok) {
            esa_average(st, er);
            st->roll_f = lowpass(st->roll_f, er, p->roll_filter_s, dt);
            nutation_filter(st, p, er, dt);
        }
        /* Pitch: PI through the wheel speed demand; held while the ESA has no pitch, and while
         * the Earth is being searched for. */
        if (pitch_ok && st->mode != ACE_MODE_EARTH_ACQ) {
            st->pitch_f = lowpass(st->pitch_f, ep * AOCS_DEG, p->pitch_filter_s, dt);
            double d = st->wheel_ref_rads - p->pitch_kp * st->pitch_f -
                       p->pitch_ki * (st->pitch_int + st->pitch_f * dt);
            double lo = p->wheel_min_rpm * AOCS_RPM, hi = p->wheel_max_rpm * AOCS_RPM;
            /* Anti-windup: the integral stops while the demand is at a limit. */
            if (d > lo && d < hi)
                st->pitch_int += st->pitch_f * dt;
            st->demand_rads = aocs_clamp(d, lo, hi);
        }
        double rate[2] = {pool_get(pool, io->rma_rate[0]), pool_get(pool, io->rma_rate[1])};
        int rma_ok =
            pool_get(pool, io->rma_ready[0]) > 0.5 && pool_get(pool, io->rma_ready[1]) > 0.5;
        if (st->cal == CAL_RUNNING && rma_ok)
            calibrate(st, p, rate, dt, ctx);
        if (st->cal == CAL_DONE && rma_ok) {
            /* Bias-corrected rates with the orbit-rate kinematic coupling of a nadir-pointing
             * body: roll' = g_x + w0 yaw, yaw' = g_z - w0 roll. */
            double w0 = OMEGA_ORBIT / AOCS_DEG;
            double rr = rate[0] - st->bias_dps[0] + w0 * st->est_deg[1] * AOCS_DEG;
            double yr = rate[1] - st->bias_dps[1] - w0 * st->est_deg[0] * AOCS_DEG;
            st->est_deg[0] += rr * dt;
            st->est_deg[1] += yr * dt;
            st->since_update_s += dt;
            if (st->since_update_s >= (double)st->interval_s - 1e-9 && st->esa_n == ESA_AVG_N) {
                double avg = st->esa_sum / st->esa_n;
                st->bias_dps[0] += (st->est_deg[0] - avg) / st->since_update_s;
                st->est_deg[0] = avg;
                st->since_update_s = 0.0;
            }
            if (st->mode == ACE_MODE_SK_NS || st->mode == ACE_MODE_SK_EW) {
                /* The integral takes up the EHT pair's steady disturbance torque (~0.02 N m),
                 * which a PD alone would leave as a 0.1 deg offset. */
                for (int k = 0; k < 2; k++)
                    st->sk_int[k] += st->est_deg[k] * AOCS_DEG * dt;
                double tr = -p->sk_kp_nm_rad * st->est_deg[0] * AOCS_DEG -
                            p->sk_kd_nms_rad * rr * AOCS_DEG - p->sk_ki_nm_rads * st->sk_int[0];
                double ty = -p->sk_kp_nm_rad * st->est_deg[1] * AOCS_DEG -
                            p->sk_kd_nms_rad * yr * AOCS_DEG - p->sk_ki_nm_rads * st->sk_int[1];
                rea_axis(st, p, 0, tr, dt, on);
                rea_axis(st, p, 1, ty, dt, on);
            }
        }
        if (st->mode == ACE_MODE_NORMAL) {
            /* Roll/yaw: PWM of the torquer, duty set once per period from the filtered roll, plus
             * the nutation's roll rate (the band-pass's change over the period): a roll torque
             * against the roll rate takes energy out of the nutation, which the filtered-roll
             * loop alone pumps (docs/models/aocs.md). */
            if (st->pwm_phase_s <= 1e-9) {
                double nut_rate = (st->nut_bp - st->nut_bp_pwm) / p->ryt_pwm_period_s;
                st->nut_bp_pwm = st->nut_bp;
                double u = st->roll_f + p->nutation_gain_s * nut_rate;
                st->pwm_duty = esa_ok ? aocs_clamp(p->ryt_gain_per_deg * u, -1.0, 1.0) : 0.0;
            }
            if (st->pwm_phase_s < fabs(st->pwm_duty) * p->ryt_pwm_period_s - 1e-9)
                ryt = st->pwm_duty > 0.0 ? 1 : -1;
            st->pwm_phase_s += dt;
            if (st->pwm_phase_s >= p->ryt_pwm_period_s - 1e-9)
                st->pwm_phase_s = 0.0;
        }
        if (st->mode == ACE_MODE_EARTH_ACQ || st->mode == ACE_MODE_PITCH_CAPTURE)
            acquire(st, p, esa_ok && pitch_ok, ep, dt, ctx);
        if (st->burn_left_s > 0.0) {
            eht = st->mode == ACE_MODE_SK_NS ? st->eht_pair : 0;
            st->burn_left_s = fmax(0.0, st->burn_left_s - dt);
            if (st->burn_left_s <= 0.0)
                evlog_add_sc(ctx->log, ctx->sc, t, EV_INFO, "ace", NULL, "N/S burn complete");
        }
    }
    pool_put(pool, io->on, st->on, t);
    pool_put(pool, io->power, st->on ? p->power_w : 0.0, t);
    pool_put(pool, io->mode, st->mode, t);
    pool_put(pool, io->wheel_demand, st->demand_rads / AOCS_RPM, t);
    pool_put(pool, io->ryt_cmd, ryt, t);
    for (int i = 0; i < CPS_NUM_REA; i++)
        pool_put(pool, io->rea_on[i], on[i], t);
    pool_put(pool, io->eht_cmd, eht, t);
    pool_put(pool, io->roll_est, st->est_deg[0], t);
    pool_put(pool, io->yaw_est, st->est_deg[1], t);
    pool_put(pool, io->bias[0], st->bias_dps[0] * 3600.0, t);
    pool_put(pool, io->bias[1], st->bias_dps[1] * 3600.0, t);
    pool_put(pool, io->cal_state, st->cal, t);
    pool_put(pool, io->interval, st->interval_s, t);
    pool_put(pool, io->esa_avg, st->esa_n ? st->esa_sum / st->esa_n : 0.0, t);
    pool_put(pool, io->burn_left, st->burn_left_s, t);
    pool_put(pool, io->pitch_int, st->pitch_int / AOCS_DEG, t);
    pool_put(pool, io->acq_state, st->acq, t);
    pool_put(pool, io->acq_time, st->acq_t_s, t);
}

static const char *const ace_commands[] = {"power",    "mode",     "cal_start",
                                           "interval", "eht_pair", "ns_burn"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct ace_state *st = sv;
    const struct ace_params *p = pv;
    const struct ace_io *io = iov;
    double v = cmd->value;
    if (cmd->handler != 0 && !st->on)
        AOCS_WHY("ACE is off");
    switch (cmd->handler) {
    case 0:
        if (v != 0.0 && !st->on)
            switch_on(st, p, pool_get(ctx->pool, io->wheel_speed));
        else if (v == 0.0)
            st->on = 0;
        break;
    case 1:
        if (v != ACE_MODE_NORMAL && v != ACE_MODE_SK_NS && v != ACE_MODE_SK_EW &&
            v != ACE_MODE_EARTH_ACQ)
            AOCS_WHY("mode %g: 0 normal, 1 stationkeeping N/S, 2 stationkeeping E/W, 3 Earth "
                     "acquisition (pitch capture follows by itself)",
                     v);
        if (v == ACE_MODE_EARTH_ACQ) {
            /* Hold the wheel at its speed now; the search starts. */
            st->mode = ACE_MODE_EARTH_ACQ;
            st->acq = ACQ_SEARCHING;
            st->acq_t_s = st->acq_seen_s = st->capture_in_s = 0.0;
            st->wheel_ref_rads = st->demand_rads = pool_get(ctx->pool, io->wheel_speed) * AOCS_RPM;
            st->burn_left_s = 0.0;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "ace", NULL,
                         "Earth acquisition: wheel held at %.1f rpm", st->demand_rads / AOCS_RPM);
            break;
        }
        if (v != ACE_MODE_NORMAL && st->cal != CAL_DONE)
            AOCS_WHY("stationkeeping needs a completed RMA calibration (ACE_CAL_START)");
        st->mode = (int)v;
        st->acq = ACQ_NONE;
        st->imp_acc[0] = st->imp_acc[1] = 0.0;
        st->sk_int[0] = st->sk_int[1] = 0.0;
        if (st->mode == ACE_MODE_NORMAL)
            st->burn_left_s = 0.0;
        break;
    case 2:
        if (pool_get(ctx->pool, io->rma_ready[0]) < 0.5 ||
            pool_get(ctx->pool, io->rma_ready[1]) < 0.5)
            AOCS_WHY("both RMAs must be on and warmed up");
        st->cal = CAL_RUNNING;
        st->cal_t_s = 0.0;
        memset(st->cal_sum, 0, sizeof(st->cal_sum));
        break;
    case 3:
        if (!(v >= 0.0 && v <= 8192.0) || v != floor(v) || !valid_interval((unsigned)v))
            AOCS_WHY("interval %g s: 64, 128, 256 or 8192", v);
        st->interval_s = (unsigned)v;
        break;
    case 4:
        if (v != 1.0 && v != 2.0)
            AOCS_WHY("EHT pair %g: 1 odd (17/19), 2 even (18/20)", v);
        st->eht_pair = (int)v;
        break;
    case 5:
        if (st->mode != ACE_MODE_SK_NS && v > 0.0)
            AOCS_WHY("an N/S burn needs stationkeeping N/S mode");
        st->burn_left_s = fmax(0.0, v);
        break;
    default:
        AOCS_WHY("ace has no handler %d", cmd->handler);
    }
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct ace_state *st = state;
    MC_REQUIRE(MC_IN(st->on, 0, 1) && st->mode >= ACE_MODE_NORMAL &&
                   st->mode <= ACE_MODE_PITCH_CAPTURE && st->acq >= ACQ_NONE &&
                   st->acq <= ACQ_FAILED && st->cal >= CAL_IDLE && st->cal <= CAL_DONE &&
                   st->eht_pair >= 0 && st->eht_pair <= 2,
               "mode, calibration or EHT pair out of range");
    MC_REQUIRE(st->esa_n >= 0 && st->esa_n <= ESA_AVG_N && st->esa_i >= 0 && st->esa_i < ESA_AVG_N,
               "earth sensor average indices out of range");
    MC_REQUIRE(
        MC_FINITE(st->pitch_f) && MC_FINITE(st->pitch_int) && MC_FINITE(st->wheel_ref_rads) &&
            MC_FINITE(st->demand_rads) && MC_FINITE(st->roll_f) && MC_FINITE(st->nut_bp) &&
            MC_FINITE(st->nut_lp) && MC_FINITE(st->nut_bp_pwm) && MC_FINITE(st->pwm_phase_s) &&
            MC_FINITE(st->pwm_duty) && MC_FINITE(st->esa_ring) && MC_FINITE(st->esa_sum) &&
            MC_FINITE(st->cal_t_s) && MC_FINITE(st->cal_sum) && MC_FINITE(st->bias_dps) &&
            MC_FINITE(st->est_deg) && MC_FINITE(st->since_update_s) && MC_FINITE(st->imp_acc) &&
            MC_FINITE(st->sk_int) && MC_FINITE(st->burn_left_s) && MC_FINITE(st->acq_t_s) &&
            MC_FINITE(st->acq_seen_s) && MC_FINITE(st->capture_in_s),
        "control state not finite");
    (void)params;
    return 0;
}

const struct model_def ace_model = {
    .name = "ace",
    .title = "Attitude control electronics: normal, stationkeeping, Earth acquisition modes",
    .period_ns = MS_TO_NS(250),
    .params_size = sizeof(struct ace_params),
    .params_fields = ace_fields,
    .check_params = check,
    .state_size = sizeof(struct ace_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct ace_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = ace_commands,
    .ncommands = 6,
    .command = command,
};

/* Horizon sensor assembly (paper IV.1.B): two bolometer telescopes fixed in the spinning body,
 * at cone angles from the spin axis, rotated 45 deg about it from each other. As the body spins
 * each scans a cone and sees the Earth (to the CO2-layer horizon) along a chord; the outputs are
 * the Earth-in and Earth-out times after the sun pulse of the SSA slit, found in closed form from
 * the geometry of this step (the Earth and Sun directions change little within one spin).
 * Runs at 250 ms. */
#include "kernel/model_check.h"
#include <string.h>

#include "kernel/evlog.h"
#include "models/aocs/aocs_models.h"
#include "models/aocs/aocs_util.h"
#include "models/fdm/fdm_vec.h"

struct hsa_params {
    double spin_axis[3], ref_axis[3];
    double cone_deg[2], azimuth_deg[2];
    double slit_azimuth_deg; /* the SSA slit whose pulse the times are counted from */
    double horizon_km;       /* Earth radius to the 14-16 um horizon */
    double power_w;          /* both telescopes and electronics: the HSA has no power switch */
};

struct hsa_io {
    pool_id nadir[3], sun[3], r[3], w[3];
    pool_id t_in[2], t_out[2], earth[2], power;
};

struct hsa_state {
    int failed[2];
};

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_field_t hsa_fields[] = {
    CYAML_FIELD_SEQUENCE_FIXED("spin_axis", CYAML_FLAG_DEFAULT, struct hsa_params, spin_axis,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("ref_axis", CYAML_FLAG_DEFAULT, struct hsa_params, ref_axis,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("cone_deg", CYAML_FLAG_DEFAULT, struct hsa_params, cone_deg,
                               &f64_entry, 2),
    CYAML_FIELD_SEQUENCE_FIXED("azimuth_deg", CYAML_FLAG_DEFAULT, struct hsa_params, azimuth_deg,
                               &f64_entry, 2),
    CYAML_FIELD_FLOAT("slit_azimuth_deg", CYAML_FLAG_DEFAULT, struct hsa_params, slit_azimuth_deg),
    CYAML_FIELD_FLOAT("horizon_km", CYAML_FLAG_DEFAULT, struct hsa_params, horizon_km),
    AOCS_POWER_FIELD("power_w", struct hsa_params, power_w),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct hsa_params *p = pv;
    double s[3], r[3];
    v3_unit(p->spin_axis, s);
    v3_unit(p->ref_axis, r);
    if (v3_norm(p->spin_axis) < 1e-6 || fabs(v3_dot(s, r)) > 1e-3 || v3_norm(p->ref_axis) < 1e-6)
        AOCS_BAD("ref_axis", "spin_axis and ref_axis must be non-zero and perpendicular");
    for (int k = 0; k < 2; k++)
        if (!aocs_range(p->cone_deg[k], 1.0, 179.0))
            AOCS_BAD("cone_deg", "cone angles must be 1..179 deg");
    if (!aocs_range(p->horizon_km, 6378.0, 6500.0))
        AOCS_BAD("horizon_km", "must be 6378..6500 km");
    if (!aocs_range(p->power_w, 0.0, AOCS_POWER_W_MAX))
        AOCS_BAD("power_w", "must be 0 to %g W", AOCS_POWER_W_MAX);
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct hsa_io *io = iov;
    (void)pv;
    int rc = aocs_in3(s, io->nadir, "FDM.NADIR_B");
    rc |= aocs_in3(s, io->sun, "FDM.SUN_B");
    rc |= aocs_in3(s, io->r, "FDM.R_ECI");
    rc |= aocs_in3(s, io->w, "FDM.W_B");
    rc |= model_out(s, &io->t_in[0], "HSA.T1_IN", "s");
    rc |= model_out(s, &io->t_out[0], "HSA.T1_OUT", "s");
    rc |= model_out(s, &io->t_in[1], "HSA.T2_IN", "s");
    rc |= model_out(s, &io->t_out[1], "HSA.T2_OUT", "s");
    rc |= model_out(s, &io->earth[0], "HSA.EARTH1", "");
    rc |= model_out(s, &io->earth[1], "HSA.EARTH2", "");
    rc |= model_out(s, &io->power, "HSA.POWER", "W");
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    (void)pv, (void)iv, (void)iov, (void)ctx, (void)err, (void)errlen;
    memset(sv, 0, sizeof(struct hsa_state));
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct hsa_state *st = sv;
    const struct hsa_params *p = pv;
    const struct hsa_io *io = iov;
    struct pool *pool = ctx->pool;
    double n[3], u[3], r[3], w[3], s[3], e1[3], e2[3];
    pool_put(pool, io->power, p->power_w, ctx->t_ns);
    aocs_get3(pool, io->nadir, n);
    aocs_get3(pool, io->sun, u);
    aocs_get3(pool, io->r, r);
    aocs_get3(pool, io->w, w);
    v3_unit(p->spin_axis, s);
    v3_unit(p->ref_axis, e1);
    v3_cross(s, e1, e2);
    double rate = v3_dot(w, s) * AOCS_DEG; /* rad/s about the spin axis */
    double rho = asin(aocs_clamp(p->horizon_km / v3_norm(r), -1.0, 1.0));
    double ns = v3_dot(n, s), n1 = v3_dot(n, e1), n2 = v3_dot(n, e2);
    double np = sqrt(n1 * n1 + n2 * n2);
    double az_n = atan2(n2, n1), az_s = atan2(v3_dot(u, e2), v3_dot(u, e1));
    for (int k = 0; k < 2; k++) {
        double g = p->cone_deg[k] * AOCS_DEG, phi = p->azimuth_deg[k] * AOCS_DEG;
        /* Seen while cos g ns + sin g np cos(az_n - phi) >= cos rho: |az_n - phi| <= d. */
        double c = np > 1e-9 ? (cos(rho) - cos(g) * ns) / (sin(g) * np) : 2.0;
        int seen = !st->failed[k] && fabs(rate) > 1e-3 && c < 1.0;
        double tin = 0.0, tout = 0.0;
        if (seen) {
            double d = c <= -1.0 ? M_PI : acos(c);
            double period = 2.0 * M_PI / fabs(rate);
            /* Azimuths fall at the spin rate in body axes. At the pulse the Sun is at the slit,
             * the Earth at slit + (az_n - az_s); it enters the telescope at phi + d. */
            double sgn = rate > 0.0 ? 1.0 : -1.0;
            double lead = sgn * (p->slit_azimuth_deg * AOCS_DEG + (az_n - az_s) - phi - sgn * d);
            tin = fmod(fmod(lead, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI) / fabs(rate);
            tout = tin + 2.0 * d / fabs(rate);
            if (tout >= period)
                tout -= period;
        }
        pool_put(pool, io->t_in[k], tin, ctx->t_ns);
        pool_put(pool, io->t_out[k], tout, ctx->t_ns);
        pool_put(pool, io->earth[k], seen, ctx->t_ns);
    }
}

static const struct model_anomaly_param tel_arg[] = {{"telescope", "1 or 2", 1, 1, 2}};
static const struct model_anomaly hsa_anomalies[] = {
    {"telescope_failure", "bolometer telescope gives no Earth pulses", tel_arg, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct hsa_state *st = sv;
    (void)pv;
    if (index != 0)
        AOCS_WHY("hsa has no anomaly %d", index);
    if (!inject && !args)
        st->failed[0] = st->failed[1] = 0;
    else
        st->failed[args && args[0] > 1.5 ? 1 : 0] = inject;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "hsa", NULL,
                 "anomaly telescope_failure %s", inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct hsa_state *st = state;
    MC_REQUIRE(MC_IN(st->failed, 0, 1), "head failure flags out of range");
    (void)params;
    return 0;
}

const struct model_def hsa_model = {
    .name = "hsa",
    .title = "Horizon sensor assembly: Earth chord times after the sun pulse",
    .period_ns = MS_TO_NS(250),
    .params_size = sizeof(struct hsa_params),
    .params_fields = hsa_fields,
    .check_params = check,
    .state_size = sizeof(struct hsa_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct hsa_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .anomalies = hsa_anomalies,
    .nanomalies = 1,
    .anomaly = anomaly,
};

/* The EPS as a kernel model: every 2 s it computes the solar array output from the Sun geometry
 * the FDM publishes, sums the loads the other models declare, chooses the operating mode of the
 * charge regulator and power supply electronics, and integrates the battery charge. */
#include "kernel/model_check.h"
#include "models/eps/eps_model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kernel/evlog.h"
#include "models/eps/eps_sun.h"

#define DEG         (M_PI / 180.0)
#define SUN_REFRESH 3600.0 /* s: the Sun distance changes by < 2e-5 AU in an hour */

static const char *const mode_names[] = {"DISCHARGE", "CHARGE", "TRICKLE",
                                         "EHT",       "RECOND", "PULLUP"};

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct eps_io *io = iov;
    const struct eps_params *p = pv;
    int rc = 0;
    static const char *const sb[3] = {"FDM.SUN_B_X", "FDM.SUN_B_Y", "FDM.SUN_B_Z"};
    rc |= model_in(s, &io->illum, "FDM.ILLUM");
    for (int i = 0; i < 3; i++)
        rc |= model_in(s, &io->sun_b[i], sb[i]);
    io->sa_temp = io->batt_temp = io->eht_fire = io->eht_power = -1;
    if (p->array.temp_input[0])
        rc |= model_in(s, &io->sa_temp, p->array.temp_input);
    if (p->battery.temp_input[0])
        rc |= model_in(s, &io->batt_temp, p->battery.temp_input);
    for (unsigned i = 0; i < p->n_loads; i++)
        rc |= model_in(s, &io->loads[i], p->loads[i]);
    if (p->eht_firing_input[0])
        rc |= model_in(s, &io->eht_fire, p->eht_firing_input);
    if (p->eht_power_input[0])
        rc |= model_in(s, &io->eht_power, p->eht_power_input);

    rc |= model_out(s, &io->mode, "EPS.MODE", "");
    rc |= model_out(s, &io->sa_current, "EPS.SA.CURRENT", "A");
    rc |= model_out(s, &io->sa_power, "EPS.SA.POWER", "W");
    rc |= model_out(s, &io->sa_angle, "EPS.SA.DRIVE_ANGLE", "deg");
    rc |= model_out(s, &io->sa_cos, "EPS.SA.COS_INCIDENCE", "");
    rc |= model_out(s, &io->sa_deployed, "EPS.SA.DEPLOYED", "");
    rc |= model_out(s, &io->sa_track, "EPS.SA.DRIVE_TRACK", "");
    rc |= model_out(s, &io->sa_strings, "EPS.SA.STRINGS", "");
    rc |= model_out(s, &io->batt_v, "EPS.BATT.VOLTAGE", "V");
    rc |= model_out(s, &io->batt_i, "EPS.BATT.CURRENT", "A");
    rc |= model_out(s, &io->batt_soc, "EPS.BATT.SOC", "");
    rc |= model_out(s, &io->batt_dod, "EPS.BATT.DOD", "");
    rc |= model_out(s, &io->batt_dod_last, "EPS.BATT.DOD_LAST", "");
    rc |= model_out(s, &io->batt_temp_out, "EPS.BATT.TEMP", "degC");
    rc |= model_out(s, &io->batt_heat, "EPS.BATT.HEAT", "W");
    rc |= model_out(s, &io->batt_cells, "EPS.BATT.CELLS", "");
    rc |= model_out(s, &io->bus_v, "EPS.BUS.VOLTAGE", "V");
    rc |= model_out(s, &io->bus_load, "EPS.BUS.LOAD", "W");
    rc |= model_out(s, &io->bus_i, "EPS.BUS.CURRENT", "A");
    rc |= model_out(s, &io->shunt, "EPS.SHUNT.POWER", "W");
    rc |= model_out(s, &io->undervolt, "EPS.BUS.UNDERVOLT", "");
    rc |= model_out(s, &io->eht_mode_cmd, "EPS.EHT.ENABLED", "");
    rc |= model_out(s, &io->sun_dist, "EPS.SUN_DISTANCE", "AU");
    for (unsigned k = 0; k < p->shed.n_groups; k++) {
        char n[POOL_NAME_MAX + 8];
        snprintf(n, sizeof(n), "EPS.SHED.%s", p->shed.groups[k].name);
        rc |= model_out(s, &io->shed[k], n, "");
    }
    rc |= model_out(s, &io->shed_mask, "EPS.SHED.MASK", "");
    rc |= model_out(s, &io->shed_count, "EPS.SHED.COUNT", "");
    rc |= model_out(s, &io->soc_min, "EPS.BATT.SOC_MIN", "");
    rc |= model_out(s, &io->uv_count, "EPS.BUS.UV_COUNT", "");
    /* Owned here so a test or the AOCS can raise it before an EHT input is configured. */
    rc |= model_out(s, &io->eht_demand, "EPS.EHT.DEMAND", "");
    return rc ? -1 : 0;
}

static double get(const struct pool *p, pool_id id, double dflt)
{
    return id >= 0 ? pool_get(p, id) : dflt;
}

/* Two unit vectors spanning the plane normal to the drive axis: the array normal is
 * cos(a) e1 + sin(a) e2 at drive angle a. */
static void drive_basis(const double ax[3], double e1[3], double e2[3])
{
    double r[3] = {0, 0, 1};
    if (fabs(ax[2]) > 0.9) {
        r[0] = 1;
        r[2] = 0;
    }
    double d = r[0] * ax[0] + r[1] * ax[1] + r[2] * ax[2];
    double n = 0;
    for (int i = 0; i < 3; i++) {
        e1[i] = r[i] - d * ax[i];
        n += e1[i] * e1[i];
    }
    for (int i = 0; i < 3; i++)
        e1[i] /= sqrt(n);
    e2[0] = ax[1] * e1[2] - ax[2] * e1[1];
    e2[1] = ax[2] * e1[0] - ax[0] * e1[2];
    e2[2] = ax[0] * e1[1] - ax[1] * e1[0];
}

static void battery_v(struct eps_state *st, const struct eps_params *p, double t_c)
{
    const struct eps_battery_params *b = &p->battery;
    double cells = (double)(b->cells - st->cells_shorted);
    st->batt_v = cells * (eps_ocv(b, st->soc) + b->temp_coeff_v_per_c * (t_c - b->ref_temp_c) +
                          st->batt_i * b->resistance_ohm_per_cell);
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct eps_state *st = sv;
    const struct eps_params *p = pv;
    const struct eps_init *in = iv;
    const struct eps_io *io = iov;
    memset(st, 0, sizeof(*st));
    if (in->soc < 0.0 || in->soc > 1.0) {
        snprintf(err, errlen, "initial.eps.soc: %g is outside 0..1", in->soc);
        return -1;
    }
    st->soc = in->soc > 0.0 ? in->soc : 1.0;
    st->deployed = !in->stowed;
    st->sada_track = !in->sada_hold;
    st->soc_min = st->soc;
    st->mode = st->soc >= p->battery.full_soc ? EPS_TRICKLE : EPS_CHARGE;
    st->sun_t_s = -1e30;
    /* The drive starts on the Sun (the FDM, earlier in the registry, has published it). */
    double sb[3], e1[3], e2[3];
    for (int i = 0; i < 3; i++)
        sb[i] = pool_get(ctx->pool, io->sun_b[i]);
    drive_basis(p->array.drive_axis, e1, e2);
    st->sada_rad = atan2(sb[0] * e2[0] + sb[1] * e2[1] + sb[2] * e2[2],
                         sb[0] * e1[0] + sb[1] * e1[1] + sb[2] * e1[2]);
    battery_v(st, p, p->battery.nominal_temp_c);
    st->bus_v = p->bus_voltage_v;
    pool_put(ctx->pool, io->eht_demand, 0.0, ctx->t_ns);
    /* Nothing shed at start: published now so that the models on the shed lines (which may run
     * before the EPS's first step) read a valid 0. */
    for (unsigned k = 0; k < p->shed.n_groups; k++)
        pool_put(ctx->pool, io->shed[k], 0.0, ctx->t_ns);
    pool_put(ctx->pool, io->shed_mask, 0.0, ctx->t_ns);
    pool_put(ctx->pool, io->shed_count, 0.0, ctx->t_ns);
    return 0;
}

/* Solar array current available [A] at the regulated bus, and its incidence cosine. */
static double array_current(struct eps_state *st, const struct eps_params *p,
                            const struct eps_io *io, const struct pool *pool, double dt,
                            double *cosi)
{
    const struct eps_array_params *a = &p->array;
    double s[3];
    for (int i = 0; i < 3; i++)
        s[i] = pool_get(pool, io->sun_b[i]);
    double illum = get(pool, io->illum, 1.0);
    double c;
    if (st->deployed) {
        double e1[3], e2[3];
        drive_basis(a->drive_axis, e1, e2);
        double x = s[0] * e1[0] + s[1] * e1[1] + s[2] * e1[2];
        double y = s[0] * e2[0] + s[1] * e2[1] + s[2] * e2[2];
        if (st->sada_track) {
            double err = remainder(atan2(y, x) - st->sada_rad, 2.0 * M_PI);
            double lim = a->drive_rate_dps * DEG * dt;
            st->sada_rad += err > lim ? lim : (err < -lim ? -lim : err);
            st->sada_rad = remainder(st->sada_rad, 2.0 * M_PI);
        }
        c = cos(st->sada_rad) * x + sin(st->sada_rad) * y;
    } else {
        /* Stowed: only the outer panels of the folded wings see the Sun, each from its front;
         * as the equivalent incidence over the whole array (the string count below). */
        c = eps_stowed_cos(a, s);
    }
    if (c < 0.0)
        c = 0.0;
    *cosi = c;
    double t_c = get(pool, io->sa_temp, a->nominal_temp_c);
    double tf = 1.0 + a->temp_coeff_per_c * (t_c - a->ref_temp_c);
    double deg = pow(1.0 - a->degradation_per_year, a->years_in_orbit);
    unsigned live = a->strings > st->strings_lost ? a->strings - st->strings_lost : 0;
    double i =
        (double)live * a->string_current_a * c * illum * tf * deg / (st->sun_au * st->sun_au);
    return i > 0.0 ? i : 0.0;
}

static void set_mode(struct eps_state *st, int mode, const struct model_ctx *ctx)
{
    if (mode == st->mode)
        return;
    if (st->mode == EPS_DISCHARGE && mode != EPS_DISCHARGE) {
        st->dod_last = st->dod_max;
        st->dod_max = 0.0;
    }
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "eps", NULL, "power mode %s -> %s",
                 mode_names[st->mode], mode_names[mode]);
    st->mode = mode;
}

/* Undervoltage protection of the PCU: a group whose threshold the bus stays below for
 * confirm_s is shed (its line opened: the models on it read EPS.SHED.<name> and switch their
 * units off); it stays shed until EPS_SHED_RESTORE, which the bus must be back above the
 * group's restore_v for (docs/models/eps.md, "Undervoltage load shedding"). */
static void shed_step(struct eps_state *st, const struct eps_params *p, double bus_v, double dt,
                      const struct model_ctx *ctx)
{
    for (unsigned k = 0; k < p->shed.n_groups; k++) {
        const struct eps_shed_group *g = &p->shed.groups[k];
        if (st->shed[k])
            continue;
        st->below_s[k] = bus_v < g->below_v ? st->below_s[k] + dt : 0.0;
        if (st->below_s[k] > 0.0 && st->below_s[k] >= p->shed.confirm_s) {
            st->shed[k] = true;
            st->below_s[k] = 0.0;
            st->shed_count += 1.0;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "eps", NULL,
                         "undervoltage: bus %.2f V below %.2f V for %g s, %s shed", bus_v,
                         g->below_v, p->shed.confirm_s, g->name);
        }
    }
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct eps_state *st = sv;
    const struct eps_params *p = pv;
    const struct eps_io *io = iov;
    const struct eps_battery_params *b = &p->battery;
    struct pool *pool = ctx->pool;
    double dt = NS_TO_S(ctx->dt_ns), t_s = NS_TO_S(ctx->t_ns);
    if (t_s - st->sun_t_s >= SUN_REFRESH) {
        st->sun_au = eps_sun_distance_au(ctx->time, ctx->t_ns);
        st->sun_t_s = t_s;
    }
    double cosi;
    double i_sa = array_current(st, p, io, pool, dt, &cosi);
    double vreg = p->bus_voltage_v;
    double p_sa = i_sa * vreg;
    double load = p->base_load_w;
    for (unsigned k = 0; k < p->n_loads; k++)
        load += pool_get(pool, io->loads[k]);
    double t_b = get(pool, io->batt_temp, b->nominal_temp_c);
    double vb = st->batt_v > 1.0 ? st->batt_v : 1.0; /* last step's voltage sets the current */
    bool firing = get(pool, io->eht_fire, 0.0) > 0.5 || pool_get(pool, io->eht_demand) > 0.5;

    double i_b = 0.0, bus_v = vreg, p_used_sa;
    bool uv = false;
    if (st->recond && p_sa < load) {
        /* Reconditioning belongs outside the eclipse seasons: an eclipse (or a load above the
         * array) ends it, and the battery goes back on the bus. */
        st->recond = false;
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "eps", NULL,
                     "reconditioning aborted: the array no longer carries the load");
    }
    if (st->recond) {
        if (st->mode != EPS_RECOND && st->mode != EPS_PULLUP)
            set_mode(st, EPS_RECOND, ctx);
    } else if (st->eht_cmd || firing) {
        set_mode(st, EPS_EHT, ctx);
    } else if (p_sa < load) {
        set_mode(st, EPS_DISCHARGE, ctx);
    } else if (st->mode == EPS_TRICKLE ? st->soc < b->recharge_soc : st->soc < b->full_soc) {
        set_mode(st, EPS_CHARGE, ctx);
    } else {
        set_mode(st, EPS_TRICKLE, ctx);
    }

    double cells = (double)(b->cells - st->cells_shorted);
    switch (st->mode) {
    case EPS_DISCHARGE:
        /* The array supplies what it can; the battery the rest, through the discharge diode. */
        bus_v = vb - p->discharge_diode_v;
        i_b = -(load - p_sa) / bus_v;
        p_used_sa = p_sa;
        break;
    case EPS_EHT: {
        /* Battery off the array: it feeds the EHTs alone, and the shunt keeps the bus at vreg
         * from the array alone, so the bus does not move when the thrusters switch. */
        /* With a firing input configured the EHTs draw while it says so (the EPS entering EHT
         * mode by itself); the commanded EHT mode stands for a firing at the nominal power,
         * with or without one. */
        double p_eht = io->eht_fire >= 0 && !firing && !st->eht_cmd ? 0.0
                       : io->eht_power >= 0 && firing               ? pool_get(pool, io->eht_power)
                                                                    : p->eht_power_w;
        i_b = -p_eht / vb;
        p_used_sa = load < p_sa ? load : p_sa;
        if (p_sa < load) {
            uv = true;
            bus_v = vreg * p_sa / load;
        }
        break;
    }
    case EPS_RECOND:
        /* Deep discharge through the resistor, the bus on the array (reconditioning is done in
         * the solstice seasons, without eclipses). */
        i_b = -vb / b->recond_resistor_ohm;
        p_used_sa = load < p_sa ? load : p_sa;
        if (vb / cells <= b->recond_end_v_per_cell) {
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "eps", NULL,
                         "reconditioning: end of discharge at %.3f V per cell, pull-up begins",
                         vb / cells);
            set_mode(st, EPS_PULLUP, ctx);
        }
        break;
    case EPS_PULLUP:
    case EPS_CHARGE:
    case EPS_TRICKLE:
    default: {
        double avail = p_sa - load;
        double want = st->mode == EPS_TRICKLE ? b->trickle_a : b->max_charge_a;
        i_b = avail / vb < want ? avail / vb : want;
        if (i_b < 0.0)
            i_b = 0.0;
        p_used_sa = load + i_b * vb;
        if (st->mode == EPS_PULLUP && st->soc >= b->full_soc) {
            st->recond = false;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "eps", NULL,
                         "reconditioning complete");
            set_mode(st, EPS_TRICKLE, ctx);
        }
        break;
    }
    }

    /* Charge bookkeeping: charging stores charge_efficiency of the current; discharge and the
     * self-discharge take charge out one for one. */
    double dq = (i_b > 0.0 ? i_b * b->charge_efficiency : i_b) * dt / 3600.0;
    st->soc += dq / b->capacity_ah - b->self_discharge_per_day * dt / 86400.0;
    if (st->soc > 1.0)
        st->soc = 1.0;
    if (st->soc <= 0.0) {
        st->soc = 0.0;
        uv = true;
    }
    st->batt_i = i_b;
    battery_v(st, p, t_b);
    if (st->mode == EPS_DISCHARGE)
        bus_v = st->batt_v - p->discharge_diode_v;
    if (bus_v < 0.0)
        bus_v = 0.0;
    st->bus_v = bus_v;
    shed_step(st, p, bus_v, dt, ctx);
    double dod = 1.0 - st->soc;
    /* Latches over the run, so that a procedure can check a whole phase with one expectation
     * (the event-file language checks a condition at an instant, docs/event-files.md). */
    if (st->soc < st->soc_min)
        st->soc_min = st->soc;
    if (uv && !st->uv_prev) {
        st->uv_count += 1.0;
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "eps", NULL,
                     "bus undervoltage at %.2f V (%s)", bus_v,
                     st->soc <= 0.0 ? "battery empty" : "the array alone cannot carry the load");
    }
    st->uv_prev = uv;
    if (st->mode == EPS_DISCHARGE && dod > st->dod_max)
        st->dod_max = dod;
    double heat = i_b * i_b * cells * b->resistance_ohm_per_cell +
                  (i_b > 0.0 ? (1.0 - b->charge_efficiency) * i_b * st->batt_v : 0.0);

    int64_t t = ctx->t_ns;
    pool_put(pool, io->mode, st->mode, t);
    pool_put(pool, io->sa_current, i_sa, t);
    pool_put(pool, io->sa_power, p_sa, t);
    pool_put(pool, io->sa_angle, st->sada_rad / DEG, t);
    pool_put(pool, io->sa_cos, cosi, t);
    pool_put(pool, io->sa_deployed, st->deployed, t);
    pool_put(pool, io->sa_track, st->sada_track, t);
    pool_put(pool, io->sa_strings, (double)(p->array.strings - st->strings_lost), t);
    pool_put(pool, io->batt_v, st->batt_v, t);
    pool_put(pool, io->batt_i, i_b, t);
    pool_put(pool, io->batt_soc, st->soc, t);
    pool_put(pool, io->batt_dod, dod, t);
    pool_put(pool, io->batt_dod_last, st->dod_last, t);
    pool_put(pool, io->batt_temp_out, t_b, t);
    pool_put(pool, io->batt_heat, heat, t);
    pool_put(pool, io->batt_cells, cells, t);
    pool_put(pool, io->bus_v, bus_v, t);
    pool_put(pool, io->bus_load, load, t);
    pool_put(pool, io->bus_i, bus_v > 0.0 ? load / bus_v : 0.0, t);
    pool_put(pool, io->shunt, p_sa - p_used_sa > 0.0 ? p_sa - p_used_sa : 0.0, t);
    pool_put(pool, io->undervolt, uv, t);
    pool_put(pool, io->eht_mode_cmd, st->eht_cmd, t);
    pool_put(pool, io->sun_dist, st->sun_au, t);
    double mask = 0.0;
    for (unsigned k = 0; k < p->shed.n_groups; k++) {
        pool_put(pool, io->shed[k], st->shed[k], t);
        mask += st->shed[k] ? (double)(1u << k) : 0.0;
    }
    pool_put(pool, io->shed_mask, mask, t);
    pool_put(pool, io->shed_count, st->shed_count, t);
    pool_put(pool, io->soc_min, st->soc_min, t);
    pool_put(pool, io->uv_count, st->uv_count, t);
}

enum { CMD_DEPLOY, CMD_DRIVE, CMD_EHT, CMD_RECOND, CMD_SHED_RESTORE };
static const char *const commands[] = {"deploy", "drive", "eht_mode", "recondition",
                                       "shed_restore"};

/* EPS_SHED_RESTORE N: closes group N's line again. The units on it come back switched off
 * (the ground switches them on), as after any loss of their supply. */
static int shed_restore(struct eps_state *st, const struct eps_params *p, double value,
                        const struct model_ctx *ctx, char *why, size_t whylen)
{
    unsigned k = value < 1.0 ? 0u : (unsigned)value;
    if (k < 1 || k > p->shed.n_groups) {
        if (p->shed.n_groups == 0)
            snprintf(why, whylen, "this spacecraft has no undervoltage shedding groups");
        else
            snprintf(why, whylen, "shedding group %u does not exist (1 to %u)", k,
                     p->shed.n_groups);
        return -1;
    }
    const struct eps_shed_group *g = &p->shed.groups[k - 1];
    if (!st->shed[k - 1]) {
        snprintf(why, whylen, "%s is not shed", g->name);
        return -1;
    }
    if (st->bus_v < g->restore_v) {
        snprintf(why, whylen, "bus %.2f V is below %s's restore voltage %.2f V", st->bus_v, g->name,
                 g->restore_v);
        return -1;
    }
    st->shed[k - 1] = false;
    st->below_s[k - 1] = 0.0;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "eps", NULL,
                 "%s restored by telecommand (bus %.2f V)", g->name, st->bus_v);
    return 0;
}

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct eps_state *st = sv;
    const struct eps_params *p = pv;
    (void)iov;
    bool on = cmd->value > 0.5;
    switch (cmd->handler) {
    case CMD_DEPLOY:
        if (st->deployed) {
            snprintf(why, whylen, "solar array already deployed");
            return -1;
        }
        st->deployed = true;
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "eps", NULL, "solar array deployed");
        return 0;
    case CMD_DRIVE:
        st->sada_track = on;
        return 0;
    case CMD_EHT:
        st->eht_cmd = on;
        return 0;
    case CMD_RECOND:
        if (on && st->mode == EPS_DISCHARGE) {
            snprintf(why, whylen, "battery is discharging (eclipse): reconditioning refused");
            return -1;
        }
        st->recond = on;
        if (!on && (st->mode == EPS_RECOND || st->mode == EPS_PULLUP))
            st->mode = EPS_CHARGE;
        return 0;
    case CMD_SHED_RESTORE:
        return shed_restore(st, p, cmd->value, ctx, why, whylen);
    default:
        snprintf(why, whylen, "no such EPS command handler %d", cmd->handler);
        return -1;
    }
}

static const struct model_anomaly_param cell_args[] = {{"cells", "", 1, 1, 10}};
static const struct model_anomaly_param string_args[] = {{"strings", "", 1, 1, 100}};
static const struct model_anomaly anomalies[] = {
    {"battery_cell_short", "Battery cells shorted: battery voltage drops by their share", cell_args,
     1},
    {"array_string_loss", "Solar array strings open: array current drops by their share",
     string_args, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct eps_state *st = sv;
    const struct eps_params *p = pv;
    unsigned n = inject ? (unsigned)args[0] : 0;
    if (index == 0) {
        if (n >= p->battery.cells) {
            snprintf(why, whylen, "the battery has only %u cells", p->battery.cells);
            return -1;
        }
        st->cells_shorted = n;
    } else if (index == 1) {
        st->strings_lost = n > p->array.strings ? p->array.strings : n;
    } else {
        snprintf(why, whylen, "no such EPS anomaly %d", index);
        return -1;
    }
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, inject ? EV_WARNING : EV_INFO, "eps", NULL,
                 "anomaly %s %s", anomalies[index].name, inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct eps_state *st = state;
    const struct eps_params *p = params;
    MC_REQUIRE(st->mode >= EPS_DISCHARGE && st->mode <= EPS_PULLUP, "mode %d", st->mode);
    MC_REQUIRE(MC_FLAGS(st->deployed) && MC_FLAGS(st->sada_track) && MC_FLAGS(st->eht_cmd) &&
                   MC_FLAGS(st->recond) && MC_FLAGS(st->uv_prev),
               "a flag is neither 0 nor 1");
    MC_REQUIRE(MC_FLAGS(st->shed), "a shed flag is neither 0 nor 1");
    for (unsigned k = 0; k < EPS_MAX_SHED; k++)
        MC_REQUIRE(MC_FINITE(st->below_s[k]) && st->below_s[k] >= 0.0, "shed timer %u", k);
    MC_REQUIRE(st->strings_lost <= p->array.strings && st->cells_shorted < p->battery.cells,
               "more strings lost or cells shorted than the spacecraft has");
    MC_REQUIRE(MC_FINITE(st->sada_rad) && MC_FINITE(st->soc) && st->soc >= 0.0 && st->soc <= 1.0 &&
                   MC_FINITE(st->dod_max) && MC_FINITE(st->dod_last) && MC_FINITE(st->batt_v) &&
                   MC_FINITE(st->batt_i) && MC_FINITE(st->sun_au) && MC_FINITE(st->sun_t_s) &&
                   MC_FINITE(st->soc_min) && st->soc_min >= 0.0 && st->soc_min <= 1.0 &&
                   MC_FINITE(st->uv_count) && st->uv_count >= 0.0 && MC_FINITE(st->bus_v) &&
                   MC_FINITE(st->shed_count) && st->shed_count >= 0.0,
               "power state not finite or charge outside 0..1");
    return 0;
}

const struct model_def eps_model = {
    .name = "eps",
    .title = "Electrical power: solar array and drive, battery, regulator, bus loads",
    .period_ns = MS_TO_NS(2000),
    .params_size = sizeof(struct eps_params),
    .params_fields = eps_params_fields,
    .check_params = eps_params_check,
    .init_size = sizeof(struct eps_init),
    .init_fields = eps_init_fields,
    .state_size = sizeof(struct eps_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct eps_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = commands,
    .ncommands = 5,
    .command = command,
    .anomalies = anomalies,
    .nanomalies = 2,
    .anomaly = anomaly,
};

/* The thermal model as a kernel model: every 2 s, heaters are switched by their thermostats
 * (when enabled and their heater control unit is on), then the node temperatures advance by one
 * explicit step of the heat balance C dT/dt = solar + internal + heaters - radiation +
 * conduction. */
#include "kernel/model_check.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kernel/evlog.h"
#include "models/eps/eps_sun.h"
#include "models/thermal/thm_model.h"

#define SIGMA     5.670374419e-8 /* Stefan-Boltzmann [W m^-2 K^-4] (CODATA 2018) */
#define T_SPACE_K 3.0
#define C2K       273.15

extern const cyaml_schema_field_t thm_params_fields[];
int thm_params_check(const void *pv, char *field, size_t fl, char *why, size_t wl);
int thm_params_prepare(void *pv, const char *data_dir, char *err, size_t errlen);

double thm_reading_c(const struct thm_state *st, const struct thm_params *p, unsigned i)
{
    return st->sensor_failed[i] ? p->open_thermistor_c : st->t_k[i] - C2K;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct thm_io *io = iov;
    const struct thm_params *p = pv;
    static const char *const sb[3] = {"FDM.SUN_B_X", "FDM.SUN_B_Y", "FDM.SUN_B_Z"};
    int rc = model_in(s, &io->illum, "FDM.ILLUM");
    for (int i = 0; i < 3; i++)
        rc |= model_in(s, &io->sun_b[i], sb[i]);
    char n[POOL_NAME_MAX + 8];
    for (unsigned i = 0; i < p->n_nodes; i++) {
        io->diss[i] = -1;
        if (p->nodes[i].dissipation_input[0])
            rc |= model_in(s, &io->diss[i], p->nodes[i].dissipation_input);
        snprintf(n, sizeof(n), "THM.%s.TEMP", p->nodes[i].name);
        rc |= model_out(s, &io->temp[i], n, "degC");
    }
    for (unsigned k = 0; k < p->n_diss; k++)
        rc |= model_in(s, &io->unit_diss[k], p->diss[k].input);
    for (unsigned k = 0; k < p->n_heaters; k++) {
        snprintf(n, sizeof(n), "THM.HTR.%s.ON", p->heaters[k].name);
        rc |= model_out(s, &io->htr_on[k], n, "");
        snprintf(n, sizeof(n), "THM.HTR.%s.ENABLED", p->heaters[k].name);
        rc |= model_out(s, &io->htr_en[k], n, "");
        io->htr_shed[k] = -1;
        if (p->heaters[k].shed_input[0])
            rc |= model_in(s, &io->htr_shed[k], p->heaters[k].shed_input);
    }
    for (unsigned k = 0; k < p->hcus; k++) {
        snprintf(n, sizeof(n), "THM.HCU%u.ENABLED", k + 1);
        rc |= model_out(s, &io->hcu_en[k], n, "");
    }
    rc |= model_out(s, &io->power, "THM.HEATER_POWER", "W");
    return rc ? -1 : 0;
}

static double heater_power(const struct thm_state *st, const struct thm_params *p)
{
    double w = 0.0;
    for (unsigned k = 0; k < p->n_heaters; k++)
        if (st->htr_on[k])
            w += p->heaters[k].power_w;
    return w;
}

static void publish(const struct thm_state *st, const struct thm_params *p, const struct thm_io *io,
                    struct pool *pool, int64_t t)
{
    for (unsigned i = 0; i < p->n_nodes; i++)
        pool_put(pool, io->temp[i], thm_reading_c(st, p, i), t);
    for (unsigned k = 0; k < p->n_heaters; k++) {
        pool_put(pool, io->htr_on[k], st->htr_on[k], t);
        pool_put(pool, io->htr_en[k], st->htr_en[k], t);
    }
    for (unsigned k = 0; k < p->hcus; k++)
        pool_put(pool, io->hcu_en[k], st->hcu_en[k], t);
    pool_put(pool, io->power, heater_power(st, p), t);
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct thm_state *st = sv;
    const struct thm_params *p = pv;
    (void)iv;
    (void)err;
    (void)errlen;
    memset(st, 0, sizeof(*st));
    for (unsigned i = 0; i < p->n_nodes; i++)
        st->t_k[i] = p->nodes[i].initial_c + C2K;
    for (unsigned k = 0; k < p->n_heaters; k++)
        st->htr_en[k] = p->heaters[k].enabled;
    for (unsigned k = 0; k < p->hcus; k++)
        st->hcu_en[k] = true;
    st->sun_t_s = -1e30;
    publish(st, p, iov, ctx->pool, ctx->t_ns);
    return 0;
}

/* Cosine of the Sun's incidence on node n's sunlit face (0 when the Sun is behind it). */
static double incidence(const struct thm_node *n, const double s[3])
{
    const double *a = n->track_axis;
    double c;
    if (a[0] != 0.0 || a[1] != 0.0 || a[2] != 0.0) {
        double an = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        double d = (s[0] * a[0] + s[1] * a[1] + s[2] * a[2]) / an;
        c = sqrt(fmax(0.0, 1.0 - d * d)); /* a face turning about a to follow the Sun */
    } else {
        c = s[0] * n->normal[0] + s[1] * n->normal[1] + s[2] * n->normal[2];
    }
    return c > 0.0 ? c : 0.0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct thm_state *st = sv;
    const struct thm_params *p = pv;
    const struct thm_io *io = iov;
    struct pool *pool = ctx->pool;
    double dt = NS_TO_S(ctx->dt_ns), t_s = NS_TO_S(ctx->t_ns);
    if (t_s - st->sun_t_s >= 3600.0) {
        st->sun_au = eps_sun_distance_au(ctx->time, ctx->t_ns);
        st->sun_t_s = t_s;
    }
    /* Thermostats act on what the thermistor says: a failed-open sensor reads cold. */
    for (unsigned k = 0; k < p->n_heaters; k++) {
        const struct thm_heater *h = &p->heaters[k];
        bool was = st->htr_on[k];
        if (io->htr_shed[k] >= 0 && pool_get(pool, io->htr_shed[k]) > 0.5)
            st->htr_on[k] = false; /* its supply line shed by the EPS: not even a welded switch */
        else if (st->stuck[k] == THM_STUCK_ON)
            st->htr_on[k] = true;
        else if (st->stuck[k] == THM_STUCK_OFF || !st->htr_en[k] || !st->hcu_en[h->hcu])
            st->htr_on[k] = false;
        else {
            double r = thm_reading_c(st, p, (unsigned)h->inode);
            if (r < h->on_below_c)
                st->htr_on[k] = true;
            else if (r > h->off_above_c)
                st->htr_on[k] = false;
        }
        if (was != st->htr_on[k])
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_DEBUG, "thermal", NULL, "heater %s %s",
                         h->name, st->htr_on[k] ? "on" : "off");
    }
    double s[3];
    for (int i = 0; i < 3; i++)
        s[i] = pool_get(pool, io->sun_b[i]);
    double flux = EPS_SOLAR_CONSTANT_WM2 * pool_get(pool, io->illum) / (st->sun_au * st->sun_au);
    double q[THM_MAX_NODES];
    for (unsigned i = 0; i < p->n_nodes; i++) {
        const struct thm_node *n = &p->nodes[i];
        double t4 = st->t_k[i] * st->t_k[i] * st->t_k[i] * st->t_k[i];
        q[i] = n->internal_w + n->absorptivity * n->solar_area_m2 * flux * incidence(n, s) -
               SIGMA * n->emissivity * n->radiator_area_m2 * (t4 - pow(T_SPACE_K, 4));
        if (io->diss[i] >= 0)
            q[i] += pool_get(pool, io->diss[i]);
    }
    for (unsigned k = 0; k < p->n_heaters; k++)
        if (st->htr_on[k])
            q[p->heaters[k].inode] += p->heaters[k].power_w;
    /* Each unit's electrical draw ends as heat in the node it is mounted on. */
    for (unsigned k = 0; k < p->n_diss; k++)
        q[p->diss[k].inode] += pool_get(pool, io->unit_diss[k]);
    for (unsigned k = 0; k < p->n_links; k++) {
        const struct thm_link *l = &p->links[k];
        double f = l->conductance_w_per_k * (st->t_k[l->ia] - st->t_k[l->ib]);
        q[l->ia] -= f;
        q[l->ib] += f;
    }
    for (unsigned i = 0; i < p->n_nodes; i++)
        st->t_k[i] += q[i] * dt / p->nodes[i].capacity_j_per_k;
    publish(st, p, io, pool, ctx->t_ns);
}

enum { CMD_HTR_ENA, CMD_HTR_DIS, CMD_HCU_ENA, CMD_HCU_DIS };
static const char *const commands[] = {"heater_enable", "heater_disable", "hcu_enable",
                                       "hcu_disable"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct thm_state *st = sv;
    const struct thm_params *p = pv;
    (void)iov;
    unsigned k = cmd->value < 1.0 ? 0u : (unsigned)cmd->value; /* numbered from 1 */
    bool heater = cmd->handler == CMD_HTR_ENA || cmd->handler == CMD_HTR_DIS;
    unsigned n = heater ? p->n_heaters : p->hcus;
    if (k < 1 || k > n) {
        snprintf(why, whylen, "%s %u does not exist (1 to %u)",
                 heater ? "heater" : "heater control unit", k, n);
        return -1;
    }
    k--;
    const char *what =
        cmd->handler == CMD_HTR_ENA || cmd->handler == CMD_HCU_ENA ? "enabled" : "disabled";
    if (heater)
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "thermal", NULL, "heater %s %s",
                     p->heaters[k].name, what);
    else
        evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "thermal", NULL,
                     "heater control unit HCU%u %s", k + 1, what);
    switch (cmd->handler) {
    case CMD_HTR_ENA:
    case CMD_HTR_DIS:
        st->htr_en[k] = cmd->handler == CMD_HTR_ENA;
        return 0;
    case CMD_HCU_ENA:
    case CMD_HCU_DIS:
        st->hcu_en[k] = cmd->handler == CMD_HCU_ENA;
        return 0;
    default:
        snprintf(why, whylen, "no such thermal command handler %d", cmd->handler);
        return -1;
    }
}

static const struct model_anomaly_param heater_arg[] = {{"heater", "", 1, 1, THM_MAX_HEATERS}};
static const struct model_anomaly_param node_arg[] = {{"node", "", 1, 1, THM_MAX_NODES}};
static const struct model_anomaly anomalies[] = {
    {"heater_stuck_on", "Heater switch welded closed: on whatever the thermostat says", heater_arg,
     1},
    {"heater_stuck_off", "Heater open circuit: off whatever the thermostat says", heater_arg, 1},
    {"thermistor_failure", "Thermistor open: reads open_thermistor_c; its thermostats see cold",
     node_arg, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct thm_state *st = sv;
    const struct thm_params *p = pv;
    unsigned k = args[0] < 1.0 ? 0u : (unsigned)args[0]; /* numbered from 1 */
    unsigned n = index == 2 ? p->n_nodes : p->n_heaters;
    if (index < 0 || index > 2 || k < 1 || k > n) {
        snprintf(why, whylen, "no such thermal anomaly or %s %u (1 to %u)",
                 index == 2 ? "node" : "heater", k, n);
        return -1;
    }
    k--;
    if (index == 2)
        st->sensor_failed[k] = inject;
    else
        st->stuck[k] = inject ? (index == 0 ? THM_STUCK_ON : THM_STUCK_OFF) : THM_OK;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, inject ? EV_WARNING : EV_INFO, "thermal", NULL,
                 "anomaly %s %s on %s", anomalies[index].name, inject ? "injected" : "cleared",
                 index == 2 ? p->nodes[k].name : p->heaters[k].name);
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct thm_state *st = state;
    MC_REQUIRE(MC_FLAGS(st->htr_on) && MC_FLAGS(st->htr_en) && MC_FLAGS(st->hcu_en) &&
                   MC_FLAGS(st->sensor_failed),
               "a flag is neither 0 nor 1");
    MC_REQUIRE(MC_IN(st->stuck, THM_OK, THM_STUCK_OFF), "heater failure state out of range");
    MC_REQUIRE(MC_FINITE(st->t_k) && MC_FINITE(st->sun_au) && MC_FINITE(st->sun_t_s),
               "temperatures not finite");
    (void)params;
    return 0;
}

const struct model_def thermal_model = {
    .name = "thermal",
    .title = "Thermal control: node network, heaters, thermostats, heater control units",
    .period_ns = MS_TO_NS(2000),
    .params_size = sizeof(struct thm_params),
    .params_fields = thm_params_fields,
    .check_params = thm_params_check,
    .prepare = thm_params_prepare,
    .state_size = sizeof(struct thm_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct thm_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = commands,
    .ncommands = 4,
    .command = command,
    .anomalies = anomalies,
    .nanomalies = 3,
    .anomaly = anomaly,
};

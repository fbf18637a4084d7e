/* The payload model as a kernel model: receivers and TWTA channels switched by telecommand,
 * RF output from the gain step, DC power and dissipation, tube temperatures; or, while the
 * transponder link is up, the same points taken from the hardware's replies. */
#include "kernel/model_check.h"
#include "models/payload/pld_model.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kernel/evlog.h"

#define PF(n, s) CYAML_FIELD_FLOAT(n, CYAML_FLAG_DEFAULT, struct pld_params, s)
static const cyaml_schema_field_t params_fields[] = {
    CYAML_FIELD_UINT("receivers", CYAML_FLAG_DEFAULT, struct pld_params, receivers),
    CYAML_FIELD_UINT("channels", CYAML_FLAG_DEFAULT, struct pld_params, channels),
    PF("receiver_power_w", receiver_power_w),
    PF("equipment_power_w", equipment_power_w),
    PF("twta_sat_rf_w", twta_sat_rf_w),
    PF("twta_efficiency", twta_efficiency),
    PF("twta_idle_w", twta_idle_w),
    CYAML_FIELD_UINT("gain_steps", CYAML_FLAG_DEFAULT, struct pld_params, gain_steps),
    PF("gain_step_db", gain_step_db),
    PF("twta_thermal_r_k_per_w", twta_thermal_r_k_per_w),
    PF("twta_tau_s", twta_tau_s),
    CYAML_FIELD_STRING("baseplate_input", CYAML_FLAG_OPTIONAL, struct pld_params, baseplate_input,
                       0),
    PF("baseplate_c", baseplate_c),
    CYAML_FIELD_STRING("shed_input", CYAML_FLAG_OPTIONAL, struct pld_params, shed_input, 0),
    PF("link_timeout_s", link_timeout_s),
    PF("poll_interval_s", poll_interval_s),
    CYAML_FIELD_END};
#undef PF

static const cyaml_strval_t parities[] = {{"none", 0}, {"even", 1}, {"odd", 2}};
static const cyaml_schema_field_t link_fields[] = {
    CYAML_FIELD_BOOL("enabled", CYAML_FLAG_DEFAULT, struct pld_link_cfg, enabled),
    CYAML_FIELD_STRING("device", CYAML_FLAG_OPTIONAL, struct pld_link_cfg, device, 0),
    CYAML_FIELD_UINT("baud", CYAML_FLAG_DEFAULT, struct pld_link_cfg, baud),
    CYAML_FIELD_ENUM("parity", CYAML_FLAG_DEFAULT, struct pld_link_cfg, parity, parities,
                     CYAML_ARRAY_LEN(parities)),
    CYAML_FIELD_UINT("stop_bits", CYAML_FLAG_DEFAULT, struct pld_link_cfg, stop_bits),
    CYAML_FIELD_END};
static const cyaml_schema_field_t init_fields[] = {
    CYAML_FIELD_BOOL("operational", CYAML_FLAG_OPTIONAL, struct pld_init, operational),
    CYAML_FIELD_MAPPING("link", CYAML_FLAG_OPTIONAL, struct pld_init, link, link_fields),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fl, char *why, size_t wl)
{
    const struct pld_params *p = pv;
    const char *f = NULL, *w = NULL;
    if (p->receivers < 1 || p->receivers > PLD_MAX_RX)
        f = "receivers", w = "must be 1 to 4";
    else if (p->channels < 1 || p->channels > PLD_MAX_CH)
        f = "channels", w = "must be 1 to 12";
    else if (p->receiver_power_w < 0.0 || p->equipment_power_w < 0.0 || p->twta_idle_w < 0.0)
        f = "equipment_power_w", w = "receiver, equipment and TWTA idle powers must be >= 0";
    else if (p->twta_sat_rf_w <= 0.0 || p->twta_efficiency <= 0.0 || p->twta_efficiency > 1.0)
        f = "twta_efficiency", w = "need twta_sat_rf_w > 0 and efficiency in (0, 1]";
    else if (p->gain_steps < 1 || p->gain_steps > 64 || p->gain_step_db < 0.0)
        f = "gain_steps", w = "need 1 to 64 steps of gain_step_db >= 0";
    else if (p->twta_tau_s < 1.0 || p->twta_thermal_r_k_per_w < 0.0)
        f = "twta_tau_s", w = "need a time constant >= 1 s and a thermal resistance >= 0";
    else if (p->link_timeout_s <= p->poll_interval_s || p->poll_interval_s < 0.01)
        f = "link_timeout_s", w = "need poll_interval_s >= 0.01 and link_timeout_s above it";
    if (f == NULL)
        return 0;
    snprintf(field, fl, "%s", f);
    snprintf(why, wl, "%s", w);
    return -1;
}

double pld_rf_w(const struct pld_params *p, unsigned g)
{
    double backoff_db = (double)(p->gain_steps - 1 - g) * p->gain_step_db;
    return p->twta_sat_rf_w * pow(10.0, -backoff_db / 10.0);
}

static int out(struct model_setup *s, pool_id *id, const char *fmt, unsigned k, const char *u)
{
    char n[POOL_NAME_MAX + 8];
    snprintf(n, sizeof(n), fmt, k);
    return model_out(s, id, n, u);
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct pld_io *io = iov;
    const struct pld_params *p = pv;
    int rc = 0;
    io->baseplate = io->shed_in = -1;
    if (p->baseplate_input[0])
        rc |= model_in(s, &io->baseplate, p->baseplate_input);
    if (p->shed_input[0])
        rc |= model_in(s, &io->shed_in, p->shed_input);
    for (unsigned r = 0; r < p->receivers; r++) {
        rc |= out(s, &io->rx_on[r], "PLD.RX%u.ON", r + 1, "");
        rc |= out(s, &io->hw_rx[r], "PLD.HW.RX%u.ON", r + 1, "");
    }
    for (unsigned c = 0; c < p->channels; c++) {
        rc |= out(s, &io->twta[c], "PLD.CH%u.TWTA", c + 1, "");
        rc |= out(s, &io->gain[c], "PLD.CH%u.GAIN_STEP", c + 1, "");
        rc |= out(s, &io->rf[c], "PLD.CH%u.RF_POWER", c + 1, "W");
        rc |= out(s, &io->temp[c], "PLD.CH%u.TEMP", c + 1, "degC");
        rc |= out(s, &io->hw_twta[c], "PLD.HW.CH%u.TWTA", c + 1, "");
        rc |= out(s, &io->hw_gain[c], "PLD.HW.CH%u.GAIN_STEP", c + 1, "");
        rc |= out(s, &io->hw_rf[c], "PLD.HW.CH%u.RF_POWER", c + 1, "W");
        rc |= out(s, &io->hw_temp[c], "PLD.HW.CH%u.TEMP", c + 1, "degC");
        rc |= out(s, &io->hw_dc[c], "PLD.HW.CH%u.DC_POWER", c + 1, "W");
    }
    rc |= model_out(s, &io->power, "PLD.POWER", "W");
    rc |= model_out(s, &io->heat, "PLD.HEAT", "W");
    rc |= model_out(s, &io->equip, "PLD.EQUIPMENT.POWER", "W");
    rc |= model_out(s, &io->source, "PLD.SOURCE", "");
    rc |= model_out(s, &io->link, "PLD.LINK", "");
    rc |= model_out(s, &io->hw_link, "PLD.HW.LINK", "");
    rc |= model_out(s, &io->hw_cut, "PLD.HW.CUT", "");
    rc |= model_out(s, &io->q_head, "PLD.HWQ.HEAD", "");
    for (unsigned k = 0; k < PLD_QUEUE; k++) {
        rc |= out(s, &io->q_code[k], "PLD.HWQ.Q%u.CODE", k, "");
        rc |= out(s, &io->q_arg1[k], "PLD.HWQ.Q%u.ARG1", k, "");
        rc |= out(s, &io->q_arg2[k], "PLD.HWQ.Q%u.ARG2", k, "");
    }
    return rc ? -1 : 0;
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct pld_state *st = sv;
    const struct pld_params *p = pv;
    const struct pld_init *in = iv;
    const struct pld_io *io = iov;
    memset(st, 0, sizeof(*st));
    if (in->link.enabled && (in->link.stop_bits < 1 || in->link.stop_bits > 2)) {
        snprintf(err, errlen, "initial.payload.link.stop_bits: %u (must be 1 or 2)",
                 in->link.stop_bits);
        return -1;
    }
    for (unsigned c = 0; c < p->channels; c++) {
        st->gain[c] = p->gain_steps - 1;
        st->twta[c] = in->operational ? PLD_TWTA_ON : PLD_TWTA_OFF;
        double rf = in->operational ? pld_rf_w(p, st->gain[c]) : 0.0;
        double dcc = in->operational ? p->twta_idle_w + rf / p->twta_efficiency : 0.0;
        st->temp_c[c] = p->baseplate_c + p->twta_thermal_r_k_per_w * (dcc - rf); /* settled */
    }
    st->rx_on[0] = in->operational;
    int64_t t = ctx->t_ns;
    pool_put(ctx->pool, io->hw_link, PLD_LINK_DISABLED, t);
    pool_put(ctx->pool, io->hw_cut, 0, t);
    pool_put(ctx->pool, io->q_head, 0, t);
    return 0;
}

static void queue_hw(struct pld_state *st, const struct pld_io *io, struct pool *pool, int code,
                     unsigned a1, unsigned a2, int64_t t)
{
    unsigned k = (unsigned)fmod(st->q_head, PLD_QUEUE);
    pool_put(pool, io->q_code[k], code, t);
    pool_put(pool, io->q_arg1[k], a1, t);
    pool_put(pool, io->q_arg2[k], a2, t);
    st->q_head += 1.0;
    pool_put(pool, io->q_head, st->q_head, t);
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct pld_state *st = sv;
    const struct pld_params *p = pv;
    const struct pld_io *io = iov;
    struct pool *pool = ctx->pool;
    int64_t t = ctx->t_ns;
    double dt = NS_TO_S(ctx->dt_ns);
    int link = (int)pool_get(pool, io->hw_link);
    bool hw = link == PLD_LINK_OK;
    if (link != st->last_link) {
        if (hw || st->last_link == PLD_LINK_OK)
            evlog_add_sc(ctx->log, ctx->sc, t, hw ? EV_INFO : EV_WARNING, "payload", NULL,
                         "payload telemetry now from the %s",
                         hw ? "transponder hardware" : "model (transponder link down)");
        st->last_link = link;
    }
    bool shed = io->shed_in >= 0 && pool_get(pool, io->shed_in) > 0.5;
    if (shed && !st->shed) {
        /* The PCU opened the payload's line: every unit loses its supply and comes back off
         * when the line is restored (the hardware, if connected, is told so too). */
        for (unsigned r = 0; r < p->receivers; r++)
            if (st->rx_on[r]) {
                st->rx_on[r] = false;
                queue_hw(st, io, pool, PLD_HW_RX, r + 1, 0, t);
            }
        for (unsigned c = 0; c < p->channels; c++)
            if (st->twta[c] != PLD_TWTA_OFF || st->tripped[c]) {
                st->twta[c] = PLD_TWTA_OFF;
                st->tripped[c] = false;
                queue_hw(st, io, pool, PLD_HW_TWTA, c + 1, 0, t);
            }
        evlog_add_sc(ctx->log, ctx->sc, t, EV_WARNING, "payload", NULL,
                     "payload supply shed by the EPS: receivers and TWTAs off");
    } else if (!shed && st->shed) {
        evlog_add_sc(ctx->log, ctx->sc, t, EV_INFO, "payload", NULL,
                     "payload supply restored: units off until commanded on");
    }
    st->shed = shed;
    double base = io->baseplate >= 0 ? pool_get(pool, io->baseplate) : p->baseplate_c;
    double dc = 0.0, rf_total = 0.0;
    bool any_rx = false;
    for (unsigned r = 0; r < p->receivers; r++) {
        if (hw)
            st->rx_on[r] = pool_get(pool, io->hw_rx[r]) > 0.5;
        pool_put(pool, io->rx_on[r], st->rx_on[r], t);
        if (st->rx_on[r])
            dc += p->receiver_power_w;
        any_rx |= st->rx_on[r];
    }
    /* The rest of the payload (channel amplifiers, payload control, the units the model does
     * not switch one by one) is powered with the payload, i.e. while a receiver is on; it is a
     * separate output so that PLD.POWER stays what the transponder (or its hardware) reports. */
    pool_put(pool, io->equip, any_rx ? p->equipment_power_w : 0.0, t);
    for (unsigned c = 0; c < p->channels; c++) {
        double rf, dcc;
        if (hw) {
            /* Follow the hardware, and keep the model in its configuration so that it carries
             * on from there if the link drops. */
            st->twta[c] = pool_get(pool, io->hw_twta[c]) > 0.5 ? PLD_TWTA_ON : PLD_TWTA_OFF;
            st->gain[c] = (unsigned)pool_get(pool, io->hw_gain[c]);
            st->temp_c[c] = pool_get(pool, io->hw_temp[c]);
            rf = pool_get(pool, io->hw_rf[c]);
            dcc = pool_get(pool, io->hw_dc[c]);
        } else {
            bool on = st->twta[c] == PLD_TWTA_ON;
            rf = on ? pld_rf_w(p, st->gain[c]) : 0.0;
            dcc = on ? p->twta_idle_w + rf / p->twta_efficiency : 0.0;
            double target = base + p->twta_thermal_r_k_per_w * (dcc - rf);
            st->temp_c[c] += (target - st->temp_c[c]) * (1.0 - exp(-dt / p->twta_tau_s));
        }
        int state = st->twta[c];
        if (st->tripped[c]) { /* the overload trip cuts the tube whatever the source */
            state = PLD_TWTA_TRIPPED;
            rf = dcc = 0.0;
        }
        pool_put(pool, io->twta[c], state, t);
        pool_put(pool, io->gain[c], st->gain[c], t);
        pool_put(pool, io->rf[c], rf, t);
        pool_put(pool, io->temp[c], st->temp_c[c], t);
        dc += dcc;
        rf_total += rf;
    }
    pool_put(pool, io->power, dc, t);
    pool_put(pool, io->heat, dc - rf_total, t);
    pool_put(pool, io->source, hw ? 1 : 0, t);
    pool_put(pool, io->link, link, t);
    pool_put(pool, io->hw_cut, st->link_cut, t);
}

enum { CMD_RX_ON, CMD_RX_OFF, CMD_TWTA_ON, CMD_TWTA_OFF, CMD_GAIN };
static const char *const commands[] = {"rx_on", "rx_off", "twta_on", "twta_off", "gain"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct pld_state *st = sv;
    const struct pld_params *p = pv;
    const struct pld_io *io = iov;
    unsigned v = cmd->value < 0.0 ? 0u : (unsigned)cmd->value;
    int64_t t = ctx->t_ns;
    if (st->shed && (cmd->handler == CMD_RX_ON || cmd->handler == CMD_TWTA_ON)) {
        snprintf(why, whylen,
                 "the payload's supply is shed (undervoltage): EPS_SHED_RESTORE first");
        return -1;
    }
    switch (cmd->handler) {
    case CMD_RX_ON:
    case CMD_RX_OFF:
        if (v < 1 || v > p->receivers) {
            snprintf(why, whylen, "receiver %u does not exist (1 to %u)", v, p->receivers);
            return -1;
        }
        st->rx_on[v - 1] = cmd->handler == CMD_RX_ON;
        queue_hw(st, io, ctx->pool, PLD_HW_RX, v, st->rx_on[v - 1], t);
        return 0;
    case CMD_TWTA_ON:
    case CMD_TWTA_OFF:
        if (v < 1 || v > p->channels) {
            snprintf(why, whylen, "channel %u does not exist (1 to %u)", v, p->channels);
            return -1;
        }
        /* Switching a tripped tube off and on again is how its trip is reset. */
        if (cmd->handler == CMD_TWTA_OFF)
            st->tripped[v - 1] = false;
        st->twta[v - 1] = cmd->handler == CMD_TWTA_ON ? PLD_TWTA_ON : PLD_TWTA_OFF;
        queue_hw(st, io, ctx->pool, PLD_HW_TWTA, v, cmd->handler == CMD_TWTA_ON, t);
        return 0;
    case CMD_GAIN: {
        unsigned ch = v / 16, g = v % 16;
        if (ch < 1 || ch > p->channels || g >= p->gain_steps) {
            snprintf(why, whylen,
                     "data word %u: channel %u step %u (need channel 1 to %u, step 0 to %u; "
                     "word = 16 x channel + step)",
                     v, ch, g, p->channels, p->gain_steps - 1);
            return -1;
        }
        st->gain[ch - 1] = g;
        queue_hw(st, io, ctx->pool, PLD_HW_GAIN, ch, g, t);
        return 0;
    }
    default:
        snprintf(why, whylen, "no such payload command handler %d", cmd->handler);
        return -1;
    }
}

static const struct model_anomaly_param ch_arg[] = {{"channel", "", 1, 1, PLD_MAX_CH}};
static const struct model_anomaly anomalies[] = {
    {"twta_trip",
     "TWTA overload trip: the tube switches off and reads TRIPPED until commanded "
     "off and on",
     ch_arg, 1},
    {"link_loss", "Transponder serial link cut: nothing passes until cleared", NULL, 0},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct pld_state *st = sv;
    const struct pld_params *p = pv;
    if (index == 0) {
        unsigned c = (unsigned)args[0];
        if (args[0] < 1.0 || c > p->channels) {
            snprintf(why, whylen, "channel %u does not exist (1 to %u)", c, p->channels);
            return -1;
        }
        if (inject && st->twta[c - 1] != PLD_TWTA_ON) {
            snprintf(why, whylen, "the TWTA of channel %u is not on", c);
            return -1;
        }
        st->tripped[c - 1] = inject;
    } else if (index == 1) {
        st->link_cut = inject;
    } else {
        snprintf(why, whylen, "no such payload anomaly %d", index);
        return -1;
    }
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, inject ? EV_WARNING : EV_INFO, "payload", NULL,
                 "anomaly %s %s", anomalies[index].name, inject ? "injected" : "cleared");
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct pld_state *st = state;
    const struct pld_params *p = params;
    MC_REQUIRE(MC_FLAGS(st->rx_on) && MC_FLAGS(st->tripped) && MC_FLAGS(st->link_cut) &&
                   MC_FLAGS(st->shed),
               "a flag is neither 0 nor 1");
    MC_REQUIRE(MC_IN(st->twta, PLD_TWTA_OFF, PLD_TWTA_TRIPPED) &&
                   st->last_link >= PLD_LINK_DISABLED && st->last_link <= PLD_LINK_LOST,
               "TWTA or link state out of range");
    for (int c = 0; c < PLD_MAX_CH; c++)
        MC_REQUIRE(st->gain[c] < (p->gain_steps > 0 ? p->gain_steps : 1),
                   "gain step %u of channel %d beyond %u", st->gain[c], c + 1, p->gain_steps);
    MC_REQUIRE(MC_FINITE(st->temp_c) && MC_FINITE(st->q_head), "payload state not finite");
    return 0;
}

const struct model_def payload_model = {
    .name = "payload",
    .title = "Ku-band transponder: receivers, TWTA channels, gain steps; hardware in the loop",
    .period_ns = MS_TO_NS(250),
    .params_size = sizeof(struct pld_params),
    .params_fields = params_fields,
    .check_params = check,
    .init_size = sizeof(struct pld_init),
    .init_fields = init_fields,
    .state_size = sizeof(struct pld_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct pld_io),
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

/* The TC&R switching model: units switched on and off by telecommand (data word = unit number
 * from 1), their status and the subsystem's power draw in the pool. */
#include "kernel/model_check.h"
#include "models/tcrs/tcrs_model.h"

#include <stdio.h>
#include <string.h>

#include "kernel/evlog.h"

static const cyaml_schema_field_t unit_fields[] = {
    CYAML_FIELD_STRING("name", CYAML_FLAG_DEFAULT, struct tcrs_unit, name, 1),
    CYAML_FIELD_FLOAT("power_w", CYAML_FLAG_DEFAULT, struct tcrs_unit, power_w),
    CYAML_FIELD_BOOL("on", CYAML_FLAG_DEFAULT, struct tcrs_unit, on),
    CYAML_FIELD_BOOL("essential", CYAML_FLAG_OPTIONAL, struct tcrs_unit, essential),
    CYAML_FIELD_STRING("shed_input", CYAML_FLAG_OPTIONAL, struct tcrs_unit, shed_input, 0),
    CYAML_FIELD_END};
static const cyaml_schema_value_t unit_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct tcrs_unit, unit_fields)};
static const cyaml_schema_field_t params_fields[] = {
    CYAML_FIELD_SEQUENCE_COUNT("units", CYAML_FLAG_DEFAULT, struct tcrs_params, units, n_units,
                               &unit_entry, 1, TCRS_MAX_UNITS),
    CYAML_FIELD_END};

static int check(const void *pv, char *field, size_t fl, char *why, size_t wl)
{
    const struct tcrs_params *p = pv;
    for (unsigned i = 0; i < p->n_units; i++) {
        const char *s = p->units[i].name;
        bool ok = *s != 0 && p->units[i].power_w >= 0.0;
        for (; *s; s++)
            ok = ok && ((*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') || *s == '_');
        for (unsigned k = 0; k < i; k++)
            ok = ok && strcmp(p->units[k].name, p->units[i].name) != 0;
        if (!ok) {
            snprintf(field, fl, "units[%u]", i);
            snprintf(why, wl, "name must be unique, upper case A-Z 0-9 _; power_w >= 0");
            return -1;
        }
        if (p->units[i].essential && p->units[i].shed_input[0]) {
            snprintf(field, fl, "units[%u].shed_input", i);
            snprintf(why, wl,
                     "an essential unit cannot be on a shed line (the spacecraft would "
                     "stop hearing commands)");
            return -1;
        }
    }
    return 0;
}

static int setup(void *iov, const void *pv, struct model_setup *s)
{
    struct tcrs_io *io = iov;
    const struct tcrs_params *p = pv;
    int rc = 0;
    char n[POOL_NAME_MAX + 8];
    for (unsigned i = 0; i < p->n_units; i++) {
        snprintf(n, sizeof(n), "TCRS.%s.ON", p->units[i].name);
        rc |= model_out(s, &io->on[i], n, "");
        io->shed[i] = -1;
        if (p->units[i].shed_input[0])
            rc |= model_in(s, &io->shed[i], p->units[i].shed_input);
    }
    rc |= model_out(s, &io->power, "TCRS.POWER", "W");
    return rc ? -1 : 0;
}

static void publish(const struct tcrs_state *st, const struct tcrs_params *p,
                    const struct tcrs_io *io, struct pool *pool, int64_t t)
{
    double w = 0.0;
    for (unsigned i = 0; i < p->n_units; i++) {
        bool on = st->on[i] && !st->failed[i];
        pool_put(pool, io->on[i], on, t);
        if (on)
            w += p->units[i].power_w;
    }
    pool_put(pool, io->power, w, t);
}

static int reset(void *sv, const void *pv, const void *iv, const void *iov,
                 const struct model_ctx *ctx, char *err, size_t errlen)
{
    struct tcrs_state *st = sv;
    const struct tcrs_params *p = pv;
    (void)iv;
    (void)err;
    (void)errlen;
    memset(st, 0, sizeof(*st));
    for (unsigned i = 0; i < p->n_units; i++)
        st->on[i] = p->units[i].on;
    publish(st, p, iov, ctx->pool, ctx->t_ns);
    return 0;
}

static void step(void *sv, const void *pv, const void *iov, const struct model_ctx *ctx)
{
    struct tcrs_state *st = sv;
    const struct tcrs_params *p = pv;
    const struct tcrs_io *io = iov;
    /* A unit on a line the EPS sheds loses its supply: off, and off again when the line is
     * restored, until the ground switches it on. */
    for (unsigned i = 0; i < p->n_units; i++) {
        bool shed = io->shed[i] >= 0 && pool_get(ctx->pool, io->shed[i]) > 0.5;
        if (shed && !st->shed[i] && st->on[i]) {
            st->on[i] = false;
            evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_WARNING, "tcrs", NULL,
                         "%s off: supply shed by the EPS", p->units[i].name);
        }
        st->shed[i] = shed;
    }
    publish(sv, pv, iov, ctx->pool, ctx->t_ns);
}

static const char *const commands[] = {"unit_on", "unit_off"};

static int command(void *sv, const void *pv, const void *iov, const struct model_cmd *cmd,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct tcrs_state *st = sv;
    const struct tcrs_params *p = pv;
    (void)iov;
    unsigned u = (unsigned)cmd->value;
    if (cmd->value < 1.0 || u > p->n_units) {
        snprintf(why, whylen, "TC&R unit %u does not exist (1 to %u)", u, p->n_units);
        return -1;
    }
    u--;
    bool on = cmd->handler == 0;
    if (!on && p->units[u].essential) {
        snprintf(why, whylen, "%s is essential (the spacecraft would stop hearing commands)",
                 p->units[u].name);
        return -1;
    }
    if (on && st->shed[u]) {
        snprintf(why, whylen, "%s's supply is shed (undervoltage): EPS_SHED_RESTORE first",
                 p->units[u].name);
        return -1;
    }
    st->on[u] = on;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, EV_INFO, "tcrs", NULL, "%s switched %s",
                 p->units[u].name, on ? "on" : "off");
    return 0;
}

static const struct model_anomaly_param unit_arg[] = {{"unit", "", 1, 1, TCRS_MAX_UNITS}};
static const struct model_anomaly anomalies[] = {
    {"unit_failure", "A TC&R unit fails: reads off and draws no power until cleared", unit_arg, 1},
};

static int anomaly(void *sv, const void *pv, int index, bool inject, const double *args,
                   const struct model_ctx *ctx, char *why, size_t whylen)
{
    struct tcrs_state *st = sv;
    const struct tcrs_params *p = pv;
    unsigned u = (unsigned)args[0];
    if (index != 0 || args[0] < 1.0 || u > p->n_units) {
        snprintf(why, whylen, "TC&R unit %u does not exist (1 to %u)", u, p->n_units);
        return -1;
    }
    st->failed[u - 1] = inject;
    evlog_add_sc(ctx->log, ctx->sc, ctx->t_ns, inject ? EV_WARNING : EV_INFO, "tcrs", NULL,
                 "anomaly unit_failure %s on %s", inject ? "injected" : "cleared",
                 p->units[u - 1].name);
    return 0;
}

/* A snapshot's state (kernel/model.h state_ok): modes, indices and flags in range, numbers
 * finite. */
static int state_ok(const void *state, const void *params, char *why, size_t whylen)
{
    const struct tcrs_state *st = state;
    MC_REQUIRE(MC_FLAGS(st->on) && MC_FLAGS(st->failed) && MC_FLAGS(st->shed),
               "a flag is neither 0 nor 1");
    (void)params;
    return 0;
}

const struct model_def tcrs_model = {
    .name = "tcrs",
    .title = "TC&R switching: receivers, command decoders, transmitters, beacons",
    .period_ns = MS_TO_NS(2000),
    .params_size = sizeof(struct tcrs_params),
    .params_fields = params_fields,
    .check_params = check,
    .state_size = sizeof(struct tcrs_state),
    .state_ok = state_ok,
    .io_size = sizeof(struct tcrs_io),
    .setup = setup,
    .reset = reset,
    .step = step,
    .commands = commands,
    .ncommands = 2,
    .command = command,
    .anomalies = anomalies,
    .nanomalies = 1,
    .anomaly = anomaly,
};

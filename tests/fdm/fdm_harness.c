/* FDM test harness (see fdm_harness.h). */
#include "fdm_harness.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct sc_doc {
    struct fdm_params *fdm;
};

static const cyaml_schema_field_t doc_fields[] = {
    CYAML_FIELD_MAPPING_PTR("fdm", CYAML_FLAG_DEFAULT, struct sc_doc, fdm, fdm_params_fields),
    CYAML_FIELD_END};
static const cyaml_schema_value_t doc_top = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, struct sc_doc, doc_fields)};

static const char *data_dir(void)
{
    const char *d = getenv("ARTSS_DATA_DIR");
    return d ? d : ARTSS_DATA_DIR;
}

int fdm_h_load(struct fdm_harness *h, const char *epoch_utc)
{
    memset(h, 0, sizeof(*h));
    char path[1024], err[512], field[128];
    snprintf(path, sizeof(path), "%s/spacecraft/artss-geo/spacecraft.yaml", data_dir());
    cyaml_config_t conf = {.mem_fn = cyaml_mem,
                           .log_level = CYAML_LOG_ERROR,
                           .log_fn = cyaml_log,
                           .flags = CYAML_CFG_IGNORE_UNKNOWN_KEYS};
    struct sc_doc *doc = NULL;
    cyaml_err_t e = cyaml_load_file(path, &conf, &doc_top, (cyaml_data_t **)&doc, NULL);
    if (e != CYAML_OK) {
        fprintf(stderr, "%s: %s\n", path, cyaml_strerror(e));
        return -1;
    }
    /* Keep the parameters in plain malloc'd memory (the struct holds no pointers). */
    h->params = malloc(sizeof(*h->params));
    memcpy(h->params, doc->fdm, sizeof(*h->params));
    /* The spacecraft file wires the FDM to the AOCS actuator models, which this harness does not
     * run: the tests name their own TST.* inputs instead. */
    h->params->n_torque_inputs = h->params->n_force_inputs = 0;
    h->params->n_dipole_inputs = h->params->n_mass_flow_inputs = 0;
    h->params->akm_mass_flow_input[0] = h->params->burnout_input[0] = 0;
    h->params->deploy_input[0] = 0;
    for (unsigned w = 0; w < h->params->n_wheels; w++)
        h->params->wheels[w].motor_torque_input[0] = h->params->wheels[w].pivot_angle_input[0] = 0;
    cyaml_free(&conf, &doc_top, doc, 0);
    if (fdm_params_check(h->params, field, sizeof(field), err, sizeof(err)) != 0) {
        fprintf(stderr, "%s: fdm.%s: %s\n", path, field, err);
        return -1;
    }
    if (fdm_params_prepare(h->params, data_dir(), err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    if (simtime_parse_utc(epoch_utc, 0.0, &h->epoch, err, sizeof(err)) != 0) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    pool_clear(&h->pool);
    h->initp = NULL;
    return 0;
}

int fdm_h_start(struct fdm_harness *h)
{
    char err[512];
    bind_begin(&h->setup, &h->pool);
    h->setup.model = "fdm";
    if (fdm_model.setup(&h->io, h->params, &h->setup) != 0 || bind_resolve(&h->setup) != 0) {
        fprintf(stderr, "setup: %s\n", h->setup.err);
        return -1;
    }
    h->t_ns = 0;
    h->ctx.t_ns = 0;
    h->ctx.dt_ns = fdm_model.period_ns;
    h->ctx.pool = &h->pool;
    h->ctx.time = &h->epoch;
    if (fdm_model.reset(&h->st, h->params, h->initp, &h->io, &h->ctx, err, sizeof(err)) != 0) {
        fprintf(stderr, "reset: %s\n", err);
        return -1;
    }
    return 0;
}

void fdm_h_step(struct fdm_harness *h)
{
    h->t_ns += fdm_model.period_ns;
    h->ctx.t_ns = h->t_ns;
    fdm_model.step(&h->st, h->params, &h->io, &h->ctx);
}

double fdm_h_get(const struct fdm_harness *h, const char *name)
{
    pool_id id = pool_find(&h->pool, name);
    if (id < 0) {
        fprintf(stderr, "no pool entry %s\n", name);
        abort();
    }
    return pool_get(&h->pool, id);
}

void fdm_h_free(struct fdm_harness *h)
{
    if (h->params) {
        fdm_params_release(h->params);
        free(h->params);
        h->params = NULL;
    }
}

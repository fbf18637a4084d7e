/* Thermal parameter schema, checks, and start-up resolution of node names in links and heaters. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "models/thermal/thm_model.h"

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};

#define NF(n, s) CYAML_FIELD_FLOAT(n, CYAML_FLAG_DEFAULT, struct thm_node, s)
static const cyaml_schema_field_t node_fields[] = {
    CYAML_FIELD_STRING("name", CYAML_FLAG_DEFAULT, struct thm_node, name, 1),
    NF("capacity_j_per_k", capacity_j_per_k),
    NF("radiator_area_m2", radiator_area_m2),
    NF("emissivity", emissivity),
    CYAML_FIELD_FLOAT("solar_area_m2", CYAML_FLAG_OPTIONAL, struct thm_node, solar_area_m2),
    CYAML_FIELD_FLOAT("absorptivity", CYAML_FLAG_OPTIONAL, struct thm_node, absorptivity),
    CYAML_FIELD_SEQUENCE_FIXED("normal", CYAML_FLAG_OPTIONAL, struct thm_node, normal, &f64_entry,
                               3),
    CYAML_FIELD_SEQUENCE_FIXED("track_axis", CYAML_FLAG_OPTIONAL, struct thm_node, track_axis,
                               &f64_entry, 3),
    CYAML_FIELD_FLOAT("internal_w", CYAML_FLAG_OPTIONAL, struct thm_node, internal_w),
    CYAML_FIELD_STRING("dissipation_input", CYAML_FLAG_OPTIONAL, struct thm_node, dissipation_input,
                       0),
    NF("initial_c", initial_c),
    CYAML_FIELD_END};
#undef NF
static const cyaml_schema_value_t node_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct thm_node, node_fields)};

static const cyaml_schema_field_t link_fields[] = {
    CYAML_FIELD_STRING("a", CYAML_FLAG_DEFAULT, struct thm_link, a, 1),
    CYAML_FIELD_STRING("b", CYAML_FLAG_DEFAULT, struct thm_link, b, 1),
    CYAML_FIELD_FLOAT("conductance_w_per_k", CYAML_FLAG_DEFAULT, struct thm_link,
                      conductance_w_per_k),
    CYAML_FIELD_END};
static const cyaml_schema_value_t link_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct thm_link, link_fields)};

static const cyaml_schema_field_t heater_fields[] = {
    CYAML_FIELD_STRING("name", CYAML_FLAG_DEFAULT, struct thm_heater, name, 1),
    CYAML_FIELD_STRING("node", CYAML_FLAG_DEFAULT, struct thm_heater, node, 1),
    CYAML_FIELD_FLOAT("power_w", CYAML_FLAG_DEFAULT, struct thm_heater, power_w),
    CYAML_FIELD_FLOAT("on_below_c", CYAML_FLAG_DEFAULT, struct thm_heater, on_below_c),
    CYAML_FIELD_FLOAT("off_above_c", CYAML_FLAG_DEFAULT, struct thm_heater, off_above_c),
    CYAML_FIELD_UINT("hcu", CYAML_FLAG_DEFAULT, struct thm_heater, hcu),
    CYAML_FIELD_BOOL("enabled", CYAML_FLAG_DEFAULT, struct thm_heater, enabled),
    CYAML_FIELD_STRING("shed_input", CYAML_FLAG_OPTIONAL, struct thm_heater, shed_input, 0),
    CYAML_FIELD_END};
static const cyaml_schema_value_t heater_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct thm_heater, heater_fields)};

static const cyaml_schema_field_t diss_fields[] = {
    CYAML_FIELD_STRING("input", CYAML_FLAG_DEFAULT, struct thm_diss, input, 1),
    CYAML_FIELD_STRING("node", CYAML_FLAG_DEFAULT, struct thm_diss, node, 1), CYAML_FIELD_END};
static const cyaml_schema_value_t diss_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct thm_diss, diss_fields)};

const cyaml_schema_field_t thm_params_fields[] = {
    CYAML_FIELD_SEQUENCE_COUNT("nodes", CYAML_FLAG_DEFAULT, struct thm_params, nodes, n_nodes,
                               &node_entry, 1, THM_MAX_NODES),
    CYAML_FIELD_SEQUENCE_COUNT("links", CYAML_FLAG_DEFAULT, struct thm_params, links, n_links,
                               &link_entry, 0, THM_MAX_LINKS),
    CYAML_FIELD_SEQUENCE_COUNT("heaters", CYAML_FLAG_DEFAULT, struct thm_params, heaters, n_heaters,
                               &heater_entry, 0, THM_MAX_HEATERS),
    CYAML_FIELD_SEQUENCE_COUNT("dissipation", CYAML_FLAG_OPTIONAL, struct thm_params, diss, n_diss,
                               &diss_entry, 0, THM_MAX_DISS),
    CYAML_FIELD_UINT("heater_control_units", CYAML_FLAG_DEFAULT, struct thm_params, hcus),
    CYAML_FIELD_FLOAT("open_thermistor_c", CYAML_FLAG_DEFAULT, struct thm_params,
                      open_thermistor_c),
    CYAML_FIELD_END};

static int node_index(const struct thm_params *p, const char *name)
{
    for (unsigned i = 0; i < p->n_nodes; i++)
        if (strcmp(p->nodes[i].name, name) == 0)
            return (int)i;
    return -1;
}

static bool name_ok(const char *s)
{
    if (!*s)
        return false;
    for (; *s; s++)
        if (!((*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') || *s == '_'))
            return false;
    return true;
}

/* The explicit step is stable when dt is well below each node's time constant C / (sum G +
 * radiative conductance at 400 K). */
#define THM_DT_S 2.0

int thm_params_check(const void *pv, char *field, size_t fl, char *why, size_t wl)
{
    const struct thm_params *p = pv;
    for (unsigned i = 0; i < p->n_nodes; i++) {
        const struct thm_node *n = &p->nodes[i];
        snprintf(field, fl, "nodes[%u]", i);
        if (!name_ok(n->name) || node_index(p, n->name) != (int)i) {
            snprintf(why, wl, "node name '%s' must be unique, upper case A-Z 0-9 _", n->name);
            return -1;
        }
        if (n->capacity_j_per_k <= 0.0 || n->radiator_area_m2 < 0.0 || n->emissivity < 0.0 ||
            n->emissivity > 1.0 || n->solar_area_m2 < 0.0 || n->absorptivity < 0.0 ||
            n->absorptivity > 1.0) {
            snprintf(why, wl, "need capacity > 0, areas >= 0, emissivity and absorptivity 0..1");
            return -1;
        }
        double g = 4.0 * 5.670374419e-8 * n->emissivity * n->radiator_area_m2 * pow(400.0, 3);
        for (unsigned k = 0; k < p->n_links; k++)
            if (strcmp(p->links[k].a, n->name) == 0 || strcmp(p->links[k].b, n->name) == 0)
                g += p->links[k].conductance_w_per_k;
        if (g > 0.0 && n->capacity_j_per_k / g < 10.0 * THM_DT_S) {
            snprintf(why, wl,
                     "time constant %.3g s is too short for the 2 s step (needs >= 20 s): raise "
                     "the capacity or lower the conductances",
                     n->capacity_j_per_k / g);
            return -1;
        }
    }
    for (unsigned k = 0; k < p->n_links; k++) {
        snprintf(field, fl, "links[%u]", k);
        if (node_index(p, p->links[k].a) < 0 || node_index(p, p->links[k].b) < 0 ||
            strcmp(p->links[k].a, p->links[k].b) == 0) {
            snprintf(why, wl, "a and b must name two different nodes");
            return -1;
        }
        if (p->links[k].conductance_w_per_k < 0.0) {
            snprintf(why, wl, "conductance must be >= 0");
            return -1;
        }
    }
    if (p->hcus < 1 || p->hcus > THM_MAX_HCUS) {
        snprintf(field, fl, "heater_control_units");
        snprintf(why, wl, "must be 1 to %d", THM_MAX_HCUS);
        return -1;
    }
    for (unsigned k = 0; k < p->n_heaters; k++) {
        const struct thm_heater *h = &p->heaters[k];
        snprintf(field, fl, "heaters[%u]", k);
        if (!name_ok(h->name) || node_index(p, h->node) < 0) {
            snprintf(why, wl, "name must be upper case A-Z 0-9 _, and node a node's name");
            return -1;
        }
        if (h->power_w < 0.0 || h->off_above_c <= h->on_below_c || h->hcu >= p->hcus) {
            snprintf(why, wl,
                     "need power_w >= 0, off_above_c > on_below_c and hcu below "
                     "heater_control_units");
            return -1;
        }
    }
    for (unsigned k = 0; k < p->n_diss; k++) {
        snprintf(field, fl, "dissipation[%u]", k);
        if (node_index(p, p->diss[k].node) < 0) {
            snprintf(why, wl, "node '%s' is not a node's name", p->diss[k].node);
            return -1;
        }
        for (unsigned j = 0; j < k; j++)
            if (strcmp(p->diss[j].input, p->diss[k].input) == 0) {
                snprintf(why, wl,
                         "input '%s' is already mapped (dissipation[%u]): its heat would "
                         "count twice",
                         p->diss[k].input, j);
                return -1;
            }
        for (unsigned i = 0; i < p->n_nodes; i++)
            if (strcmp(p->nodes[i].dissipation_input, p->diss[k].input) == 0) {
                snprintf(why, wl, "input '%s' is already node %s's dissipation_input",
                         p->diss[k].input, p->nodes[i].name);
                return -1;
            }
    }
    return 0;
}

int thm_params_prepare(void *pv, const char *data_dir, char *err, size_t errlen)
{
    struct thm_params *p = pv;
    (void)data_dir;
    (void)err;
    (void)errlen;
    for (unsigned k = 0; k < p->n_links; k++) {
        p->links[k].ia = node_index(p, p->links[k].a);
        p->links[k].ib = node_index(p, p->links[k].b);
    }
    for (unsigned k = 0; k < p->n_heaters; k++)
        p->heaters[k].inode = node_index(p, p->heaters[k].node);
    for (unsigned k = 0; k < p->n_diss; k++)
        p->diss[k].inode = node_index(p, p->diss[k].node);
    return 0;
}

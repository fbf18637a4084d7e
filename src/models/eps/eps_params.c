/* EPS parameter and initial-condition schemas, their semantic checks, and the battery's
 * open-circuit voltage table. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "models/eps/eps_model.h"

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_value_t name_entry = {
    CYAML_VALUE_STRING(CYAML_FLAG_DEFAULT, char[EPS_NAME_LEN], 1, EPS_NAME_LEN - 1)};

static const cyaml_schema_field_t stowed_fields[] = {
    CYAML_FIELD_SEQUENCE_FIXED("normal", CYAML_FLAG_DEFAULT, struct eps_stowed_panel, normal,
                               &f64_entry, 3),
    CYAML_FIELD_UINT("strings", CYAML_FLAG_DEFAULT, struct eps_stowed_panel, strings),
    CYAML_FIELD_END};
static const cyaml_schema_value_t stowed_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct eps_stowed_panel, stowed_fields)};

static const cyaml_schema_field_t array_fields[] = {
    CYAML_FIELD_UINT("strings", CYAML_FLAG_DEFAULT, struct eps_array_params, strings),
    CYAML_FIELD_FLOAT("string_current_a", CYAML_FLAG_DEFAULT, struct eps_array_params,
                      string_current_a),
    CYAML_FIELD_FLOAT("ref_temp_c", CYAML_FLAG_DEFAULT, struct eps_array_params, ref_temp_c),
    CYAML_FIELD_FLOAT("temp_coeff_per_c", CYAML_FLAG_DEFAULT, struct eps_array_params,
                      temp_coeff_per_c),
    CYAML_FIELD_FLOAT("degradation_per_year", CYAML_FLAG_DEFAULT, struct eps_array_params,
                      degradation_per_year),
    CYAML_FIELD_FLOAT("years_in_orbit", CYAML_FLAG_DEFAULT, struct eps_array_params,
                      years_in_orbit),
    CYAML_FIELD_SEQUENCE_COUNT("stowed_panels", CYAML_FLAG_DEFAULT, struct eps_array_params, stowed,
                               n_stowed, &stowed_entry, 1, EPS_MAX_STOWED),
    CYAML_FIELD_SEQUENCE_FIXED("drive_axis", CYAML_FLAG_DEFAULT, struct eps_array_params,
                               drive_axis, &f64_entry, 3),
    CYAML_FIELD_FLOAT("drive_rate_dps", CYAML_FLAG_DEFAULT, struct eps_array_params,
                      drive_rate_dps),
    CYAML_FIELD_STRING("temp_input", CYAML_FLAG_OPTIONAL, struct eps_array_params, temp_input, 0),
    CYAML_FIELD_FLOAT("nominal_temp_c", CYAML_FLAG_DEFAULT, struct eps_array_params,
                      nominal_temp_c),
    CYAML_FIELD_END};

static const cyaml_schema_field_t ocv_fields[] = {
    CYAML_FIELD_FLOAT("soc", CYAML_FLAG_DEFAULT, struct eps_ocv_point, soc),
    CYAML_FIELD_FLOAT("volt_v", CYAML_FLAG_DEFAULT, struct eps_ocv_point, volt_v), CYAML_FIELD_END};
static const cyaml_schema_value_t ocv_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct eps_ocv_point, ocv_fields)};

#define BF(n, s) CYAML_FIELD_FLOAT(n, CYAML_FLAG_DEFAULT, struct eps_battery_params, s)
static const cyaml_schema_field_t battery_fields[] = {
    CYAML_FIELD_UINT("cells", CYAML_FLAG_DEFAULT, struct eps_battery_params, cells),
    BF("capacity_ah", capacity_ah),
    CYAML_FIELD_SEQUENCE_COUNT("ocv_table", CYAML_FLAG_DEFAULT, struct eps_battery_params, ocv,
                               n_ocv, &ocv_entry, 2, EPS_MAX_OCV),
    BF("resistance_ohm_per_cell", resistance_ohm_per_cell),
    BF("temp_coeff_v_per_c", temp_coeff_v_per_c),
    BF("ref_temp_c", ref_temp_c),
    BF("charge_efficiency", charge_efficiency),
    BF("max_charge_a", max_charge_a),
    BF("trickle_a", trickle_a),
    BF("full_soc", full_soc),
    BF("recharge_soc", recharge_soc),
    BF("self_discharge_per_day", self_discharge_per_day),
    CYAML_FIELD_STRING("temp_input", CYAML_FLAG_OPTIONAL, struct eps_battery_params, temp_input, 0),
    BF("nominal_temp_c", nominal_temp_c),
    BF("recond_resistor_ohm", recond_resistor_ohm),
    BF("recond_end_v_per_cell", recond_end_v_per_cell),
    CYAML_FIELD_END};
#undef BF

static const cyaml_schema_field_t shed_group_fields[] = {
    CYAML_FIELD_STRING("name", CYAML_FLAG_DEFAULT, struct eps_shed_group, name, 1),
    CYAML_FIELD_FLOAT("below_v", CYAML_FLAG_DEFAULT, struct eps_shed_group, below_v),
    CYAML_FIELD_FLOAT("restore_v", CYAML_FLAG_DEFAULT, struct eps_shed_group, restore_v),
    CYAML_FIELD_END};
static const cyaml_schema_value_t shed_group_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct eps_shed_group, shed_group_fields)};
static const cyaml_schema_field_t shed_fields[] = {
    CYAML_FIELD_FLOAT("confirm_s", CYAML_FLAG_DEFAULT, struct eps_shed_params, confirm_s),
    CYAML_FIELD_SEQUENCE_COUNT("groups", CYAML_FLAG_DEFAULT, struct eps_shed_params, groups,
                               n_groups, &shed_group_entry, 1, EPS_MAX_SHED),
    CYAML_FIELD_END};

const cyaml_schema_field_t eps_params_fields[] = {
    CYAML_FIELD_MAPPING("solar_array", CYAML_FLAG_DEFAULT, struct eps_params, array, array_fields),
    CYAML_FIELD_MAPPING("battery", CYAML_FLAG_DEFAULT, struct eps_params, battery, battery_fields),
    CYAML_FIELD_FLOAT("bus_voltage_v", CYAML_FLAG_DEFAULT, struct eps_params, bus_voltage_v),
    CYAML_FIELD_FLOAT("discharge_diode_v", CYAML_FLAG_DEFAULT, struct eps_params,
                      discharge_diode_v),
    CYAML_FIELD_FLOAT("base_load_w", CYAML_FLAG_DEFAULT, struct eps_params, base_load_w),
    CYAML_FIELD_SEQUENCE_COUNT("loads", CYAML_FLAG_OPTIONAL, struct eps_params, loads, n_loads,
                               &name_entry, 0, EPS_MAX_LOADS),
    CYAML_FIELD_STRING("eht_firing_input", CYAML_FLAG_OPTIONAL, struct eps_params, eht_firing_input,
                       0),
    CYAML_FIELD_STRING("eht_power_input", CYAML_FLAG_OPTIONAL, struct eps_params, eht_power_input,
                       0),
    CYAML_FIELD_FLOAT("eht_power_w", CYAML_FLAG_DEFAULT, struct eps_params, eht_power_w),
    CYAML_FIELD_MAPPING("shedding", CYAML_FLAG_OPTIONAL, struct eps_params, shed, shed_fields),
    CYAML_FIELD_END};

const cyaml_schema_field_t eps_init_fields[] = {
    CYAML_FIELD_BOOL("stowed", CYAML_FLAG_OPTIONAL, struct eps_init, stowed),
    CYAML_FIELD_FLOAT("soc", CYAML_FLAG_OPTIONAL, struct eps_init, soc),
    CYAML_FIELD_BOOL("sada_hold", CYAML_FLAG_OPTIONAL, struct eps_init, sada_hold),
    CYAML_FIELD_END};

static int bad(char *field, size_t fl, char *why, size_t wl, const char *f, const char *w)
{
    snprintf(field, fl, "%s", f);
    snprintf(why, wl, "%s", w);
    return -1;
}

static bool unit_vec(const double v[3])
{
    return fabs(sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - 1.0) < 1e-6;
}

int eps_params_check(const void *pv, char *field, size_t fl, char *why, size_t wl)
{
    const struct eps_params *p = pv;
    const struct eps_array_params *a = &p->array;
    const struct eps_battery_params *b = &p->battery;
    if (a->strings < 1 || a->strings > 1000)
        return bad(field, fl, why, wl, "solar_array.strings", "must be 1 to 1000");
    if (a->string_current_a <= 0.0)
        return bad(field, fl, why, wl, "solar_array.string_current_a", "must be positive");
    unsigned lit = 0;
    for (unsigned k = 0; k < a->n_stowed; k++) {
        char f[64];
        snprintf(f, sizeof(f), "solar_array.stowed_panels[%u].normal", k);
        if (!unit_vec(a->stowed[k].normal))
            return bad(field, fl, why, wl, f, "must be a unit vector (body axes)");
        snprintf(f, sizeof(f), "solar_array.stowed_panels[%u].strings", k);
        if (a->stowed[k].strings < 1 || a->stowed[k].strings > a->strings)
            return bad(field, fl, why, wl, f, "must be 1 to solar_array.strings");
        lit += a->stowed[k].strings;
    }
    if (lit > a->strings)
        return bad(field, fl, why, wl, "solar_array.stowed_panels",
                   "the stowed panels have more strings than the array (solar_array.strings)");
    if (a->degradation_per_year < 0.0 || a->degradation_per_year >= 1.0 || a->years_in_orbit < 0)
        return bad(field, fl, why, wl, "solar_array.degradation_per_year",
                   "must be 0 to <1 per year (and years_in_orbit >= 0)");
    if (!unit_vec(a->drive_axis))
        return bad(field, fl, why, wl, "solar_array.drive_axis", "must be a unit vector");
    if (a->drive_rate_dps <= 0.0)
        return bad(field, fl, why, wl, "solar_array.drive_rate_dps", "must be positive");
    if (b->cells < 1 || b->cells > 200)
        return bad(field, fl, why, wl, "battery.cells", "must be 1 to 200");
    if (b->capacity_ah <= 0.0)
        return bad(field, fl, why, wl, "battery.capacity_ah", "must be positive");
    for (unsigned i = 0; i < b->n_ocv; i++) {
        if (b->ocv[i].soc < 0.0 || b->ocv[i].soc > 1.0 || b->ocv[i].volt_v <= 0.0 ||
            (i > 0 &&
             (b->ocv[i].soc <= b->ocv[i - 1].soc || b->ocv[i].volt_v < b->ocv[i - 1].volt_v)))
            return bad(field, fl, why, wl, "battery.ocv_table",
                       "points must have soc 0..1 strictly increasing and volt_v positive, "
                       "not decreasing");
    }
    if (b->charge_efficiency <= 0.0 || b->charge_efficiency > 1.0)
        return bad(field, fl, why, wl, "battery.charge_efficiency", "must be in (0, 1]");
    if (b->max_charge_a <= 0.0 || b->trickle_a < 0.0 || b->trickle_a > b->max_charge_a)
        return bad(field, fl, why, wl, "battery.trickle_a",
                   "need max_charge_a > 0 and 0 <= trickle_a <= max_charge_a");
    if (b->full_soc <= 0.5 || b->full_soc > 1.0 || b->recharge_soc >= b->full_soc ||
        b->recharge_soc <= 0.0)
        return bad(field, fl, why, wl, "battery.recharge_soc",
                   "need 0 < recharge_soc < full_soc <= 1 (full_soc > 0.5)");
    if (b->resistance_ohm_per_cell < 0.0 || b->self_discharge_per_day < 0.0 ||
        b->self_discharge_per_day > 0.5)
        return bad(field, fl, why, wl, "battery.self_discharge_per_day",
                   "need resistance >= 0 and self discharge 0 to 0.5 per day");
    if (b->recond_resistor_ohm <= 0.0 || b->recond_end_v_per_cell <= 0.0)
        return bad(field, fl, why, wl, "battery.recond_resistor_ohm",
                   "reconditioning resistor and end voltage must be positive");
    if (p->bus_voltage_v <= 0.0 || p->discharge_diode_v < 0.0 || p->base_load_w < 0.0 ||
        p->eht_power_w < 0.0)
        return bad(field, fl, why, wl, "bus_voltage_v",
                   "bus voltage must be positive; diode drop, base load, EHT power >= 0");
    if (p->shed.n_groups > 0 && (p->shed.confirm_s < 0.0 || p->shed.confirm_s > 3600.0))
        return bad(field, fl, why, wl, "shedding.confirm_s", "must be 0 to 3600 s");
    for (unsigned k = 0; k < p->shed.n_groups; k++) {
        const struct eps_shed_group *g = &p->shed.groups[k];
        char f[64];
        snprintf(f, sizeof(f), "shedding.groups[%u].name", k);
        bool ok = g->name[0] != 0;
        for (const char *c = g->name; *c; c++)
            ok = ok && ((*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_');
        for (unsigned j = 0; j < k; j++)
            ok = ok && strcmp(p->shed.groups[j].name, g->name) != 0;
        if (!ok)
            return bad(field, fl, why, wl, f, "must be unique, upper case A-Z 0-9 _");
        snprintf(f, sizeof(f), "shedding.groups[%u].below_v", k);
        if (g->below_v <= 0.0 || g->below_v >= p->bus_voltage_v)
            return bad(field, fl, why, wl, f, "must be above 0 and below bus_voltage_v");
        snprintf(f, sizeof(f), "shedding.groups[%u].restore_v", k);
        if (g->restore_v <= g->below_v || g->restore_v > p->bus_voltage_v)
            return bad(field, fl, why, wl, f,
                       "must be above below_v (the hysteresis) and at most bus_voltage_v");
    }
    return 0;
}

double eps_ocv(const struct eps_battery_params *b, double soc)
{
    const struct eps_ocv_point *t = b->ocv;
    unsigned n = b->n_ocv;
    if (soc <= t[0].soc)
        return t[0].volt_v;
    for (unsigned i = 1; i < n; i++)
        if (soc <= t[i].soc)
            return t[i - 1].volt_v + (t[i].volt_v - t[i - 1].volt_v) * (soc - t[i - 1].soc) /
                                         (t[i].soc - t[i - 1].soc);
    return t[n - 1].volt_v;
}

double eps_stowed_cos(const struct eps_array_params *a, const double s[3])
{
    double lit = 0.0;
    for (unsigned k = 0; k < a->n_stowed; k++) {
        const double *n = a->stowed[k].normal;
        double c = n[0] * s[0] + n[1] * s[1] + n[2] * s[2];
        if (c > 0.0) /* one-sided: the cells face outward, the back is the wing's substrate */
            lit += (double)a->stowed[k].strings * c;
    }
    return lit / (double)a->strings;
}

/* FDM parameter and initial-condition schemas, semantic checks, and start-up preparation
 * (coefficient files, system inertia with the paper's mass-offset terms). */
#include "models/fdm/fdm_params.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "models/fdm/fdm_mass.h"
#include "models/fdm/fdm_vec.h"

static const cyaml_schema_value_t f64_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};
static const cyaml_schema_value_t name_entry = {
    CYAML_VALUE_STRING(CYAML_FLAG_DEFAULT, char[FDM_NAME_LEN], 1, FDM_NAME_LEN - 1)};

static const cyaml_schema_field_t inertia_fields[] = {
    CYAML_FIELD_FLOAT("xx", CYAML_FLAG_DEFAULT, struct fdm_inertia, xx),
    CYAML_FIELD_FLOAT("yy", CYAML_FLAG_DEFAULT, struct fdm_inertia, yy),
    CYAML_FIELD_FLOAT("zz", CYAML_FLAG_DEFAULT, struct fdm_inertia, zz),
    CYAML_FIELD_FLOAT("xy", CYAML_FLAG_OPTIONAL, struct fdm_inertia, xy),
    CYAML_FIELD_FLOAT("xz", CYAML_FLAG_OPTIONAL, struct fdm_inertia, xz),
    CYAML_FIELD_FLOAT("yz", CYAML_FLAG_OPTIONAL, struct fdm_inertia, yz),
    CYAML_FIELD_END};

static const cyaml_schema_field_t wheel_fields[] = {
    CYAML_FIELD_FLOAT("spin_inertia_kgm2", CYAML_FLAG_DEFAULT, struct fdm_wheel_params,
                      spin_inertia_kgm2),
    CYAML_FIELD_FLOAT("transverse_inertia_kgm2", CYAML_FLAG_DEFAULT, struct fdm_wheel_params,
                      transverse_inertia_kgm2),
    CYAML_FIELD_FLOAT("mass_kg", CYAML_FLAG_DEFAULT, struct fdm_wheel_params, mass_kg),
    CYAML_FIELD_SEQUENCE_FIXED("position_m", CYAML_FLAG_DEFAULT, struct fdm_wheel_params,
                               position_m, &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("spin_axis", CYAML_FLAG_DEFAULT, struct fdm_wheel_params, spin_axis,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("pivot_axis", CYAML_FLAG_DEFAULT, struct fdm_wheel_params,
                               pivot_axis, &f64_entry, 3),
    CYAML_FIELD_FLOAT("nominal_rpm", CYAML_FLAG_OPTIONAL, struct fdm_wheel_params, nominal_rpm),
    CYAML_FIELD_STRING("motor_torque_input", CYAML_FLAG_OPTIONAL, struct fdm_wheel_params,
                       motor_torque_input, 0),
    CYAML_FIELD_STRING("pivot_angle_input", CYAML_FLAG_OPTIONAL, struct fdm_wheel_params,
                       pivot_angle_input, 0),
    CYAML_FIELD_END};
static const cyaml_schema_value_t wheel_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct fdm_wheel_params, wheel_fields)};

static const cyaml_strval_t srp_models[] = {
    {"cannonball", FDM_SRP_CANNONBALL},
    {"flat_plate", FDM_SRP_FLAT_PLATE},
};

static const cyaml_schema_field_t srp_fields[] = {
    CYAML_FIELD_ENUM("model", CYAML_FLAG_DEFAULT, struct fdm_srp_params, model, srp_models,
                     CYAML_ARRAY_LEN(srp_models)),
    CYAML_FIELD_FLOAT("area_m2", CYAML_FLAG_DEFAULT, struct fdm_srp_params, area_m2),
    CYAML_FIELD_FLOAT("cr", CYAML_FLAG_OPTIONAL, struct fdm_srp_params, cr),
    CYAML_FIELD_FLOAT("specular", CYAML_FLAG_OPTIONAL, struct fdm_srp_params, specular),
    CYAML_FIELD_FLOAT("diffuse", CYAML_FLAG_OPTIONAL, struct fdm_srp_params, diffuse),
    CYAML_FIELD_SEQUENCE_FIXED("normal", CYAML_FLAG_OPTIONAL, struct fdm_srp_params, normal,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("cop_offset_m", CYAML_FLAG_DEFAULT, struct fdm_srp_params,
                               cop_offset_m, &f64_entry, 3),
    CYAML_FIELD_END};

static const cyaml_schema_field_t force_fields[] = {
    CYAML_FIELD_STRING("name", CYAML_FLAG_DEFAULT, struct fdm_force_input, name, 1),
    CYAML_FIELD_SEQUENCE_FIXED("lever_m", CYAML_FLAG_OPTIONAL, struct fdm_force_input, lever_m,
                               &f64_entry, 3),
    CYAML_FIELD_END};
static const cyaml_schema_value_t force_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct fdm_force_input, force_fields)};

static const cyaml_schema_field_t set_fields[] = {
    CYAML_FIELD_STRING("name", CYAML_FLAG_DEFAULT, struct fdm_mass_set, name, 1),
    CYAML_FIELD_FLOAT("dry_mass_kg", CYAML_FLAG_DEFAULT, struct fdm_mass_set, dry_mass_kg),
    CYAML_FIELD_MAPPING("inertia_kgm2", CYAML_FLAG_DEFAULT, struct fdm_mass_set, inertia,
                        inertia_fields),
    CYAML_FIELD_MAPPING("propellant_inertia_m2", CYAML_FLAG_OPTIONAL, struct fdm_mass_set,
                        propellant_inertia, inertia_fields),
    CYAML_FIELD_MAPPING("akm_inertia_m2", CYAML_FLAG_OPTIONAL, struct fdm_mass_set, akm_inertia,
                        inertia_fields),
    CYAML_FIELD_FLOAT("damper_tau_s", CYAML_FLAG_OPTIONAL, struct fdm_mass_set, damper_tau_s),
    CYAML_FIELD_END};
static const cyaml_schema_value_t set_entry = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, struct fdm_mass_set, set_fields)};

static const cyaml_schema_field_t drag_fields[] = {
    CYAML_FIELD_FLOAT("area_m2", CYAML_FLAG_DEFAULT, struct fdm_drag_params, area_m2),
    CYAML_FIELD_FLOAT("cd", CYAML_FLAG_DEFAULT, struct fdm_drag_params, cd),
    CYAML_FIELD_STRING("atmosphere_file", CYAML_FLAG_DEFAULT, struct fdm_drag_params,
                       atmosphere_file, 1),
    CYAML_FIELD_END};

const cyaml_schema_field_t fdm_params_fields[] = {
    CYAML_FIELD_FLOAT("dry_mass_kg", CYAML_FLAG_DEFAULT, struct fdm_params, dry_mass_kg),
    CYAML_FIELD_FLOAT("propellant_kg", CYAML_FLAG_DEFAULT, struct fdm_params, propellant_kg),
    CYAML_FIELD_MAPPING("inertia_kgm2", CYAML_FLAG_DEFAULT, struct fdm_params, inertia,
                        inertia_fields),
    CYAML_FIELD_SEQUENCE_COUNT("wheels", CYAML_FLAG_DEFAULT, struct fdm_params, wheels, n_wheels,
                               &wheel_entry, 1, FDM_MAX_WHEELS),
    CYAML_FIELD_MAPPING("srp", CYAML_FLAG_DEFAULT, struct fdm_params, srp, srp_fields),
    CYAML_FIELD_STRING("gravity_file", CYAML_FLAG_DEFAULT, struct fdm_params, gravity_file, 1),
    CYAML_FIELD_INT("gravity_degree", CYAML_FLAG_DEFAULT, struct fdm_params, gravity_degree),
    CYAML_FIELD_INT("gravity_order", CYAML_FLAG_DEFAULT, struct fdm_params, gravity_order),
    CYAML_FIELD_STRING("igrf_file", CYAML_FLAG_DEFAULT, struct fdm_params, igrf_file, 1),
    CYAML_FIELD_INT("igrf_degree", CYAML_FLAG_DEFAULT, struct fdm_params, igrf_degree),
    CYAML_FIELD_FLOAT("orbit_step_s", CYAML_FLAG_DEFAULT, struct fdm_params, orbit_step_s),
    CYAML_FIELD_FLOAT("ephem_interval_s", CYAML_FLAG_DEFAULT, struct fdm_params, ephem_interval_s),
    CYAML_FIELD_FLOAT("field_interval_s", CYAML_FLAG_DEFAULT, struct fdm_params, field_interval_s),
    CYAML_FIELD_SEQUENCE_COUNT("torque_inputs", CYAML_FLAG_OPTIONAL, struct fdm_params,
                               torque_inputs, n_torque_inputs, &name_entry, 0, FDM_MAX_INPUTS),
    CYAML_FIELD_SEQUENCE_COUNT("force_inputs", CYAML_FLAG_OPTIONAL, struct fdm_params, force_inputs,
                               n_force_inputs, &force_entry, 0, FDM_MAX_INPUTS),
    CYAML_FIELD_SEQUENCE_COUNT("dipole_inputs", CYAML_FLAG_OPTIONAL, struct fdm_params,
                               dipole_inputs, n_dipole_inputs, &name_entry, 0, FDM_MAX_INPUTS),
    CYAML_FIELD_SEQUENCE_COUNT("mass_flow_inputs", CYAML_FLAG_OPTIONAL, struct fdm_params,
                               mass_flow_inputs, n_mass_flow_inputs, &name_entry, 0,
                               FDM_MAX_INPUTS),
    CYAML_FIELD_SEQUENCE_COUNT("mass_sets", CYAML_FLAG_OPTIONAL, struct fdm_params, mass_sets,
                               n_mass_sets, &set_entry, 0, FDM_MAX_MASS_SETS),
    CYAML_FIELD_STRING("akm_mass_flow_input", CYAML_FLAG_OPTIONAL, struct fdm_params,
                       akm_mass_flow_input, 0),
    CYAML_FIELD_STRING("burnout_input", CYAML_FLAG_OPTIONAL, struct fdm_params, burnout_input, 0),
    CYAML_FIELD_STRING("deploy_input", CYAML_FLAG_OPTIONAL, struct fdm_params, deploy_input, 0),
    CYAML_FIELD_MAPPING("drag", CYAML_FLAG_OPTIONAL, struct fdm_params, drag, drag_fields),
    CYAML_FIELD_END};

static const cyaml_strval_t orbit_kinds[] = {
    {"geo", FDM_ORBIT_GEO},
    {"kepler", FDM_ORBIT_KEPLER},
    {"state", FDM_ORBIT_STATE},
};
static const cyaml_strval_t att_kinds[] = {
    {"nadir", FDM_ATT_NADIR},
    {"quaternion", FDM_ATT_QUATERNION},
    {"spin_radec", FDM_ATT_SPIN_RADEC},
};

const cyaml_schema_field_t fdm_init_fields[] = {
    CYAML_FIELD_ENUM("orbit", CYAML_FLAG_OPTIONAL, struct fdm_init, orbit, orbit_kinds,
                     CYAML_ARRAY_LEN(orbit_kinds)),
    CYAML_FIELD_FLOAT("lon_deg", CYAML_FLAG_OPTIONAL, struct fdm_init, lon_deg),
    CYAML_FIELD_FLOAT("sma_km", CYAML_FLAG_OPTIONAL, struct fdm_init, sma_km),
    CYAML_FIELD_FLOAT("ecc", CYAML_FLAG_OPTIONAL, struct fdm_init, ecc),
    CYAML_FIELD_FLOAT("inc_deg", CYAML_FLAG_OPTIONAL, struct fdm_init, inc_deg),
    CYAML_FIELD_FLOAT("raan_deg", CYAML_FLAG_OPTIONAL, struct fdm_init, raan_deg),
    CYAML_FIELD_FLOAT("aop_deg", CYAML_FLAG_OPTIONAL, struct fdm_init, aop_deg),
    CYAML_FIELD_FLOAT("ta_deg", CYAML_FLAG_OPTIONAL, struct fdm_init, ta_deg),
    CYAML_FIELD_SEQUENCE_FIXED("r_gcrs_km", CYAML_FLAG_OPTIONAL, struct fdm_init, r_gcrs_km,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("v_gcrs_kms", CYAML_FLAG_OPTIONAL, struct fdm_init, v_gcrs_kms,
                               &f64_entry, 3),
    CYAML_FIELD_ENUM("attitude", CYAML_FLAG_OPTIONAL, struct fdm_init, attitude, att_kinds,
                     CYAML_ARRAY_LEN(att_kinds)),
    CYAML_FIELD_SEQUENCE_FIXED("rpy_deg", CYAML_FLAG_OPTIONAL, struct fdm_init, rpy_deg, &f64_entry,
                               3),
    CYAML_FIELD_SEQUENCE_FIXED("q_gcrs2body", CYAML_FLAG_OPTIONAL, struct fdm_init, q_gcrs2body,
                               &f64_entry, 4),
    CYAML_FIELD_FLOAT("spin_rpm", CYAML_FLAG_OPTIONAL, struct fdm_init, spin_rpm),
    CYAML_FIELD_SEQUENCE_FIXED("spin_axis", CYAML_FLAG_OPTIONAL, struct fdm_init, spin_axis,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_FIXED("w_body_dps", CYAML_FLAG_OPTIONAL, struct fdm_init, w_body_dps,
                               &f64_entry, 3),
    CYAML_FIELD_SEQUENCE_COUNT("wheel_rpm", CYAML_FLAG_OPTIONAL, struct fdm_init, wheel_rpm,
                               n_wheel_rpm, &f64_entry, 0, FDM_MAX_WHEELS),
    CYAML_FIELD_SEQUENCE_FIXED("spin_radec_deg", CYAML_FLAG_OPTIONAL, struct fdm_init,
                               spin_radec_deg, &f64_entry, 2),
    CYAML_FIELD_STRING("mass_set", CYAML_FLAG_OPTIONAL, struct fdm_init, mass_set, 0),
    CYAML_FIELD_FLOAT("akm_propellant_kg", CYAML_FLAG_OPTIONAL, struct fdm_init, akm_propellant_kg),
    CYAML_FIELD_END};

#define BAD(fld, ...)                                                                              \
    do {                                                                                           \
        snprintf(field, fieldlen, "%s", fld);                                                      \
        snprintf(why, whylen, __VA_ARGS__);                                                        \
        return -1;                                                                                 \
    } while (0)

static int range(double v, double lo, double hi)
{
    return isfinite(v) && v >= lo && v <= hi;
}

int fdm_params_check(const void *params, char *field, size_t fieldlen, char *why, size_t whylen)
{
    const struct fdm_params *p = params;
    if (!range(p->dry_mass_kg, 10.0, 20000.0))
        BAD("dry_mass_kg", "must be between 10 and 20000 kg");
    if (!range(p->propellant_kg, 0.0, 20000.0))
        BAD("propellant_kg", "must be between 0 and 20000 kg");
    const struct fdm_inertia *in = &p->inertia;
    if (!range(in->xx, 1e-3, 1e6) || !range(in->yy, 1e-3, 1e6) || !range(in->zz, 1e-3, 1e6))
        BAD("inertia_kgm2", "principal moments xx, yy, zz must be between 0.001 and 1e6 kg m^2");
    if (in->xx + in->yy < in->zz || in->yy + in->zz < in->xx || in->xx + in->zz < in->yy)
        BAD("inertia_kgm2", "moments break the triangle inequality (no real body has them)");
    double m2 = in->xx * in->yy - in->xy * in->xy;
    double det = in->xx * (in->yy * in->zz - in->yz * in->yz) -
                 in->xy * (in->xy * in->zz - in->yz * in->xz) +
                 in->xz * (in->xy * in->yz - in->yy * in->xz);
    if (m2 <= 0.0 || det <= 0.0)
        BAD("inertia_kgm2", "tensor is not positive definite (check the products xy, xz, yz)");
    double wheel_mass = 0.0;
    for (unsigned w = 0; w < p->n_wheels; w++) {
        const struct fdm_wheel_params *wp = &p->wheels[w];
        char f[64];
        snprintf(f, sizeof(f), "wheels[%u]", w);
        if (!range(wp->spin_inertia_kgm2, 1e-5, 10.0))
            BAD(f, "spin_inertia_kgm2 must be between 1e-5 and 10 kg m^2");
        if (!range(wp->transverse_inertia_kgm2, 0.0, 10.0))
            BAD(f, "transverse_inertia_kgm2 must be between 0 and 10 kg m^2");
        if (!range(wp->mass_kg, 0.0, 100.0))
            BAD(f, "mass_kg must be between 0 and 100 kg");
        if (v3_norm(wp->spin_axis) < 1e-6 || v3_norm(wp->pivot_axis) < 1e-6)
            BAD(f, "spin_axis and pivot_axis must be non-zero vectors");
        if (!range(wp->nominal_rpm, -20000.0, 20000.0))
            BAD(f, "nominal_rpm must be between -20000 and 20000");
        for (int i = 0; i < 3; i++)
            if (!range(wp->position_m[i], -10.0, 10.0))
                BAD(f, "position_m components must be within +-10 m");
        wheel_mass += wp->mass_kg;
    }
    if (wheel_mass >= p->dry_mass_kg)
        BAD("wheels", "the wheels weigh more than the dry spacecraft");
    const struct fdm_srp_params *s = &p->srp;
    if (!range(s->area_m2, 0.0, 1000.0))
        BAD("srp.area_m2", "must be between 0 and 1000 m^2");
    if (s->model == FDM_SRP_CANNONBALL && !range(s->cr, 1.0, 2.0))
        BAD("srp.cr", "a cannonball needs Cr between 1 (absorbing) and 2 (mirror)");
    if (s->model == FDM_SRP_FLAT_PLATE) {
        if (!range(s->specular, 0.0, 1.0) || !range(s->diffuse, 0.0, 1.0) ||
            s->specular + s->diffuse > 1.0)
            BAD("srp", "specular and diffuse must be in [0, 1] with a sum of at most 1");
        if (v3_norm(s->normal) < 1e-6)
            BAD("srp.normal", "a flat plate needs a non-zero normal");
    }
    for (int i = 0; i < 3; i++)
        if (!range(s->cop_offset_m[i], -20.0, 20.0))
            BAD("srp.cop_offset_m", "components must be within +-20 m");
    if (p->gravity_degree < 0 || p->gravity_degree > FDM_GRAV_NMAX)
        BAD("gravity_degree", "must be between 0 (central body only) and %d", FDM_GRAV_NMAX);
    if (p->gravity_order < 0 || p->gravity_order > p->gravity_degree)
        BAD("gravity_order", "must be between 0 and gravity_degree");
    if (p->igrf_degree < 1 || p->igrf_degree > FDM_IGRF_NMAX)
        BAD("igrf_degree", "must be between 1 and %d", FDM_IGRF_NMAX);
    if (!range(p->orbit_step_s, 0.01, 600.0) ||
        fabs(p->orbit_step_s * 100.0 - round(p->orbit_step_s * 100.0)) > 1e-6)
        BAD("orbit_step_s", "must be a multiple of 0.01 s between 0.01 and 600 s");
    if (!range(p->ephem_interval_s, 0.0, 86400.0))
        BAD("ephem_interval_s", "must be between 0 (no cache) and 86400 s");
    if (!range(p->field_interval_s, 0.01, 60.0))
        BAD("field_interval_s", "must be between 0.01 and 60 s");
    for (unsigned i = 0; i < p->n_force_inputs; i++)
        for (int k = 0; k < 3; k++)
            if (!range(p->force_inputs[i].lever_m[k], -20.0, 20.0))
                BAD("force_inputs", "lever_m components must be within +-20 m");
    for (unsigned i = 0; i < p->n_mass_sets; i++) {
        const struct fdm_mass_set *m = &p->mass_sets[i];
        char f[64];
        snprintf(f, sizeof(f), "mass_sets[%u]", i);
        for (unsigned j = 0; j < i; j++)
            if (strcmp(p->mass_sets[j].name, m->name) == 0)
                BAD(f, "name '%s' given twice", m->name);
        if (!range(m->dry_mass_kg, wheel_mass + 1.0, 20000.0))
            BAD(f, "dry_mass_kg must exceed the wheels' mass and be at most 20000 kg");
        const struct fdm_inertia *ii = &m->inertia;
        if (!range(ii->xx, 1e-3, 1e6) || !range(ii->yy, 1e-3, 1e6) || !range(ii->zz, 1e-3, 1e6) ||
            ii->xx + ii->yy < ii->zz || ii->yy + ii->zz < ii->xx || ii->xx + ii->zz < ii->yy)
            BAD(f, "inertia_kgm2: moments 0.001..1e6 kg m^2 obeying the triangle inequality");
        const struct fdm_inertia *pi[2] = {&m->propellant_inertia, &m->akm_inertia};
        for (int k = 0; k < 2; k++)
            if (!range(pi[k]->xx, 0.0, 100.0) || !range(pi[k]->yy, 0.0, 100.0) ||
                !range(pi[k]->zz, 0.0, 100.0) || !range(pi[k]->xy, -100.0, 100.0) ||
                !range(pi[k]->xz, -100.0, 100.0) || !range(pi[k]->yz, -100.0, 100.0))
                BAD(f, "propellant_inertia_m2 and akm_inertia_m2: 0..100 m^2 per axis");
        if (!range(m->damper_tau_s, 0.0, 1e7))
            BAD(f, "damper_tau_s must be 0 (none) .. 1e7 s");
    }
    if (p->drag.area_m2 != 0.0 &&
        (!range(p->drag.area_m2, 0.0, 1000.0) || !range(p->drag.cd, 1.0, 4.0)))
        BAD("drag", "area_m2 0..1000 m^2 and cd 1..4");
    return 0;
}

int fdm_params_prepare(void *params, const char *data_dir, char *err, size_t errlen)
{
    struct fdm_params *p = params;
    char path[FDM_PATH_LEN + 512];
    snprintf(path, sizeof(path), "%s/%s", data_dir, p->gravity_file);
    if (fdm_gravity_load(path, &p->grav, err, errlen) != 0)
        return -1;
    if (p->gravity_degree > p->grav.nmax) {
        snprintf(err, errlen, "gravity_degree %d: %s has coefficients to degree %d only",
                 p->gravity_degree, path, p->grav.nmax);
        return -1;
    }
    snprintf(path, sizeof(path), "%s/%s", data_dir, p->igrf_file);
    if (fdm_igrf_load(path, &p->igrf, err, errlen) != 0)
        return -1;

    if (fdm_mass_model(p, &p->inertia, p->dry_mass_kg + p->propellant_kg, &p->att) != 0) {
        snprintf(err, errlen, "wheels: spin inertia too large for the body inertia");
        return -1;
    }
    for (unsigned i = 0; i < p->n_mass_sets; i++) {
        struct fdm_att_model am;
        if (fdm_mass_model(p, &p->mass_sets[i].inertia, p->mass_sets[i].dry_mass_kg, &am) != 0) {
            snprintf(err, errlen, "mass_sets[%u]: spin inertia too large for the body inertia", i);
            return -1;
        }
    }
    memset(&p->atmos, 0, sizeof(p->atmos));
    if (p->drag.area_m2 > 0.0) {
        snprintf(path, sizeof(path), "%s/%s", data_dir, p->drag.atmosphere_file);
        if (fdm_atmos_load(path, &p->atmos, err, errlen) != 0)
            return -1;
    }

    struct fdm_srp_surface *s = &p->surf;
    s->kind = p->srp.model;
    s->area_m2 = p->srp.area_m2;
    s->cr = p->srp.cr;
    s->spec = p->srp.specular;
    s->diff = p->srp.diffuse;
    v3_unit(p->srp.normal, s->normal_b);
    return 0;
}

void fdm_params_release(void *params)
{
    (void)params; /* everything prepare fills lives inside the parameter struct */
}

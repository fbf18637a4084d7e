/* Parameters (spacecraft.yaml section `fdm`) and initial conditions (scenario `initial: fdm:`)
 * of the flight dynamics model, with their libcyaml schemas and checks. Units: SI unless the
 * field name says otherwise (_deg, _rpm, _km). */
#ifndef ARTSS_FDM_PARAMS_H
#define ARTSS_FDM_PARAMS_H

#include <cyaml/cyaml.h>
#include <stddef.h>

#include "models/fdm/fdm_atmos.h"
#include "models/fdm/fdm_attitude.h"
#include "models/fdm/fdm_gravity.h"
#include "models/fdm/fdm_igrf.h"
#include "models/fdm/fdm_srp.h"

#define FDM_MAX_INPUTS    8
#define FDM_NAME_LEN      48 /* a pool name and its terminator */
#define FDM_PATH_LEN      128
#define FDM_MAX_MASS_SETS 4
#define FDM_SET_NAME_LEN  24

struct fdm_inertia {
    double xx, yy, zz, xy, xz, yz; /* tensor elements [kg m^2] (xy is the matrix entry, i.e. minus
                                      the product of inertia integral) */
};

struct fdm_wheel_params {
    double spin_inertia_kgm2;
    double transverse_inertia_kgm2;
    double mass_kg;
    double position_m[3]; /* wheel centre of mass from the body centre of mass, body axes */
    double spin_axis[3];  /* body axes, normalised on load */
    double pivot_axis[3]; /* body axes, normalised on load */
    double nominal_rpm;   /* speed when the scenario gives none */
    char motor_torque_input[FDM_NAME_LEN]; /* pool entry [N m]; "" = free wheel */
    char pivot_angle_input[FDM_NAME_LEN];  /* pool entry [deg]; "" = pivot fixed at 0 */
};

struct fdm_srp_params {
    int model; /* enum fdm_srp_kind */
    double area_m2;
    double cr;
    double specular, diffuse;
    double normal[3];
    double cop_offset_m[3]; /* centre of pressure from the system centre of mass, body axes */
};

/* A mass-property set (docs/leop.md): one configuration of the spacecraft (arrays stowed with
 * the AKM loaded, after burn-out, deployed). The body inertia is the dry inertia plus each
 * propellant's contribution per kilogram (tanks and grain about the centre of mass), so that
 * propellant use moves mass and inertia. */
struct fdm_mass_set {
    char name[FDM_SET_NAME_LEN];
    double dry_mass_kg;                    /* with the wheels, without any propellant */
    struct fdm_inertia inertia;            /* dry body without wheels [kg m^2] */
    struct fdm_inertia propellant_inertia; /* per kg of hydrazine [m^2] */
    struct fdm_inertia akm_inertia;        /* per kg of AKM grain [m^2] */
    double damper_tau_s;                   /* nutation damper relaxation time; 0: none */
};

struct fdm_drag_params {
    double area_m2; /* 0: no drag */
    double cd;
    char atmosphere_file[FDM_PATH_LEN]; /* relative to the data directory */
};

struct fdm_force_input {
    char name[FDM_NAME_LEN]; /* pool prefix: NAME_X/_Y/_Z [N, body axes] */
    double lever_m[3];       /* application point from the centre of mass (torque = lever x F) */
};

struct fdm_params {
    double dry_mass_kg;         /* includes the wheels */
    double propellant_kg;       /* at the start */
    struct fdm_inertia inertia; /* the body without its wheels, about its own centre of mass */
    struct fdm_wheel_params wheels[FDM_MAX_WHEELS];
    unsigned n_wheels;
    struct fdm_srp_params srp;
    char gravity_file[FDM_PATH_LEN];
    int gravity_degree, gravity_order;
    char igrf_file[FDM_PATH_LEN];
    int igrf_degree;
    double orbit_step_s;     /* RK4 step at geostationary radius (scaled with angular rate) */
    double ephem_interval_s; /* Sun/Moon/precession-nutation node spacing (0: every call) */
    double field_interval_s; /* update period of Sun direction, shadow and magnetic field */
    char torque_inputs[FDM_MAX_INPUTS][FDM_NAME_LEN];
    unsigned n_torque_inputs;
    struct fdm_force_input force_inputs[FDM_MAX_INPUTS];
    unsigned n_force_inputs;
    char dipole_inputs[FDM_MAX_INPUTS][FDM_NAME_LEN]; /* magnetic dipoles [A m^2, body] */
    unsigned n_dipole_inputs;
    char mass_flow_inputs[FDM_MAX_INPUTS][FDM_NAME_LEN]; /* propellant use [kg/s] */
    unsigned n_mass_flow_inputs;
    /* LEOP (optional): mass-property sets and the events that switch them, the AKM grain's
     * mass flow (kept apart from the hydrazine), drag. */
    struct fdm_mass_set mass_sets[FDM_MAX_MASS_SETS];
    unsigned n_mass_sets;
    char akm_mass_flow_input[FDM_NAME_LEN]; /* [kg/s] */
    char burnout_input[FDM_NAME_LEN];       /* > 0.5 once the AKM has burnt out */
    char deploy_input[FDM_NAME_LEN];        /* > 0.5 once the solar array is deployed */
    struct fdm_drag_params drag;

    /* Filled by fdm_params_prepare (not in the schema). */
    struct fdm_gravity grav;
    struct fdm_igrf igrf;
    struct fdm_att_model att;
    struct fdm_srp_surface surf;
    struct fdm_atmos atmos;
};

enum fdm_orbit_kind { FDM_ORBIT_DEFAULT = 0, FDM_ORBIT_GEO, FDM_ORBIT_KEPLER, FDM_ORBIT_STATE };
enum fdm_att_kind { FDM_ATT_NADIR = 0, FDM_ATT_QUATERNION, FDM_ATT_SPIN_RADEC };

#define FDM_DEFAULT_LON_DEG 116.0

struct fdm_init {
    int orbit; /* enum fdm_orbit_kind; absent: geostationary at 116 deg E */
    double lon_deg;
    double sma_km, ecc, inc_deg, raan_deg, aop_deg, ta_deg; /* true equator/equinox of date */
    double r_gcrs_km[3], v_gcrs_kms[3];
    int attitude; /* enum fdm_att_kind */
    double rpy_deg[3];
    double q_gcrs2body[4];
    double spin_rpm;
    double spin_axis[3]; /* body axes */
    double w_body_dps[3];
    double wheel_rpm[FDM_MAX_WHEELS];
    unsigned n_wheel_rpm;
    double spin_radec_deg[2];        /* attitude spin_radec: the spin axis's right ascension and
                                        declination (GCRS); the body's ref axis then lies in the plane of
                                        the spin axis and the celestial pole */
    char mass_set[FDM_SET_NAME_LEN]; /* "" = the fixed inertia of the fdm section */
    double akm_propellant_kg;        /* AKM grain at the start (mass sets only) */
};

extern const cyaml_schema_field_t fdm_params_fields[];
extern const cyaml_schema_field_t fdm_init_fields[];

int fdm_params_check(const void *params, char *field, size_t fieldlen, char *why, size_t whylen);
int fdm_params_prepare(void *params, const char *data_dir, char *err, size_t errlen);
void fdm_params_release(void *params);

#endif

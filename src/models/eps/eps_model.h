/* The electrical power subsystem model (`eps`, 2 s): solar array with its drive, battery, charge
 * regulator and power supply electronics, and the bus whose load is the sum of the power the
 * other models declare (docs/models/eps.md). Parameters, state and pool bindings are exposed so
 * that unit tests can drive the model without the scheduler. */
#ifndef ARTSS_EPS_MODEL_H
#define ARTSS_EPS_MODEL_H

#include <stdbool.h>

#include "kernel/model.h"

#define EPS_NAME_LEN   48
#define EPS_MAX_LOADS  16
#define EPS_MAX_OCV    16
#define EPS_MAX_STOWED 8
#define EPS_MAX_SHED   4
#define EPS_SHED_NAME  16

extern const struct model_def eps_model;

enum eps_mode {
    EPS_DISCHARGE = 0, /* battery supplies the bus (eclipse, or load above the array) */
    EPS_CHARGE,        /* sunlight recharge through the charge regulator */
    EPS_TRICKLE,       /* battery full, kept there by a small current */
    EPS_EHT,           /* battery off the array, feeding the EHTs; array alone on the bus */
    EPS_RECOND,        /* reconditioning: deep discharge through the resistor */
    EPS_PULLUP,        /* reconditioning: battery pull-up assembly recharges at full rate */
};

struct eps_ocv_point {
    double soc;    /* state of charge 0..1 */
    double volt_v; /* open-circuit cell voltage at the reference temperature */
};

/* A panel of the stowed array that faces outward: lit from one side only, cos = max(0, n . s). */
struct eps_stowed_panel {
    double normal[3]; /* outward normal, body axes */
    unsigned strings; /* strings on that panel */
};

struct eps_array_params {
    unsigned strings;
    double string_current_a; /* per string at 1 AU, normal incidence, ref temperature, BOL */
    double ref_temp_c;
    double temp_coeff_per_c;     /* relative change of string current per degC (negative) */
    double degradation_per_year; /* relative loss of output per year in orbit */
    double years_in_orbit;
    struct eps_stowed_panel stowed[EPS_MAX_STOWED]; /* outer panels of the stowed wings */
    unsigned n_stowed;
    double drive_axis[3];          /* solar array drive rotation axis, body axes */
    double drive_rate_dps;         /* tracking rate limit */
    char temp_input[EPS_NAME_LEN]; /* pool entry [degC]; "" = nominal_temp_c */
    double nominal_temp_c;
};

struct eps_battery_params {
    unsigned cells;
    double capacity_ah;
    struct eps_ocv_point ocv[EPS_MAX_OCV];
    unsigned n_ocv;
    double resistance_ohm_per_cell;
    double temp_coeff_v_per_c; /* per cell */
    double ref_temp_c;
    double charge_efficiency; /* charge stored / charge put in, while charging */
    double max_charge_a;      /* charge regulator limit (also the pull-up rate) */
    double trickle_a;
    double full_soc;     /* charge ends (trickle begins) at this state of charge */
    double recharge_soc; /* trickle returns to charge below this */
    double self_discharge_per_day;
    char temp_input[EPS_NAME_LEN];
    double nominal_temp_c;
    double recond_resistor_ohm;
    double recond_end_v_per_cell;
};

/* One undervoltage shedding group: the loads on one switched line of the PCU. */
struct eps_shed_group {
    char name[EPS_SHED_NAME]; /* EPS.SHED.<name>, read by the models on that line */
    double below_v;           /* shed when the bus stays below this for confirm_s */
    double restore_v;         /* EPS_SHED_RESTORE is refused while the bus is below this */
};

struct eps_shed_params {
    double confirm_s; /* the bus must stay below a group's threshold this long */
    struct eps_shed_group groups[EPS_MAX_SHED];
    unsigned n_groups;
};

struct eps_params {
    struct eps_array_params array;
    struct eps_battery_params battery;
    double bus_voltage_v;                    /* shunt-regulated bus in sunlight */
    double discharge_diode_v;                /* battery to bus drop while discharging */
    double base_load_w;                      /* platform units not modelled elsewhere */
    char loads[EPS_MAX_LOADS][EPS_NAME_LEN]; /* pool entries [W] summed into the bus load */
    unsigned n_loads;
    char eht_firing_input[EPS_NAME_LEN]; /* pool entry, > 0.5 = EHTs firing; "" = none */
    char eht_power_input[EPS_NAME_LEN];  /* pool entry [W]; "" = eht_power_w in EHT mode */
    double eht_power_w;
    struct eps_shed_params shed; /* `shedding`; absent = no undervoltage shedding */
};

struct eps_init {
    bool stowed;    /* true in transfer orbit; absent = deployed on station */
    double soc;     /* 0 or absent = full (1.0) */
    bool sada_hold; /* true: drive stopped; absent = tracking the Sun */
};

struct eps_io {
    pool_id illum, sun_b[3], sa_temp, batt_temp, loads[EPS_MAX_LOADS], eht_fire, eht_power;
    pool_id eht_demand;
    pool_id shed[EPS_MAX_SHED], shed_mask, shed_count;
    pool_id mode, sa_current, sa_power, sa_angle, sa_cos, sa_deployed, sa_track, sa_strings, batt_v,
        batt_i, batt_soc, batt_dod, batt_dod_last, batt_temp_out, batt_heat, batt_cells, bus_v,
        bus_load, bus_i, shunt, undervolt, eht_mode_cmd, sun_dist, soc_min, uv_count;
};

struct eps_state {
    int mode;
    bool deployed, sada_track, eht_cmd, recond;
    double sada_rad;
    double soc;
    double dod_max, dod_last;
    double batt_v, batt_i;
    unsigned strings_lost, cells_shorted;
    double sun_au; /* refreshed hourly */
    double sun_t_s;
    double soc_min;  /* lowest state of charge since reset (EPS.BATT.SOC_MIN) */
    double uv_count; /* undervoltage onsets since reset (EPS.BUS.UV_COUNT) */
    bool uv_prev;    /* the last step's undervoltage flag */
    double bus_v;    /* the last step's bus voltage (the restore command checks it) */
    bool shed[EPS_MAX_SHED];
    double below_s[EPS_MAX_SHED]; /* how long the bus has been below each group's threshold */
    double shed_count;            /* groups shed since reset (EPS.SHED.COUNT) */
};

int eps_params_check(const void *params, char *field, size_t fieldlen, char *why, size_t whylen);
extern const cyaml_schema_field_t eps_params_fields[];
extern const cyaml_schema_field_t eps_init_fields[];

/* Open-circuit cell voltage at state of charge soc (table interpolation, clamped). */
double eps_ocv(const struct eps_battery_params *b, double soc);
/* The stowed array's equivalent incidence for the Sun unit vector s (body axes): the sum over
 * its panels of strings x max(0, normal . s), over all the array's strings. */
double eps_stowed_cos(const struct eps_array_params *a, const double s[3]);

#endif

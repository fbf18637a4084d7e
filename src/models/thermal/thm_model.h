/* The thermal control subsystem model (`thermal`, 2 s): a lumped node network (heat capacities,
 * conductive links, radiation to space, absorbed sunlight from the Sun direction and the
 * illuminated fraction, internal dissipation from other models) with heaters switched by
 * thermostats through heater control units (docs/models/thermal.md). */
#ifndef ARTSS_THM_MODEL_H
#define ARTSS_THM_MODEL_H

#include <stdbool.h>

#include "kernel/model.h"

#define THM_MAX_NODES   16
#define THM_MAX_LINKS   32
#define THM_MAX_HEATERS 16
#define THM_MAX_HCUS    4
#define THM_MAX_DISS    24
#define THM_NAME_LEN    24
#define THM_ENTRY_LEN   48

extern const struct model_def thermal_model;

struct thm_node {
    char name[THM_NAME_LEN];
    double capacity_j_per_k;
    double radiator_area_m2, emissivity;   /* radiation to deep space (3 K) */
    double solar_area_m2, absorptivity;    /* sunlit area and its solar absorptance */
    double normal[3];                      /* sunlit face normal, body axes */
    double track_axis[3];                  /* nonzero: face turns about it to face the Sun */
    double internal_w;                     /* constant dissipation */
    char dissipation_input[THM_ENTRY_LEN]; /* pool entry [W] added to the node; "" = none */
    double initial_c;
};

struct thm_link {
    char a[THM_NAME_LEN], b[THM_NAME_LEN];
    double conductance_w_per_k;
    int ia, ib; /* resolved by prepare() */
};

struct thm_heater {
    char name[THM_NAME_LEN];
    char node[THM_NAME_LEN];
    double power_w;
    double on_below_c, off_above_c; /* thermostat band on the node's thermistor */
    unsigned hcu;                   /* heater control unit it hangs on */
    bool enabled;                   /* at start */
    char shed_input[THM_ENTRY_LEN]; /* pool entry, > 0.5 = its supply line shed; "" = none */
    int inode;                      /* resolved by prepare() */
};

/* One unit's dissipation: the pool entry [W] it publishes (its electrical draw, all of which
 * ends as heat) heats the node it is mounted on. */
struct thm_diss {
    char input[THM_ENTRY_LEN];
    char node[THM_NAME_LEN];
    int inode; /* resolved by prepare() */
};

struct thm_params {
    struct thm_node nodes[THM_MAX_NODES];
    unsigned n_nodes;
    struct thm_link links[THM_MAX_LINKS];
    unsigned n_links;
    struct thm_heater heaters[THM_MAX_HEATERS];
    unsigned n_heaters;
    struct thm_diss diss[THM_MAX_DISS];
    unsigned n_diss;
    unsigned hcus;
    double open_thermistor_c; /* what a failed (open) thermistor reads */
};

struct thm_io {
    pool_id illum, sun_b[3], diss[THM_MAX_NODES], unit_diss[THM_MAX_DISS];
    pool_id temp[THM_MAX_NODES], htr_on[THM_MAX_HEATERS], htr_en[THM_MAX_HEATERS],
        hcu_en[THM_MAX_HCUS], power, htr_shed[THM_MAX_HEATERS];
};

enum thm_stuck { THM_OK = 0, THM_STUCK_ON, THM_STUCK_OFF };

struct thm_state {
    double t_k[THM_MAX_NODES];
    bool htr_on[THM_MAX_HEATERS], htr_en[THM_MAX_HEATERS], hcu_en[THM_MAX_HCUS];
    int stuck[THM_MAX_HEATERS];
    bool sensor_failed[THM_MAX_NODES];
    double sun_au, sun_t_s;
};

/* The thermistor reading of node i [degC]. */
double thm_reading_c(const struct thm_state *st, const struct thm_params *p, unsigned i);

#endif

/* The TC&R subsystem model (`tcrs`, 2 s): the switching status of the telemetry, command and
 * ranging units (receivers, command decoders, transmitters, beacons) and their power draw. The
 * command and telemetry processing itself is the kernel's (src/tmtc); this model is what an
 * operator switches and sees (docs/models/tcrs.md). */
#ifndef ARTSS_TCRS_MODEL_H
#define ARTSS_TCRS_MODEL_H

#include <stdbool.h>

#include "kernel/model.h"

#define TCRS_MAX_UNITS 16
#define TCRS_NAME_LEN  24

extern const struct model_def tcrs_model;

struct tcrs_unit {
    char name[TCRS_NAME_LEN]; /* e.g. RX1, CMD_DEC1, TX1, BEACON1 */
    double power_w;           /* drawn from the bus while on */
    bool on;                  /* at start */
    bool essential;           /* cannot be switched off by command (a receiver the spacecraft
                                 must keep to stay commandable) */
    char shed_input[48];      /* pool entry, > 0.5 = its supply line shed (EPS); "" = none */
};

struct tcrs_params {
    struct tcrs_unit units[TCRS_MAX_UNITS];
    unsigned n_units;
};

struct tcrs_io {
    pool_id on[TCRS_MAX_UNITS], power, shed[TCRS_MAX_UNITS];
};

struct tcrs_state {
    bool on[TCRS_MAX_UNITS];
    bool failed[TCRS_MAX_UNITS];
    bool shed[TCRS_MAX_UNITS]; /* supply line open: off, and TCRS_ON refused */
};

#endif

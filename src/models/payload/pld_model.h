/* The payload subsystem model (`payload`, 250 ms): a Ku-band transponder with receivers and
 * channels whose TWTAs are switched on and off, set by gain step, and warm up with their
 * dissipation (docs/models/payload.md). With the transponder interface (src/iface/xpd.c)
 * enabled, the telemetry comes from the hardware and commands go to it; the exchange with the
 * interface is only through the PLD.HW.* and PLD.HWQ.* pool entries listed here, and the model
 * takes over whenever the link is lost. */
#ifndef ARTSS_PLD_MODEL_H
#define ARTSS_PLD_MODEL_H

#include <stdbool.h>

#include "kernel/model.h"

#define PLD_MAX_RX  4
#define PLD_MAX_CH  12
#define PLD_QUEUE   8 /* hardware commands waiting for the interface (ring) */
#define PLD_DEV_LEN 128

extern const struct model_def payload_model;

enum pld_twta { PLD_TWTA_OFF = 0, PLD_TWTA_ON = 1, PLD_TWTA_TRIPPED = 2 };
enum pld_link { PLD_LINK_DISABLED = 0, PLD_LINK_OK = 1, PLD_LINK_LOST = 2 };
enum pld_hwcmd { PLD_HW_RX = 1, PLD_HW_TWTA = 2, PLD_HW_GAIN = 3 };

struct pld_params {
    unsigned receivers, channels;
    double receiver_power_w;
    double equipment_power_w; /* payload units not modelled one by one, on with any receiver */
    double twta_sat_rf_w;     /* RF output at the top gain step (saturation) */
    double twta_efficiency;   /* RF out / DC in above the idle power */
    double twta_idle_w;       /* cathode heater and electronic power conditioner */
    unsigned gain_steps;      /* steps 0 .. gain_steps-1; the top one saturates */
    double gain_step_db;
    double twta_thermal_r_k_per_w; /* helix temperature rise over the baseplate per dissipated W */
    double twta_tau_s;             /* thermal time constant of the tube */
    char baseplate_input[48];      /* pool entry [degC]; "" = baseplate_c */
    char shed_input[48]; /* pool entry, > 0.5 = the payload's supply line is shed; "" = none */
    double baseplate_c;
    double link_timeout_s;  /* wall time without a valid reply before the link is lost */
    double poll_interval_s; /* wall time between status polls */
};

/* The scenario's serial link settings (initial.payload.link); read by the interface. */
struct pld_link_cfg {
    bool enabled;
    char device[PLD_DEV_LEN];
    unsigned baud;
    int parity; /* 0 none, 1 even, 2 odd */
    unsigned stop_bits;
};

struct pld_init {
    bool operational; /* receiver 1 and every TWTA on at the top gain step; absent = all off */
    struct pld_link_cfg link;
};

struct pld_io {
    pool_id baseplate, shed_in;
    pool_id rx_on[PLD_MAX_RX], twta[PLD_MAX_CH], gain[PLD_MAX_CH], rf[PLD_MAX_CH], temp[PLD_MAX_CH],
        power, heat, equip, source, link;
    /* written by the interface */
    pool_id hw_link, hw_rx[PLD_MAX_RX], hw_twta[PLD_MAX_CH], hw_gain[PLD_MAX_CH], hw_rf[PLD_MAX_CH],
        hw_temp[PLD_MAX_CH], hw_dc[PLD_MAX_CH];
    /* written by the model, read by the interface */
    pool_id q_head, q_code[PLD_QUEUE], q_arg1[PLD_QUEUE], q_arg2[PLD_QUEUE], hw_cut;
};

struct pld_state {
    bool rx_on[PLD_MAX_RX];
    int twta[PLD_MAX_CH];
    unsigned gain[PLD_MAX_CH];
    bool tripped[PLD_MAX_CH];
    double temp_c[PLD_MAX_CH];
    double q_head; /* commands queued since reset */
    bool link_cut;
    int last_link;
    bool shed; /* supply line open (EPS undervoltage shedding): everything off, on refused */
};

/* RF output [W] of a TWTA that is on at gain step g. */
double pld_rf_w(const struct pld_params *p, unsigned g);

#endif

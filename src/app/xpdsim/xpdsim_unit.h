/* The emulated transponder behind artss-xpdsim: receivers, TWTA channels with gain steps and tube
 * temperatures that follow their dissipation in wall-clock time, and the handling of one request
 * line of the M&C protocol (docs/transponder-link.md). */
#ifndef ARTSS_XPDSIM_UNIT_H
#define ARTSS_XPDSIM_UNIT_H

#include <stddef.h>

#include "iface/xpd_proto.h"

struct xps_unit {
    struct xpd_status st;
    unsigned gain_steps;
    double sat_rf_w, efficiency, idle_w, step_db;
    double base_c, r_k_per_w, tau_s;
};

void xps_init(struct xps_unit *u, unsigned nrx, unsigned nch, unsigned gain);
/* Advances the tube temperatures by dt seconds and refreshes RF and DC power. */
void xps_advance(struct xps_unit *u, double dt);
/* Handles one request body (already unframed); writes the reply body. Returns 0, or -1 when the
 * request gets no reply (it could not be parsed at all). */
int xps_handle(struct xps_unit *u, char *body, char *reply, size_t len);

#endif

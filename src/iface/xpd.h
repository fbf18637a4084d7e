/* The transponder interface (the paper's XPDIU): the I/O-side end of the serial link to a real
 * Ku-band transponder's monitor-and-control port (or to artss-xpdsim on a pseudo-terminal).
 * Every loop iteration of the I/O thread, xpd_poll() sends the payload commands the payload model
 * queued (PLD.HWQ.*), polls the transponder's status, and writes what it hears into the
 * PLD.HW.* pool entries under the simulation lock; it reports the link as OK, or LOST when no
 * valid reply came for link_timeout_s, when replies are garbled, or when the device fails, and
 * logs each change. It never blocks: the device is non-blocking and re-opened once a second
 * while closed. The payload model never touches the device (docs/transponder-link.md). */
#ifndef ARTSS_XPD_H
#define ARTSS_XPD_H

#include <stdbool.h>
#include <stdint.h>

#include "iface/xpd_proto.h"
#include "kernel/sim.h"
#include "models/payload/pld_model.h"

#define XPD_MAX_BAD_IN_ROW 3 /* garbled lines in a row that count as a lost link */

struct xpd_link {
    struct sim *sim;
    bool enabled;
    char device[PLD_DEV_LEN];
    const char *device_override; /* --xpd-device: enables the link on this device */
    unsigned baud, stop_bits;
    int parity;
    double timeout_s, poll_s;
    unsigned nrx, nch;

    int fd;
    uint64_t generation;
    bool bound;
    pool_id hw_link, hw_cut, q_head, q_code[PLD_QUEUE], q_arg1[PLD_QUEUE], q_arg2[PLD_QUEUE];
    pool_id hw_rx[PLD_MAX_RX], hw_twta[PLD_MAX_CH], hw_gain[PLD_MAX_CH], hw_rf[PLD_MAX_CH],
        hw_temp[PLD_MAX_CH], hw_dc[PLD_MAX_CH];
    double q_tail;

    int state; /* enum pld_link */
    const char *why_lost;
    int64_t last_ok_ns, last_poll_ns, last_open_ns; /* CLOCK_MONOTONIC */
    bool open_failed_logged;
    unsigned seq;
    int bad_in_row;
    char in[XPD_LINE_MAX * 2];
    size_t inlen;
    uint64_t replies, garbled, naks, sent, dropped;
};

/* Reads the link settings of the current core (initial.payload.link, or device_override when
 * not NULL). Returns 0 (the link may be disabled: then xpd_poll does nothing), or -1 with a
 * reason when the settings are unusable. */
int xpd_open(struct xpd_link *x, struct sim *sim, const char *device_override, char *err,
             unsigned errlen);
void xpd_poll(struct xpd_link *x);
void xpd_close(struct xpd_link *x);

#endif

/* The emulated transponder's behaviour and its request handling. */
#include "xpdsim_unit.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void xps_init(struct xps_unit *u, unsigned nrx, unsigned nch, unsigned gain)
{
    memset(u, 0, sizeof(*u));
    u->st.nrx = nrx;
    u->st.nch = nch;
    u->gain_steps = 16;
    u->sat_rf_w = 50.0;
    u->efficiency = 0.55;
    u->idle_w = 15.0;
    u->step_db = 1.0;
    u->base_c = 30.0; /* a bench transponder runs warmer than the model's baseplate */
    u->r_k_per_w = 0.25;
    u->tau_s = 60.0;
    u->st.rx_on[0] = true;
    for (unsigned c = 0; c < nch; c++) {
        u->st.twta_on[c] = true;
        u->st.gain[c] = gain;
        u->st.temp_c[c] = u->base_c;
    }
    xps_advance(u, 0.0);
}

void xps_advance(struct xps_unit *u, double dt)
{
    for (unsigned c = 0; c < u->st.nch; c++) {
        double rf = 0.0, dc = 0.0;
        if (u->st.twta_on[c]) {
            rf = u->sat_rf_w *
                 pow(10.0, -(double)(u->gain_steps - 1 - u->st.gain[c]) * u->step_db / 10.0);
            dc = u->idle_w + rf / u->efficiency;
        }
        u->st.rf_w[c] = rf;
        u->st.dc_w[c] = dc;
        double target = u->base_c + u->r_k_per_w * (dc - rf);
        u->st.temp_c[c] += (target - u->st.temp_c[c]) * (1.0 - exp(-dt / u->tau_s));
    }
}

static int uarg(const char *s, unsigned lo, unsigned hi, unsigned *v)
{
    char *end;
    unsigned long x = strtoul(s, &end, 10);
    if (*s == 0 || *end != 0 || x < lo || x > hi)
        return -1;
    *v = (unsigned)x;
    return 0;
}

int xps_handle(struct xps_unit *u, char *body, char *reply, size_t len)
{
    char *f[XPD_MAX_FIELDS];
    int n = xpd_split(body, f, XPD_MAX_FIELDS);
    unsigned seq, a, b;
    if (n < 2 || uarg(f[1], 0, 65535, &seq) != 0)
        return -1;
    if (strcmp(f[0], "Q") == 0 && n == 2)
        return xpd_format_status(seq, &u->st, reply, len) > 0 ? 0 : -1;
    const char *why = NULL;
    if (n != 4 || uarg(f[3], 0, 63, &b) != 0)
        why = "bad arguments";
    else if (strcmp(f[0], "RX") == 0) {
        if (uarg(f[2], 1, u->st.nrx, &a) != 0 || b > 1)
            why = "no such receiver or state";
        else
            u->st.rx_on[a - 1] = b == 1;
    } else if (strcmp(f[0], "TWTA") == 0) {
        if (uarg(f[2], 1, u->st.nch, &a) != 0 || b > 1)
            why = "no such channel or state";
        else
            u->st.twta_on[a - 1] = b == 1;
    } else if (strcmp(f[0], "GAIN") == 0) {
        if (uarg(f[2], 1, u->st.nch, &a) != 0 || b >= u->gain_steps)
            why = "no such channel or gain step";
        else
            u->st.gain[a - 1] = b;
    } else {
        why = "unknown request";
    }
    if (why != NULL)
        snprintf(reply, len, "N,%u,%s", seq, why);
    else {
        xps_advance(u, 0.0);
        snprintf(reply, len, "A,%u", seq);
    }
    return 0;
}

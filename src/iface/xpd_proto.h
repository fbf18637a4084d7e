/* The transponder monitor-and-control protocol (docs/transponder-link.md): ASCII lines
 * "$BODY*CC\r\n" where CC is the XOR of the BODY bytes in two upper-case hex digits and BODY is
 * comma-separated fields. Shared by the simulator's link (xpd.c) and the emulator
 * (artss-xpdsim), so both ends agree by construction; the format is documented for real
 * hardware. Pure functions: no I/O here. */
#ifndef ARTSS_XPD_PROTO_H
#define ARTSS_XPD_PROTO_H

#include <stdbool.h>
#include <stddef.h>

#define XPD_LINE_MAX   512 /* longest line either side sends, "$...*CC\r\n" included */
#define XPD_MAX_FIELDS 72
#define XPD_MAX_RX     4
#define XPD_MAX_CH     12

/* Frames BODY into out as "$BODY*CC\r\n". Returns the length, or 0 if it does not fit. */
size_t xpd_frame(const char *body, char *out, size_t outlen);

/* Checks one received line (without its line end) and copies its body into body.
 * Returns 0, -1 if it is not framed ("$...*CC"), -2 if the checksum is wrong. */
int xpd_unframe(const char *line, char *body, size_t bodylen);

/* Splits body in place at commas; returns the number of fields (at most max). */
int xpd_split(char *body, char **fields, int max);

/* The transponder's status, as the S reply carries it. */
struct xpd_status {
    unsigned nrx, nch;
    bool rx_on[XPD_MAX_RX];
    bool twta_on[XPD_MAX_CH];
    unsigned gain[XPD_MAX_CH];
    double rf_w[XPD_MAX_CH], temp_c[XPD_MAX_CH], dc_w[XPD_MAX_CH];
};

/* "S,seq,nrx,rx...,nch,{twta,gain,rf_w,temp_c,dc_w}..." */
size_t xpd_format_status(unsigned seq, const struct xpd_status *s, char *body, size_t len);
/* Parses the fields of an S reply (fields[0] == "S"). Returns 0, or -1 if malformed. */
int xpd_parse_status(char **f, int n, unsigned *seq, struct xpd_status *s);

#endif

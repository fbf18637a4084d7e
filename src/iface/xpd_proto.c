/* Framing, checksums and the status reply of the transponder M&C protocol. */
#include "iface/xpd_proto.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned xor_sum(const char *s, size_t n)
{
    unsigned c = 0;
    for (size_t i = 0; i < n; i++)
        c ^= (unsigned char)s[i];
    return c;
}

size_t xpd_frame(const char *body, char *out, size_t outlen)
{
    size_t n = strlen(body);
    if (n + 7 > outlen || n + 7 > XPD_LINE_MAX)
        return 0;
    int w = snprintf(out, outlen, "$%s*%02X\r\n", body, xor_sum(body, n));
    return w > 0 ? (size_t)w : 0;
}

static int hexval(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

int xpd_unframe(const char *line, char *body, size_t bodylen)
{
    size_t n = strlen(line);
    while (n > 0 && (line[n - 1] == '\r' || line[n - 1] == '\n'))
        n--;
    if (n < 4 || line[0] != '$' || line[n - 3] != '*')
        return -1;
    int h = hexval(line[n - 2]), l = hexval(line[n - 1]);
    if (h < 0 || l < 0)
        return -1;
    size_t bl = n - 4;
    if (bl + 1 > bodylen)
        return -1;
    if (xor_sum(line + 1, bl) != (unsigned)(h * 16 + l))
        return -2;
    memcpy(body, line + 1, bl);
    body[bl] = 0;
    return 0;
}

int xpd_split(char *body, char **fields, int max)
{
    int n = 0;
    char *p = body;
    while (n < max) {
        fields[n++] = p;
        char *c = strchr(p, ',');
        if (c == NULL)
            break;
        *c = 0;
        p = c + 1;
    }
    return n;
}

size_t xpd_format_status(unsigned seq, const struct xpd_status *s, char *body, size_t len)
{
    size_t o = 0;
    int w = snprintf(body, len, "S,%u,%u", seq, s->nrx);
    for (unsigned r = 0; w > 0 && r < s->nrx; r++) {
        o += (size_t)w;
        w = o < len ? snprintf(body + o, len - o, ",%d", s->rx_on[r] ? 1 : 0) : -1;
    }
    if (w > 0) {
        o += (size_t)w;
        w = o < len ? snprintf(body + o, len - o, ",%u", s->nch) : -1;
    }
    for (unsigned c = 0; w > 0 && c < s->nch; c++) {
        o += (size_t)w;
        w = o < len ? snprintf(body + o, len - o, ",%d,%u,%.2f,%.2f,%.2f", s->twta_on[c] ? 1 : 0,
                               s->gain[c], s->rf_w[c], s->temp_c[c], s->dc_w[c])
                    : -1;
    }
    if (w <= 0 || o + (size_t)w >= len)
        return 0;
    return o + (size_t)w;
}

static int num(const char *s, double lo, double hi, double *v)
{
    char *end;
    if (*s == 0)
        return -1;
    *v = strtod(s, &end);
    return *end == 0 && *v >= lo && *v <= hi ? 0 : -1;
}

int xpd_parse_status(char **f, int n, unsigned *seq, struct xpd_status *s)
{
    double v;
    memset(s, 0, sizeof(*s));
    if (n < 4 || strcmp(f[0], "S") != 0 || num(f[1], 0, 65535, &v) != 0)
        return -1;
    *seq = (unsigned)v;
    if (num(f[2], 1, XPD_MAX_RX, &v) != 0)
        return -1;
    s->nrx = (unsigned)v;
    int k = 3;
    if (n < k + (int)s->nrx + 1)
        return -1;
    for (unsigned r = 0; r < s->nrx; r++, k++) {
        if (num(f[k], 0, 1, &v) != 0)
            return -1;
        s->rx_on[r] = v > 0.5;
    }
    if (num(f[k++], 1, XPD_MAX_CH, &v) != 0)
        return -1;
    s->nch = (unsigned)v;
    if (n != k + 5 * (int)s->nch)
        return -1;
    for (unsigned c = 0; c < s->nch; c++) {
        double t, g, rf, tc, dc;
        if (num(f[k], 0, 1, &t) || num(f[k + 1], 0, 63, &g) || num(f[k + 2], 0, 1e4, &rf) ||
            num(f[k + 3], -273.15, 1000, &tc) || num(f[k + 4], 0, 1e5, &dc))
            return -1;
        s->twta_on[c] = t > 0.5;
        s->gain[c] = (unsigned)g;
        s->rf_w[c] = rf;
        s->temp_c[c] = tc;
        s->dc_w[c] = dc;
        k += 5;
    }
    return 0;
}

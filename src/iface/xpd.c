/* The transponder link service on the I/O thread (see xpd.h for the contract). */
#include "iface/xpd.h"

#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "iface/xpd_serial.h"

static int64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static const struct sim_model *payload_of(const struct sim_core *c)
{
    for (int i = 0; i < c->nmodels; i++)
        if (strcmp(c->models[i].def->name, payload_model.name) == 0)
            return &c->models[i];
    return NULL;
}

static pool_id find(const struct pool *p, const char *fmt, unsigned k)
{
    char n[POOL_NAME_MAX + 8];
    snprintf(n, sizeof(n), fmt, k);
    return pool_find(p, n);
}

static void log_ev(struct xpd_link *x, enum ev_severity sev, const char *fmt, const char *a,
                   const char *b)
{
    evlog_add(&x->sim->log, x->sim->core->t_ns, sev, "xpd", NULL, fmt, a, b);
}

/* Reads settings and pool ids from the current core; called with the lock held. */
static void bind_core(struct xpd_link *x)
{
    const struct sim_core *c = x->sim->core;
    const struct sim_model *m = payload_of(c);
    x->generation = x->sim->generation;
    x->bound = false;
    x->enabled = false;
    if (m == NULL)
        return;
    const struct pld_params *p = m->params;
    const struct pld_init *in = m->init;
    x->enabled = in->link.enabled || x->device_override != NULL;
    snprintf(x->device, sizeof(x->device), "%s",
             x->device_override != NULL ? x->device_override : in->link.device);
    x->baud = in->link.baud ? in->link.baud : 9600;
    x->parity = in->link.parity;
    x->stop_bits = in->link.stop_bits ? in->link.stop_bits : 1;
    x->timeout_s = p->link_timeout_s;
    x->poll_s = p->poll_interval_s;
    x->nrx = p->receivers;
    x->nch = p->channels;
    const struct pool *pl = &c->pool;
    x->hw_link = pool_find(pl, "PLD.HW.LINK");
    x->hw_cut = pool_find(pl, "PLD.HW.CUT");
    x->q_head = pool_find(pl, "PLD.HWQ.HEAD");
    for (unsigned k = 0; k < PLD_QUEUE; k++) {
        x->q_code[k] = find(pl, "PLD.HWQ.Q%u.CODE", k);
        x->q_arg1[k] = find(pl, "PLD.HWQ.Q%u.ARG1", k);
        x->q_arg2[k] = find(pl, "PLD.HWQ.Q%u.ARG2", k);
    }
    for (unsigned r = 0; r < x->nrx; r++)
        x->hw_rx[r] = find(pl, "PLD.HW.RX%u.ON", r + 1);
    for (unsigned ch = 0; ch < x->nch; ch++) {
        x->hw_twta[ch] = find(pl, "PLD.HW.CH%u.TWTA", ch + 1);
        x->hw_gain[ch] = find(pl, "PLD.HW.CH%u.GAIN_STEP", ch + 1);
        x->hw_rf[ch] = find(pl, "PLD.HW.CH%u.RF_POWER", ch + 1);
        x->hw_temp[ch] = find(pl, "PLD.HW.CH%u.TEMP", ch + 1);
        x->hw_dc[ch] = find(pl, "PLD.HW.CH%u.DC_POWER", ch + 1);
    }
    x->q_tail = pool_get(pl, x->q_head);
    x->bound = x->hw_link >= 0 && x->q_head >= 0;
    x->state = PLD_LINK_LOST;
    x->why_lost = "no reply yet";
    x->last_ok_ns = 0;
    x->bad_in_row = 0;
    if (x->enabled && x->bound)
        pool_put(&x->sim->core->pool, x->hw_link, PLD_LINK_LOST, c->t_ns);
}

int xpd_open(struct xpd_link *x, struct sim *sim, const char *device_override, char *err,
             unsigned errlen)
{
    memset(x, 0, sizeof(*x));
    x->sim = sim;
    x->fd = -1;
    x->device_override = device_override;
    sim_lock(sim);
    bind_core(x);
    sim_unlock(sim);
    if (x->enabled) {
        /* Check the settings now so that a typo stops start-up instead of failing quietly. */
        char why[200];
        int probe = -1;
        if (x->baud != 0)
            probe = xpd_serial_open(x->device, x->baud, x->parity, x->stop_bits, why, sizeof(why));
        if (probe >= 0)
            x->fd = probe;
        else if (strstr(why, "not supported") != NULL || strstr(why, "parity") != NULL) {
            snprintf(err, errlen, "transponder link: %s", why);
            return -1;
        } else {
            log_ev(x, EV_WARNING, "transponder link: %s%s (retrying every second)", why, "");
            x->open_failed_logged = true;
        }
        x->last_open_ns = mono_ns();
    }
    return 0;
}

static void close_fd(struct xpd_link *x)
{
    if (x->fd >= 0)
        close(x->fd);
    x->fd = -1;
    x->inlen = 0;
}

static void send_line(struct xpd_link *x, const char *body)
{
    char line[XPD_LINE_MAX];
    size_t n = xpd_frame(body, line, sizeof(line));
    if (x->fd < 0 || n == 0)
        return;
    ssize_t w = write(x->fd, line, n);
    if (w == (ssize_t)n)
        x->sent++;
    else
        x->dropped++; /* a full output queue: the next poll asks again */
}

struct pending {
    int n;
    int code[PLD_QUEUE];
    unsigned a1[PLD_QUEUE], a2[PLD_QUEUE];
};

/* Takes the commands the payload model queued since the last call; lock held. */
static void take_queue(struct xpd_link *x, struct pending *q)
{
    const struct pool *pl = &x->sim->core->pool;
    double head = pool_get(pl, x->q_head);
    q->n = 0;
    if (head - x->q_tail > PLD_QUEUE) {
        evlog_add(&x->sim->log, x->sim->core->t_ns, EV_WARNING, "xpd", NULL,
                  "transponder link: %.0f payload commands overflowed the queue and were lost",
                  head - x->q_tail - PLD_QUEUE);
        x->q_tail = head - PLD_QUEUE;
    }
    for (; x->q_tail < head; x->q_tail += 1.0) {
        unsigned k = (unsigned)((uint64_t)x->q_tail % PLD_QUEUE);
        q->code[q->n] = (int)pool_get(pl, x->q_code[k]);
        q->a1[q->n] = (unsigned)pool_get(pl, x->q_arg1[k]);
        q->a2[q->n] = (unsigned)pool_get(pl, x->q_arg2[k]);
        q->n++;
    }
}

static void send_commands(struct xpd_link *x, const struct pending *q)
{
    static const char *const names[] = {"", "RX", "TWTA", "GAIN"};
    char body[64];
    for (int i = 0; i < q->n; i++) {
        if (q->code[i] < PLD_HW_RX || q->code[i] > PLD_HW_GAIN)
            continue;
        x->seq = (x->seq + 1) & 0xFFFF;
        snprintf(body, sizeof(body), "%s,%u,%u,%u", names[q->code[i]], x->seq, q->a1[i], q->a2[i]);
        send_line(x, body);
    }
}

/* Reads what arrived and parses complete lines; returns true when a valid status came. */
static bool receive(struct xpd_link *x, bool cut, struct xpd_status *st, int64_t now)
{
    bool got = false;
    for (;;) {
        if (x->inlen >= sizeof(x->in) - 1)
            x->inlen = 0; /* a line longer than the protocol allows: garbage */
        ssize_t n = read(x->fd, x->in + x->inlen, sizeof(x->in) - 1 - x->inlen);
        /* A raw tty with VMIN = VTIME = 0 returns 0 when nothing is waiting; a pty whose
         * master closed fails with EIO. A dead real line shows only as silence: the timeout. */
        if (n == 0 || (n < 0 && (errno == EAGAIN || errno == EINTR)))
            break;
        if (n < 0) {
            x->why_lost = "device closed by the other end";
            close_fd(x);
            return got;
        }
        if (cut)
            continue; /* the anomaly cut the cable: nothing arrives */
        x->inlen += (size_t)n;
    }
    /* A pty whose emulator exited reports a hang-up (a real line with CLOCAL never does). */
    struct pollfd pf = {.fd = x->fd, .events = POLLIN};
    if (poll(&pf, 1, 0) == 1 && (pf.revents & (POLLHUP | POLLERR))) {
        x->why_lost = "device hung up";
        close_fd(x);
        return got;
    }
    x->in[x->inlen] = 0;
    char *start = x->in;
    char *nl;
    while ((nl = strchr(start, '\n')) != NULL) {
        *nl = 0;
        char body[XPD_LINE_MAX], *f[XPD_MAX_FIELDS];
        if (*start == 0 || (*start == '\r' && start[1] == 0)) {
            start = nl + 1;
            continue;
        }
        if (xpd_unframe(start, body, sizeof(body)) != 0) {
            x->garbled++;
            x->bad_in_row++;
        } else {
            int nf = xpd_split(body, f, XPD_MAX_FIELDS);
            unsigned seq;
            if (f[0][0] == 'S' && xpd_parse_status(f, nf, &seq, st) == 0) {
                got = true;
                x->replies++;
                x->bad_in_row = 0;
                x->last_ok_ns = now;
            } else if (strcmp(f[0], "A") == 0 && nf == 2) {
                x->bad_in_row = 0;
            } else if (strcmp(f[0], "N") == 0 && nf >= 3) {
                x->naks++;
                x->bad_in_row = 0;
                log_ev(x, EV_WARNING, "transponder refused a command: %s%s", f[2], "");
            } else {
                x->garbled++;
                x->bad_in_row++;
            }
        }
        start = nl + 1;
    }
    size_t rest = strlen(start);
    memmove(x->in, start, rest);
    x->inlen = rest;
    return got;
}

void xpd_poll(struct xpd_link *x)
{
    struct sim *s = x->sim;
    struct pending q;
    sim_lock(s);
    if (x->generation != s->generation) {
        close_fd(x);
        bind_core(x);
    }
    bool active = x->enabled && x->bound;
    bool cut = active && pool_get(&s->core->pool, x->hw_cut) > 0.5;
    if (active)
        take_queue(x, &q);
    sim_unlock(s);
    if (!active)
        return;

    int64_t now = mono_ns();
    if (x->fd < 0 && now - x->last_open_ns >= 1000000000LL) {
        char why[200];
        x->last_open_ns = now;
        x->fd = xpd_serial_open(x->device, x->baud, x->parity, x->stop_bits, why, sizeof(why));
        if (x->fd < 0 && !x->open_failed_logged) {
            log_ev(x, EV_WARNING, "transponder link: %s%s (retrying every second)", why, "");
            x->open_failed_logged = true;
        } else if (x->fd >= 0) {
            x->open_failed_logged = false;
        }
    }
    if (x->fd >= 0 && !cut) {
        send_commands(x, &q);
        if (now - x->last_poll_ns >= (int64_t)(x->poll_s * 1e9)) {
            char body[32];
            x->seq = (x->seq + 1) & 0xFFFF;
            snprintf(body, sizeof(body), "Q,%u", x->seq);
            send_line(x, body);
            x->last_poll_ns = now;
        }
    } else if (q.n > 0) {
        evlog_add(&s->log, s->core->t_ns, EV_WARNING, "xpd", NULL,
                  "transponder link down: %d payload command(s) not delivered", q.n);
    }
    struct xpd_status st;
    bool got = x->fd >= 0 && receive(x, cut, &st, now);

    int state = PLD_LINK_OK;
    if (x->fd < 0)
        state = PLD_LINK_LOST;
    else if (x->bad_in_row >= XPD_MAX_BAD_IN_ROW) {
        state = PLD_LINK_LOST;
        x->why_lost = "garbled replies";
    } else if (x->last_ok_ns == 0 || now - x->last_ok_ns > (int64_t)(x->timeout_s * 1e9)) {
        state = PLD_LINK_LOST;
        if (x->last_ok_ns != 0)
            x->why_lost = cut ? "link cut (anomaly)" : "no reply within the timeout";
    }

    sim_lock(s);
    if (x->generation == s->generation) {
        struct pool *pl = &s->core->pool;
        int64_t t = s->core->t_ns;
        if (state != x->state) {
            if (state == PLD_LINK_OK)
                log_ev(x, EV_INFO, "transponder link up on %s%s", x->device, "");
            else
                log_ev(x, EV_WARNING, "transponder link lost: %s%s", x->why_lost,
                       "; payload runs on the model");
            x->state = state;
        }
        pool_put(pl, x->hw_link, state, t);
        if (got) {
            for (unsigned r = 0; r < x->nrx && r < st.nrx; r++)
                pool_put(pl, x->hw_rx[r], st.rx_on[r], t);
            for (unsigned c = 0; c < x->nch && c < st.nch; c++) {
                pool_put(pl, x->hw_twta[c], st.twta_on[c], t);
                pool_put(pl, x->hw_gain[c], st.gain[c], t);
                pool_put(pl, x->hw_rf[c], st.rf_w[c], t);
                pool_put(pl, x->hw_temp[c], st.temp_c[c], t);
                pool_put(pl, x->hw_dc[c], st.dc_w[c], t);
            }
        }
    }
    sim_unlock(s);
}

void xpd_close(struct xpd_link *x)
{
    close_fd(x);
}

/* The payload and TC&R models on the real spacecraft, and the transponder link end to end in
 * one process: the xpd interface on one side of a pseudo-terminal, this test answering as the
 * transponder on the other (with the protocol functions), the payload model in a real core. The
 * TWTA trip, transponder link loss and TC&R unit failure anomalies. */
#define _XOPEN_SOURCE 600
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "eps_core.h"
#include "iface/xpd.h"
#include "testutil.h"

/* A TWTA at the top gain step gives its saturated 50 W for 15 + 50 / 0.55 W of DC; a trip cuts
 * both, shows TRIPPED, and the EPS load drops by the same; off-then-on resets it. */
static void test_twta_trip(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 10.0);
    assert_near(tc_get(&t, "PLD.CH2.RF_POWER"), 50.0, 1e-12);
    double p0 = tc_get(&t, "PLD.POWER");
    assert_near(p0, 12.0 + 4 * (15.0 + 50.0 / 0.55), 1e-9);
    assert_int_equal(tc_anomaly(&t, "payload", "twta_trip", true, 2.0), 0);
    tc_run(&t, 4.0);
    assert_int_equal((int)tc_get(&t, "PLD.CH2.TWTA"), 2);
    assert_true(tc_get(&t, "PLD.CH2.RF_POWER") == 0.0);
    assert_near(p0 - tc_get(&t, "PLD.POWER"), 15.0 + 50.0 / 0.55, 1e-9);
    tc_run(&t, 2.0);
    double l = tc_get(&t, "EPS.BUS.LOAD");
    assert_near(l,
                50.0 + tc_get(&t, "THM.HEATER_POWER") + tc_get(&t, "TCRS.POWER") +
                    tc_get(&t, "PLD.POWER") + tc_get(&t, "PLD.EQUIPMENT.POWER") + tc_aocs_power(&t),
                20.0 + 1e-9); /* a heater may switch in the 2 s between the two models */
    assert_int_equal(tc_command(&t, "payload", "twta_on", 2.0), 0);
    tc_run(&t, 1.0);
    assert_int_equal((int)tc_get(&t, "PLD.CH2.TWTA"), 2); /* still tripped */
    assert_int_equal(tc_command(&t, "payload", "twta_off", 2.0), 0);
    assert_int_equal(tc_command(&t, "payload", "twta_on", 2.0), 0);
    tc_run(&t, 1.0);
    assert_int_equal((int)tc_get(&t, "PLD.CH2.TWTA"), 1);
    assert_near(tc_get(&t, "PLD.CH2.RF_POWER"), 50.0, 1e-12);
    tc_free(&t);
}

/* Gain step g gives 50 W x 10^(-(15 - g) / 10); the tube temperature relaxes to baseplate +
 * 0.25 K/W x dissipation with the 600 s time constant. */
static void test_gain_and_temperature(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 10.0);
    assert_int_equal(tc_command(&t, "payload", "gain", 16 * 3 + 9), 0);
    assert_int_not_equal(tc_command(&t, "payload", "gain", 16 * 5 + 1), 0); /* channel 5 */
    assert_int_not_equal(tc_command(&t, "payload", "gain", 15), 0);         /* channel 0 */
    tc_run(&t, 1.0);
    assert_int_equal((int)tc_get(&t, "PLD.CH3.GAIN_STEP"), 9);
    assert_near(tc_get(&t, "PLD.CH3.RF_POWER"), 50.0 * pow(10.0, -0.6), 1e-9);
    /* The tube starts settled at base + 0.25 K/W x (15 + 50/0.55 - 50) W (the baseplate, the
     * South panel, drifts by < 0.3 K in the first seconds). */
    double base = tc_get(&t, "THM.SOUTH_PANEL.TEMP");
    double temp = tc_get(&t, "PLD.CH1.TEMP");
    assert_near(temp - base, 0.25 * (15.0 + 50.0 / 0.55 - 50.0), 0.3);
    /* Switched off, it relaxes toward the baseplate: the exact solution of dT/dt = (B - T)/tau
     * for B constant over each 250 ms step, B as the model sees it in that tick. */
    assert_int_equal(tc_command(&t, "payload", "twta_off", 1.0), 0);
    double start = temp - base;
    for (int k = 0; k < 2400; k++) {
        tc_run(&t, 0.25); /* the thermal model runs before the payload in a tick */
        base = tc_get(&t, "THM.SOUTH_PANEL.TEMP");
        temp = base + (temp - base) * exp(-0.25 / 600.0);
    }
    assert_near(tc_get(&t, "PLD.CH1.TEMP"), temp, 1e-9);
    /* After one time constant about 1/e of the excess is left (the baseplate also cools as
     * the tube's 41 W leave the panel, hence the wide band). */
    double left = (tc_get(&t, "PLD.CH1.TEMP") - tc_get(&t, "THM.SOUTH_PANEL.TEMP")) / start;
    assert_true(left > 0.3 && left < 0.5);
    tc_free(&t);
}

/* TC&R switching: units on and off by number, the power follows, an essential receiver cannot
 * be commanded off, a failed unit reads off and draws nothing. */
static void test_tcrs(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 2.0);
    double p0 = tc_get(&t, "TCRS.POWER");
    assert_near(p0, 5 + 5 + 1.5 + 1.5 + 18 + 6, 1e-9);
    assert_int_equal(tc_command(&t, "tcrs", "unit_on", 6.0), 0); /* TX2 */
    tc_run(&t, 2.0);
    assert_int_equal((int)tc_get(&t, "TCRS.TX2.ON"), 1);
    assert_near(tc_get(&t, "TCRS.POWER") - p0, 18.0, 1e-9);
    assert_int_not_equal(tc_command(&t, "tcrs", "unit_off", 1.0), 0); /* RX1 is essential */
    assert_int_not_equal(tc_command(&t, "tcrs", "unit_on", 9.0), 0);
    assert_int_equal(tc_anomaly(&t, "tcrs", "unit_failure", true, 5.0), 0); /* TX1 */
    tc_run(&t, 2.0);
    assert_int_equal((int)tc_get(&t, "TCRS.TX1.ON"), 0);
    assert_near(tc_get(&t, "TCRS.POWER") - p0, 0.0, 1e-9);
    tc_free(&t);
}

static double mono(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* The transponder side of the pty: answers every Q with a status whose channel 1 gives 33 W. */
static void answer(int master, unsigned *requests)
{
    char buf[4096];
    ssize_t n = read(master, buf, sizeof(buf) - 1);
    if (n <= 0)
        return;
    buf[n] = 0;
    for (char *l = strtok(buf, "\n"); l != NULL; l = strtok(NULL, "\n")) {
        char body[XPD_LINE_MAX], out[XPD_LINE_MAX], line[XPD_LINE_MAX];
        if (xpd_unframe(l, body, sizeof(body)) != 0 || body[0] != 'Q')
            continue;
        (*requests)++;
        struct xpd_status st = {.nrx = 2, .nch = 4};
        st.rx_on[1] = true;
        for (unsigned c = 0; c < 4; c++) {
            st.twta_on[c] = c != 3;
            st.gain[c] = 13;
            st.rf_w[c] = c != 3 ? 33.0 : 0.0;
            st.temp_c[c] = 41.5;
            st.dc_w[c] = c != 3 ? 75.0 : 0.0;
        }
        unsigned seq = (unsigned)strtoul(body + 2, NULL, 10);
        assert_true(xpd_format_status(seq, &st, out, sizeof(out)) > 0);
        size_t k = xpd_frame(out, line, sizeof(line));
        assert_int_equal(write(master, line, k), (ssize_t)k);
    }
}

/* Runs the link for SECONDS of wall time, ticking the core 250 ms of simulation per round. */
static void pump(struct sim *sim, struct xpd_link *x, int master, double seconds, unsigned *req)
{
    double end = mono() + seconds;
    while (mono() < end) {
        xpd_poll(x);
        answer(master, req);
        for (int i = 0; i < 25; i++)
            sim_core_tick(sim->core, &sim->log);
        usleep(10000);
    }
}

static bool logged(struct sim *sim, const char *text)
{
    struct ev_entry *ev = malloc(EVLOG_RING * sizeof(*ev));
    int n = evlog_since(&sim->log, 0, ev, EVLOG_RING);
    bool f = false;
    for (int i = 0; i < n && !f; i++)
        f = strstr(ev[i].text, text) != NULL;
    free(ev);
    return f;
}

static void test_link_and_link_loss(void **s)
{
    (void)s;
    int master = posix_openpt(O_RDWR | O_NOCTTY);
    assert_true(master >= 0);
    assert_int_equal(grantpt(master), 0);
    assert_int_equal(unlockpt(master), 0);
    char path[128];
    snprintf(path, sizeof(path), "%s", ptsname(master));
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);

    struct sim *sim = calloc(1, sizeof(*sim));
    char err[512];
    const char *dd = getenv("ARTSS_DATA_DIR");
    if (sim_init(sim, dd ? dd : ARTSS_DATA_DIR, "default", NULL, err, sizeof(err)) != 0)
        fail_msg("%s", err);
    struct xpd_link *x = calloc(1, sizeof(*x));
    assert_int_equal(xpd_open(x, sim, path, err, sizeof(err)), 0);
    assert_true(x->enabled);
    unsigned req = 0;
    const struct pool *p = &sim->core->pool;
#define G(n) pool_get(p, pool_find(p, n))
    pump(sim, x, master, 0.6, &req);
    assert_true(req >= 2); /* polled every 0.2 s */
    assert_int_equal((int)G("PLD.LINK"), 1);
    assert_int_equal((int)G("PLD.SOURCE"), 1);
    assert_near(G("PLD.CH1.RF_POWER"), 33.0, 1e-9);
    assert_near(G("PLD.CH2.TEMP"), 41.5, 1e-9);
    assert_int_equal((int)G("PLD.CH4.TWTA"), 0);
    assert_int_equal((int)G("PLD.RX2.ON"), 1);
    assert_near(G("PLD.POWER"), 12.0 + 3 * 75.0, 1e-9); /* RX2 + three tubes, from the hardware */

    /* A command goes to the hardware as a line of the protocol. */
    struct sim_model *m = NULL;
    for (int i = 0; i < sim->core->nmodels; i++)
        if (strcmp(sim->core->models[i].def->name, "payload") == 0)
            m = &sim->core->models[i];
    assert_non_null(m);
    struct model_ctx ctx = {.t_ns = sim->core->t_ns,
                            .dt_ns = m->def->period_ns,
                            .pool = &sim->core->pool,
                            .time = &sim->core->epoch,
                            .log = &sim->log};
    struct model_cmd cmd = {.handler = 3, .value = 2, .raw = 2, .mnemonic = "PLD_TWTA_OFF"};
    char why[200];
    assert_int_equal(m->def->command(m->state, m->params, m->io, &cmd, &ctx, why, sizeof(why)), 0);
    xpd_poll(x);
    usleep(20000);
    char buf[2048];
    ssize_t n = read(master, buf, sizeof(buf) - 1);
    assert_true(n > 0);
    buf[n] = 0;
    assert_non_null(strstr(buf, ",2,0*")); /* "$TWTA,seq,2,0*CC" */
    assert_non_null(strstr(buf, "$TWTA,"));

    /* The link_loss anomaly cuts the line: after the 1.5 s timeout the link is LOST, logged, and
     * the payload runs on the model (50 W tubes) while the simulation goes on. */
    double args[1] = {0};
    assert_int_equal(m->def->anomaly(m->state, m->params, 1, true, args, &ctx, why, sizeof(why)),
                     0);
    int64_t t0 = sim->core->t_ns;
    pump(sim, x, master, 2.2, &req);
    assert_int_equal((int)G("PLD.LINK"), 2);
    assert_int_equal((int)G("PLD.SOURCE"), 0);
    assert_true(logged(sim, "transponder link lost: link cut (anomaly)"));
    assert_true(logged(sim, "payload telemetry now from the model"));
    assert_true(sim->core->t_ns > t0);
    assert_near(G("PLD.CH1.RF_POWER"), pld_rf_w(m->params, 13), 1e-9); /* model, at step 13 */
    /* Cleared: the next replies bring it back. */
    assert_int_equal(m->def->anomaly(m->state, m->params, 1, false, args, &ctx, why, sizeof(why)),
                     0);
    pump(sim, x, master, 0.8, &req);
    assert_int_equal((int)G("PLD.LINK"), 1);
    assert_true(logged(sim, "transponder link up"));
    /* A garbled stream (bad checksums) is detected too. */
    for (int k = 0; k < 5; k++)
        assert_int_equal(write(master, "$S,1,2,0,1*00\r\n", 15), 15);
    usleep(20000);
    xpd_poll(x);
    assert_true(logged(sim, "garbled replies"));
    xpd_close(x);
    free(x);
    close(master);
    sim_destroy(sim);
    free(sim);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_twta_trip),
        cmocka_unit_test(test_gain_and_temperature),
        cmocka_unit_test(test_tcrs),
        cmocka_unit_test(test_link_and_link_loss),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

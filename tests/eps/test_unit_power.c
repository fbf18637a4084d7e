/* The AOCS units' power draw as EPS loads and thermal dissipation (docs/models/eps.md, "Loads"):
 * the bus load is the sum of the declared loads plus the base, the power balances in sunlight and
 * in discharge, a unit switched on or off moves the load, the battery current and the charge by
 * exactly its draw, and a unit's dissipation heats its node as the node's conductance says. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eps_core.h"
#include "kernel/sim_bind.h"
#include "models/eps/eps_model.h"
#include "models/thermal/thm_model.h"
#include "testutil.h"

int thm_params_check(const void *pv, char *field, size_t fl, char *why, size_t wl);
int thm_params_prepare(void *pv, const char *data_dir, char *err, size_t errlen);

static const struct eps_params *eps_p(const struct tcore *t)
{
    return tc_model(t, "eps")->params;
}

/* The bus load the EPS should see: its base plus every listed pool entry. */
/* The bus load the EPS should see: its base plus every listed pool entry. */
static double sum_loads(const struct tcore *t)
{
    const struct eps_params *p = eps_p(t);
    double w = p->base_load_w;
    for (unsigned i = 0; i < p->n_loads; i++)
        w += tc_get(t, p->loads[i]);
    return w;
}

/* Every AOCS unit publishes its draw from its parameters and its on/off state, and the EPS bus
 * load is exactly the sum of the listed loads plus the base (one sum, same order: 1e-9 W); in
 * sunlight what the array delivers is the load, the charge and the shunt. */
static void test_bus_load_is_the_sum(void **s)
{
    (void)s;
    struct tcore t;
    tc_build(&t, "default");
    tc_run(&t, 600.0);
    const struct eps_params *p = eps_p(&t);
    /* Every AOCS unit is in the list (data, checked here against the models that publish). */
    static const char *const aocs[] = {"ESA.POWER",      "RMA.POWER",      "SSA.POWER",
                                       "HSA.POWER",      "ACE.POWER",      "RYT.POWER",
                                       "MWA.MWA1_POWER", "MWA.MWA2_POWER", "CPS.POWER"};
    for (size_t k = 0; k < sizeof(aocs) / sizeof(aocs[0]); k++) {
        bool listed = false;
        for (unsigned i = 0; i < p->n_loads; i++)
            listed |= strcmp(p->loads[i], aocs[k]) == 0;
        if (!listed)
            fail_msg("%s is not an EPS load", aocs[k]);
    }
    assert_near(tc_get(&t, "EPS.BUS.LOAD"), sum_loads(&t), 1e-9);
    /* The artss-geo values (spacecraft.yaml): on station ESA, ACE, MWA1 and the torquer's
     * electronics are on; the gyros, MWA2 and the REAs are off and draw nothing. */
    assert_near(tc_get(&t, "ESA.POWER"), 6.0, 0.0);
    assert_near(tc_get(&t, "ACE.POWER"), 40.0, 0.0);
    assert_near(tc_get(&t, "SSA.POWER"), 1.0, 0.0);
    assert_near(tc_get(&t, "HSA.POWER"), 3.0, 0.0);
    assert_near(tc_get(&t, "RMA.POWER"), 0.0, 0.0);
    assert_near(tc_get(&t, "MWA.MWA2_POWER"), 0.0, 0.0);
    assert_near(tc_get(&t, "CPS.POWER"), 0.0, 0.0);
    double ryt = tc_get(&t, "RYT.POWER");
    assert_true(ryt == 2.0 || ryt == 8.0); /* electronics, plus the coil while energised */
    /* The wheel: electronics + I (I R + K_B w) / efficiency from the current and speed it
     * publishes. The speed read is up to 250 ms older than the FDM's now; at the ~1e-3 N m
     * steady torque it moves by 2.6e-3 rad/s in that time: K_B x that x 0.54 A = 4e-5 W. */
    double i = tc_get(&t, "MWA.MWA1_CURRENT");
    double w = tc_get(&t, "FDM.MWA1_SPEED") * 2.0 * M_PI / 60.0;
    assert_true(i > 0.3 && i < 0.8); /* friction at 5000 rpm: 0.0135 N m / 0.025 N m/A */
    assert_near(tc_get(&t, "MWA.MWA1_POWER"), 8.0 + i * (i * 3.0 + 0.025 * w) / 0.85, 1e-3);
    /* Sunlight, battery full (TRICKLE): array power = load + shunt + charge power; the charge
     * current is set from the previous step's voltage (< 1 mV change x 0.8 A). */
    assert_int_equal((int)tc_get(&t, "EPS.MODE"), 2);
    double used = tc_get(&t, "EPS.BUS.LOAD") + tc_get(&t, "EPS.SHUNT.POWER") +
                  tc_get(&t, "EPS.BATT.CURRENT") * tc_get(&t, "EPS.BATT.VOLTAGE");
    assert_near(used, tc_get(&t, "EPS.SA.POWER"), 0.01);
    /* A unit switched off draws nothing, at once in its own output. */
    assert_int_equal(tc_command(&t, "esa", "power", 0.0), 0);
    tc_run(&t, 4.0);
    assert_near(tc_get(&t, "ESA.POWER"), 0.0, 0.0);
    assert_near(tc_get(&t, "ESA.ON"), 0.0, 0.0);
    assert_near(tc_get(&t, "EPS.BUS.LOAD"), sum_loads(&t), 1e-9);
    tc_free(&t);
}

static void build_twins(struct tcore *a, struct tcore *b)
{
    tc_build(a, "default");
    tc_build(b, "default");
}

/* Twin cores, same scenario and seed: B switches the roll gyro on (12 W). In normal mode the ACE
 * does not use the gyros, so every other load stays bit-identical and the difference of the bus
 * loads is the gyro's draw exactly. With 40 of 48 strings open the array (~220 W) is below the
 * load and the battery discharges: its current differs by the draw over the bus voltage, and
 * the charge by the draw's energy. Switching the gyro off again removes exactly its draw. */
static void test_unit_switch_moves_load_and_battery(void **s)
{
    (void)s;
    struct tcore a, b;
    build_twins(&a, &b);
    tc_run(&a, 600.0);
    tc_run(&b, 600.0);
    assert_int_equal(tc_anomaly(&a, "eps", "array_string_loss", true, 40.0), 0);
    assert_int_equal(tc_anomaly(&b, "eps", "array_string_loss", true, 40.0), 0);
    tc_run(&a, 20.0);
    tc_run(&b, 20.0);
    assert_int_equal((int)tc_get(&b, "EPS.MODE"), 0); /* DISCHARGE */
    double soc0_a = tc_get(&a, "EPS.BATT.SOC"), soc0_b = tc_get(&b, "EPS.BATT.SOC");
    assert_true(soc0_a == soc0_b);
    double v0 = tc_get(&b, "EPS.BUS.VOLTAGE");
    assert_int_equal(tc_command(&b, "rma", "roll_power", 1.0), 0);
    tc_run(&a, 600.0);
    tc_run(&b, 600.0);
    assert_near(tc_get(&b, "RMA.POWER"), 12.0, 0.0);
    static const char *const same[] = {"THM.HEATER_POWER", "ACE.POWER", "RYT.POWER",
                                       "MWA.MWA1_POWER", "ESA.POWER"};
    for (size_t k = 0; k < sizeof(same) / sizeof(same[0]); k++)
        assert_near(tc_get(&b, same[k]), tc_get(&a, same[k]), 0.0);
    /* The array power differs only through the array temperature: the North panel, 0.09 K
     * warmer in B, raises it by 0.1 W/K over the array's ~227 W/K radiative conductance,
     * 4e-5 K, x 0.002/K x 217 W = 2e-5 W. */
    assert_near(tc_get(&b, "EPS.SA.POWER"), tc_get(&a, "EPS.SA.POWER"), 5e-5);
    assert_near(tc_get(&b, "EPS.BUS.LOAD") - tc_get(&a, "EPS.BUS.LOAD"), 12.0, 1e-9);
    double vb = tc_get(&b, "EPS.BUS.VOLTAGE");
    /* Discharge balance, each twin: array + battery = load, the battery current set with the
     * previous step's bus voltage (that step's output). */
    struct tcore *tw[2] = {&a, &b};
    for (int k = 0; k < 2; k++) {
        double vprev = tc_get(tw[k], "EPS.BUS.VOLTAGE");
        tc_run(tw[k], 2.0);
        assert_near(tc_get(tw[k], "EPS.SA.POWER") - tc_get(tw[k], "EPS.BATT.CURRENT") * vprev,
                    tc_get(tw[k], "EPS.BUS.LOAD"), 1e-9);
    }
    /* The charge the 12 W took over the gyro's 602 s (its first output one 250 ms step after
     * the command: 0.04 %): 12 W / V_bus at the mean bus voltage (it fell linearly: < 1e-3),
     * plus the second-order part: B's battery, ever lower by its extra discharge, delivers A's
     * load minus the array, (L - P), at a lower voltage, so with more current,
     * (L - P) dV / V^2. dV is at once the extra current's drop in the cells' resistance,
     * 27 x 0.002 ohm x 12 W / V, and then grows linearly (the open-circuit voltage falling with
     * the charge) to its end value: its mean is the mean of the two. */
    double va = tc_get(&a, "EPS.BUS.VOLTAGE"), vb2 = tc_get(&b, "EPS.BUS.VOLTAGE");
    double lp = tc_get(&a, "EPS.BUS.LOAD") - tc_get(&a, "EPS.SA.POWER");
    double dv_r = 27.0 * 0.002 * 12.0 / vb;
    double amps = 12.0 / (0.5 * (v0 + vb)) + lp * 0.5 * (va - vb2 + dv_r) / (va * vb2);
    double dq = amps * 602.0 / 3600.0 / 50.0;
    double got = (soc0_b - tc_get(&b, "EPS.BATT.SOC")) - (soc0_a - tc_get(&a, "EPS.BATT.SOC"));
    /* What is left is the linear-voltage approximations (< 1e-3, seen 1e-3 in development): 0.5 %.
     */
    assert_near(got, dq, dq * 0.005);
    /* Off again: the loads are the same again. */
    assert_int_equal(tc_command(&b, "rma", "roll_power", 0.0), 0);
    tc_run(&a, 4.0);
    tc_run(&b, 4.0);
    assert_near(tc_get(&b, "RMA.POWER"), 0.0, 0.0);
    assert_near(tc_get(&b, "EPS.BUS.LOAD") - tc_get(&a, "EPS.BUS.LOAD"), 0.0, 1e-9);
    tc_free(&a);
    tc_free(&b);
}

/* The gyro's 12 W heat the node the data mounts it on (NORTH_PANEL, C = 80000 J/K). Over
 * t = 600 s, far below the panel's ~7600 s time constant, the twin difference is
 * Q t / C (1 - G t / (2 C)) with G the panel's links (6.6 W/K) and linearised radiation
 * 4 eps sigma A T^3; the neglected (G t / C)^2 / 6 is 0.1 % and the start within one 2 s step
 * 0.3 %: 1 % tolerance. The Earth deck, two links away, moves at second order only. */
static void test_unit_heats_its_node(void **s)
{
    (void)s;
    struct tcore a, b;
    build_twins(&a, &b);
    tc_run(&a, 600.0);
    tc_run(&b, 600.0);
    assert_int_equal(tc_command(&b, "rma", "roll_power", 1.0), 0);
    tc_run(&a, 600.0);
    tc_run(&b, 600.0);
    double tk = tc_get(&a, "THM.NORTH_PANEL.TEMP") + 273.15;
    double g = 0.1 + 2.0 + 1.5 + 2.0 + 1.0 + 4.0 * 0.8 * 5.670374419e-8 * 0.85 * tk * tk * tk;
    double want = 12.0 * 600.0 / 80000.0 * (1.0 - g * 600.0 / (2.0 * 80000.0));
    double dn = tc_get(&b, "THM.NORTH_PANEL.TEMP") - tc_get(&a, "THM.NORTH_PANEL.TEMP");
    assert_near(dn, want, want * 0.01);
    double de = tc_get(&b, "THM.EARTH_DECK.TEMP") - tc_get(&a, "THM.EARTH_DECK.TEMP");
    assert_true(fabs(de) < 0.05 * dn);
    tc_free(&a);
    tc_free(&b);
}

/* A thermal network built here (the model's own hooks on a pool the test owns): node UNIT
 * (no radiator, no sunlit face) joined to a SINK of 1e13 J/K by G = 2.5 W/K, with a test unit's
 * power entry mapped to UNIT through `dissipation`. The steady-state rise is Q / G exactly: the
 * explicit step's fixed point is the continuous one. After 30 time constants (C/G = 8000 s) the
 * transient left is 4 K e^-30 = 4e-13 K and the sink has risen by Q t / C_sink = 2.4e-7 K:
 * tolerance 1e-6 K. */
struct thm_rig {
    struct thm_params p;
    struct pool pool;
    struct model_setup setup;
    struct thm_io io;
    struct thm_state st;
    struct simtime_epoch epoch;
    struct model_ctx ctx;
    struct evlog log;
    pool_id unit_w;
};

static void rig_node(struct thm_node *n, const char *name, double c, double t0)
{
    memset(n, 0, sizeof(*n));
    snprintf(n->name, sizeof(n->name), "%s", name);
    n->capacity_j_per_k = c;
    n->initial_c = t0;
}

static void test_dissipation_rise_is_q_over_g(void **s)
{
    (void)s;
    char err[256], field[64];
    struct thm_rig *r = calloc(1, sizeof(*r));
    assert_non_null(r);
    rig_node(&r->p.nodes[0], "UNIT", 20000.0, 20.0);
    rig_node(&r->p.nodes[1], "SINK", 1e13, 20.0);
    r->p.n_nodes = 2;
    snprintf(r->p.links[0].a, THM_NAME_LEN, "UNIT");
    snprintf(r->p.links[0].b, THM_NAME_LEN, "SINK");
    r->p.links[0].conductance_w_per_k = 2.5;
    r->p.n_links = 1;
    r->p.hcus = 1;
    snprintf(r->p.diss[0].input, THM_ENTRY_LEN, "TEST.UNIT.POWER");
    snprintf(r->p.diss[0].node, THM_NAME_LEN, "SINKK");
    r->p.n_diss = 1;
    /* A node that does not exist is refused, naming the entry. */
    assert_int_equal(thm_params_check(&r->p, field, sizeof(field), err, sizeof(err)), -1);
    assert_string_equal(field, "dissipation[0]");
    snprintf(r->p.diss[0].node, THM_NAME_LEN, "UNIT");
    /* The same input twice would count its heat twice: refused. */
    r->p.diss[1] = r->p.diss[0];
    r->p.n_diss = 2;
    assert_int_equal(thm_params_check(&r->p, field, sizeof(field), err, sizeof(err)), -1);
    assert_string_equal(field, "dissipation[1]");
    r->p.n_diss = 1;
    assert_int_equal(thm_params_check(&r->p, field, sizeof(field), err, sizeof(err)), 0);
    assert_int_equal(thm_params_prepare(&r->p, ".", err, sizeof(err)), 0);

    pool_clear(&r->pool);
    static const char *const in[] = {"FDM.ILLUM", "FDM.SUN_B_X", "FDM.SUN_B_Y", "FDM.SUN_B_Z"};
    for (int k = 0; k < 4; k++)
        assert_true(pool_define(&r->pool, in[k], "", "test", err, sizeof(err)) >= 0);
    r->unit_w = pool_define(&r->pool, "TEST.UNIT.POWER", "W", "test", err, sizeof(err));
    assert_true(r->unit_w >= 0);
    bind_begin(&r->setup, &r->pool);
    r->setup.model = "thermal";
    assert_int_equal(thermal_model.setup(&r->io, &r->p, &r->setup), 0);
    assert_int_equal(bind_resolve(&r->setup), 0);
    assert_int_equal(simtime_parse_utc("2027-03-15T00:00:00Z", 0.0, &r->epoch, err, sizeof(err)),
                     0);
    assert_int_equal(evlog_init(&r->log, NULL, err, sizeof(err)), 0);
    r->ctx.dt_ns = thermal_model.period_ns;
    r->ctx.pool = &r->pool;
    r->ctx.time = &r->epoch;
    r->ctx.log = &r->log;
    assert_int_equal(thermal_model.reset(&r->st, &r->p, NULL, &r->io, &r->ctx, err, sizeof(err)),
                     0);
    const double q = 10.0;
    pool_put(&r->pool, r->unit_w, q, 0);
    int64_t steps = (int64_t)(30.0 * 8000.0 / 2.0);
    for (int64_t k = 1; k <= steps; k++) {
        r->ctx.t_ns = k * thermal_model.period_ns;
        thermal_model.step(&r->st, &r->p, &r->io, &r->ctx);
    }
    double rise = r->st.t_k[0] - r->st.t_k[1];
    assert_near(rise, q / 2.5, 1e-6);
    /* The unit off: the node comes back to the sink (same 30 time constants). */
    pool_put(&r->pool, r->unit_w, 0.0, r->ctx.t_ns);
    for (int64_t k = 1; k <= steps; k++) {
        r->ctx.t_ns += thermal_model.period_ns;
        thermal_model.step(&r->st, &r->p, &r->io, &r->ctx);
    }
    assert_near(r->st.t_k[0] - r->st.t_k[1], 0.0, 1e-6);
    evlog_close(&r->log);
    free(r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bus_load_is_the_sum),
        cmocka_unit_test(test_unit_switch_moves_load_and_battery),
        cmocka_unit_test(test_unit_heats_its_node),
        cmocka_unit_test(test_dissipation_rise_is_q_over_g),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

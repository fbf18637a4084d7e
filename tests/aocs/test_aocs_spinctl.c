/* Spin-rate control of the ACE's transfer-orbit control (toc) on the whole simulator core: spin up
 * from 50 to 60 rpm on the transfer mass set (tests/aocs/gto_apogee.yaml) and despin from 60 to
 * 5 rpm after burn-out (tests/aocs/spin60_geo.yaml), each against the impulse the couple gave:
 * delta omega = N F r t / I_spin, with N F r the couple's torque from its geometry (two 10 N REAs
 * tangential at 1 m from the spin axis), t the on-time counted tick by tick from the CPS's REA
 * mask and I_spin from the mass set's data. Then the selection of one REA of a couple, the
 * refusals and the suspension on a lost sun pulse. */
#include "aocs_core.h"

#include "models/fdm/fdm_params.h"
#include "models/fdm/fdm_vec.h"

#define REA_N   10.0 /* cps.thrusters[12..15].thrust_n */
#define LEVER_M 1.0  /* their distance from the pitch axis (position_m x = +-1) */
#define UP_MASK (3u << 12)
#define DN_MASK (3u << 14)
#define TICK_S  0.01

static void start(struct aocs_t *t, const char *scenario)
{
    at_build_scenario(t, scenario);
    assert_int_equal(at_cmd(t, "ace", "power", 0), 0);
    assert_int_equal(at_cmd(t, "mwa", "power1", 0), 0);
    assert_int_equal(at_cmd(t, "ryt", "power", 0), 0);
    at_run(t, 1500.0); /* the initial nutation damped (time constant ~8 min) */
}

/* The spread of the spin rate the SSA's period gives, spin by spin, over 30 s before a
 * manoeuvre: what is left of the nutation modulates the sun pulse's timing, and the control can
 * only stop as close to its target as the rate it measures. */
static double ssa_spread(struct aocs_t *t)
{
    struct at_range r;
    ar_reset(&r);
    double w = at_get(t, "FDM.SPIN_RATE");
    for (int i = 0; i < 3000; i++) {
        at_run(t, TICK_S);
        ar_add(&r, 60.0 / at_get(t, "SSA.SPIN_PERIOD") - w);
    }
    return ar_abs(&r);
}

/* Spin inertia from the data (data/spacecraft/artss-geo/spacecraft.yaml): the set's dry yy, the
 * hydrazine and AKM grain terms, and the two 7.5 kg wheels at their offsets from the pitch axis
 * (x 0.30 m, z 0.10 m) with their transverse inertia 0.052 kg m^2. */
static double spin_inertia(double dry_yy, double hyd_kg, double akm_kg)
{
    return dry_yy + 0.25 * hyd_kg + 0.08 * akm_kg + 2.0 * (7.5 * (0.09 + 0.01) + 0.052);
}

struct run {
    double w0, w1;   /* true spin rate about the momentum before and after [rpm] */
    double on_s[4];  /* on-time of REAs 13..16 [s] */
    double hdir_deg; /* turn of the angular momentum direction */
    double m0, m1;   /* propellant before and after */
};

/* Commands the spin-rate control to target and runs it to its end. */
static void spin_to(struct aocs_t *t, double target, int sel, struct run *r, double max_s)
{
    double h0[3], h1[3];
    memset(r, 0, sizeof(*r));
    r->w0 = at_get(t, "FDM.SPIN_RATE");
    r->m0 = at_get(t, "FDM.PROPELLANT");
    at_h_inertial(t, h0);
    assert_int_equal(at_cmd(t, "toc", "spin_rate", target), 0);
    assert_int_equal(at_cmd(t, "toc", "spin_sel", sel), 0);
    assert_int_equal(at_cmd(t, "toc", "spin_start", 1), 0);
    at_run(t, TICK_S);
    assert_near(at_get(t, "TOC.MODE"), 2.0, 0.0);
    int n = 0, nmax = (int)(max_s / TICK_S);
    while (at_get(t, "TOC.MODE") == 2.0 && n++ < nmax) {
        at_run(t, TICK_S);
        /* The CPS's mask of this tick is what the FDM applies over the next one. */
        unsigned m = (unsigned)at_get(t, "CPS.REA_MASK");
        for (int i = 0; i < 4; i++)
            if (m & (1u << (12 + i)))
                r->on_s[i] += TICK_S;
    }
    assert_true(n < nmax);
    at_run(t, 5 * TICK_S);
    r->w1 = at_get(t, "FDM.SPIN_RATE");
    r->m1 = at_get(t, "FDM.PROPELLANT");
    at_h_inertial(t, h1);
    r->hdir_deg = acos(fmin(1.0, v3_dot(h0, h1) / (v3_norm(h0) * v3_norm(h1)))) * 180.0 / M_PI;
}

/* The couple's torque impulse over the spin inertia, in rpm: each REA gives F r about pitch. */
static double dw_impulse_rpm(const struct run *r, double inertia)
{
    double up = (r->on_s[0] + r->on_s[1]) * REA_N * LEVER_M;
    double dn = (r->on_s[2] + r->on_s[3]) * REA_N * LEVER_M;
    return (up - dn) / inertia / AOCS_RPM_T;
}

/* Spin up 50 -> 60 rpm on the transfer set. The rate change against the impulse: tolerance 0.5 %,
 * from the inertia falling with the hydrazine used (~1.5 kg: 4e-4), the spin axis being the
 * principal axis 0.6 deg off pitch (products of inertia: 6e-5 of the torque), the damper moving
 * the momentum within the body (its nutation < 0.1 deg here: 1e-6) and the true rate about the
 * momentum read at the end, with the last pulse's nutation not yet damped. The end within half a
 * pulse's rate change of the target, plus the SSA's timing noise on the period it measured. */
static void test_spin_up(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t, ARTSS_AOCS_TEST_DIR "/gto_apogee.yaml");
    double inertia = spin_inertia(780.0, at_get(&t, "FDM.PROPELLANT"), 1075.0);
    double spread = ssa_spread(&t);
    struct run r;
    spin_to(&t, 60.0, 0, &r, 900.0);
    double pulses = at_get(&t, "TOC.PULSES_DONE"), want = dw_impulse_rpm(&r, inertia);
    /* One pulse at most (500 ms; 0.4 of a spin at the higher rates). */
    double step = 0.5 * REA_N * 2.0 * LEVER_M / inertia / AOCS_RPM_T;
    printf("spin up: %.4f -> %.4f rpm in %.0f pulses, REA 13/14 on %.2f/%.2f s, 15/16 %.2f/%.2f "
           "s; impulse gives %.4f rpm (I %.1f kg m^2), step %.4f rpm, momentum turned %.4f deg, "
           "%.3f kg of hydrazine, SSA spread %.4f rpm\n",
           r.w0, r.w1, pulses, r.on_s[0], r.on_s[1], r.on_s[2], r.on_s[3], want, inertia, step,
           r.hdir_deg, r.m0 - r.m1, spread);
    assert_true(r.on_s[2] == 0.0 && r.on_s[3] == 0.0);
    assert_near(r.on_s[0], r.on_s[1], 1e-9);
    /* 500 ms a pulse, or 0.4 of the spin period (0.48 s at 50 rpm, 0.40 s at 60 rpm). */
    assert_true(r.on_s[0] <= pulses * 0.5 + 1e-6 && r.on_s[0] >= pulses * 0.4 - 1e-6);
    assert_near(r.w1 - r.w0, want, 0.005 * want);
    assert_near(r.w1, 60.0, 0.5 * step + spread);
    /* A pure couple: the momentum direction is kept (the 0.6 deg cross-axis torque alternates
     * sign pulse by pulse: what is left is one pulse's, 6e-5 rad). */
    assert_true(r.hdir_deg < 0.02);
    /* Propellant: two REAs at 10 N, Isp 220 s, for the on-time. */
    assert_near(r.m0 - r.m1, (r.on_s[0] + r.on_s[1]) * REA_N / (220.0 * 9.80665), 1e-3);
    at_free(&t);
}

/* Despin 60 -> 5 rpm after burn-out (the spin-down couple 15/16). Tolerance as for the spin up,
 * 0.5 %: the hydrazine used is ~7 kg here (inertia falls by 2e-3 over the manoeuvre). */
static void test_despin(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t, ARTSS_AOCS_TEST_DIR "/spin60_geo.yaml");
    double inertia = spin_inertia(770.0, at_get(&t, "FDM.PROPELLANT"), 0.0);
    double spread = ssa_spread(&t);
    struct run r;
    spin_to(&t, 5.0, 0, &r, 4.0 * 3600.0);
    double pulses = at_get(&t, "TOC.PULSES_DONE"), want = dw_impulse_rpm(&r, inertia);
    double step = 0.5 * REA_N * 2.0 * LEVER_M / inertia / AOCS_RPM_T;
    printf("despin: %.4f -> %.4f rpm in %.0f pulses, REA 15/16 on %.2f/%.2f s; impulse gives "
           "%.4f rpm (I %.1f), step %.4f rpm, momentum turned %.4f deg, %.3f kg of hydrazine, "
           "%.0f s, SSA spread %.4f rpm\n",
           r.w0, r.w1, pulses, r.on_s[2], r.on_s[3], want, inertia, step, r.hdir_deg, r.m0 - r.m1,
           NS_TO_S(t.c->t_ns), spread);
    assert_true(r.on_s[0] == 0.0 && r.on_s[1] == 0.0);
    assert_near(r.w1 - r.w0, want, 0.005 * fabs(want));
    /* At 5 rpm the spread is 12x smaller than at 60 (the modulation is a fraction of the rate). */
    assert_near(r.w1, 5.0, 0.5 * step + spread);
    assert_true(r.hdir_deg < 0.1);
    at_free(&t);
}

/* One REA of the couple alone (its partner failed closed): half the torque per pulse and a net
 * force, and the control still ends at the target; the refusals; a lost sun pulse suspends. */
static void test_single_rea_and_refusals(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t, ARTSS_AOCS_TEST_DIR "/gto_apogee.yaml");
    double rea = 13.0;
    at_anomaly(&t, "cps", "rea_failed_closed", true, &rea);
    double inertia = spin_inertia(780.0, at_get(&t, "FDM.PROPELLANT"), 1075.0);
    double spread = ssa_spread(&t);
    struct run r;
    spin_to(&t, 52.0, 2, &r, 900.0);
    double want = dw_impulse_rpm(&r, inertia);
    printf("REA 14 alone: %.4f -> %.4f rpm (SSA %.4f), on %.2f s, impulse gives %.4f rpm\n", r.w0,
           r.w1, at_get(&t, "TOC.SPIN_MEAS"), r.on_s[1], want);
    assert_true(r.on_s[0] == 0.0 && r.on_s[1] > 0.0);
    assert_near(r.w1 - r.w0, want, 0.005 * want);
    assert_near(r.w1, 52.0, 0.5 * 0.5 * REA_N * LEVER_M / inertia / AOCS_RPM_T + spread);
    /* Out of the SSA's range, a bad selection, a change while running, precession meanwhile. */
    assert_int_not_equal(at_cmd(&t, "toc", "spin_rate", 150.0), 0);
    assert_int_not_equal(at_cmd(&t, "toc", "spin_sel", 3.0), 0);
    assert_int_equal(at_cmd(&t, "toc", "spin_rate", 55.0), 0);
    assert_int_equal(at_cmd(&t, "toc", "spin_start", 1), 0);
    assert_int_not_equal(at_cmd(&t, "toc", "spin_rate", 50.0), 0);
    assert_int_not_equal(at_cmd(&t, "toc", "prec_start", 1), 0);
    double head = 0.0;
    at_anomaly(&t, "ssa", "head_failure", true, &head);
    at_run(&t, 0.1);
    assert_near(at_get(&t, "TOC.MODE"), 0.0, 0.0);
    assert_near(at_get(&t, "TOC.REA_MASK"), 0.0, 0.0);
    at_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_spin_up),
        cmocka_unit_test(test_despin),
        cmocka_unit_test(test_single_rea_and_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

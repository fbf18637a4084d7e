/* LEOP dynamics against independent references: the energy-sink nutation damper against its
 * linear theory (major axis: decay with time constant tau / (sigma - 1); minor axis: growth),
 * with the inertial angular momentum kept exactly; torque-free spin on the transfer-orbit mass
 * set conserving momentum and energy; a deployment conserving momentum; the exponential
 * atmosphere against its table; drag-induced decay of a transfer orbit over one revolution
 * against Gauss's equation for da/dt integrated along the unperturbed ellipse. */
#include "testutil.h"

#include <string.h>

#include "fdm_harness.h"
#include "models/fdm/fdm_mass.h"
#include "models/fdm/fdm_vec.h"
#include "orbit_util.h"

#define DEG (M_PI / 180.0)

static void h_inertial(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                       const struct fdm_att_state *s, double hi[3])
{
    double hb[3], a[3][3];
    fdm_att_momentum(m, g, s, hb);
    q_to_dcm(s->q, a);
    m3t_mul_v(a, hb, hi);
}

/* An axisymmetric body without wheels: transverse moment it, spin moment is about z. */
static void axisym(struct fdm_att_model *m, struct fdm_att_geom *g, double it, double is)
{
    memset(m, 0, sizeof(*m));
    m->i_sys[0][0] = m->i_sys[1][1] = it;
    m->i_sys[2][2] = is;
    double zero[FDM_MAX_WHEELS] = {0};
    assert_int_equal(fdm_att_geom(m, zero, g), 0);
}

/* Nutation angle: of the momentum from the body z axis. */
static double theta(const struct fdm_att_model *m, const struct fdm_att_geom *g,
                    const struct fdm_att_state *s)
{
    double h[3];
    fdm_att_momentum(m, g, s, h);
    return acos(fabs(h[2]) / v3_norm(h));
}

/* Spins about z at 50 rpm with nutation theta0 and runs torque-free with the damper. */
static double run_damped(double it, double is, double tau, double theta0, double seconds,
                         double *dh_rel, int *energy_rose)
{
    struct fdm_att_model m;
    struct fdm_att_geom g;
    axisym(&m, &g, it, is);
    struct fdm_att_state s = {{1, 0, 0, 0}, {0, 0, 0}, {0, 0}};
    double w = 50.0 * 2.0 * M_PI / 60.0, hz = is * w;
    /* H at theta0 from z: h = (H sin, 0, H cos), w = I^-1 h. */
    s.w_b[0] = hz * tan(theta0) / it;
    s.w_b[2] = w;
    double h0[3], h1[3], d[3], zero3[3] = {0, 0, 0}, tm[FDM_MAX_WHEELS] = {0};
    h_inertial(&m, &g, &s, h0);
    double e = fdm_att_energy(&m, &g, &s);
    long n = (long)(seconds / 0.01 + 0.5);
    *dh_rel = 0.0;
    *energy_rose = 0;
    for (long i = 0; i < n; i++) {
        fdm_att_step(&m, &g, &s, zero3, tm, 0.01);
        fdm_damper_step(&m, &g, &s, tau, 0.01);
        if (i % 100 == 99) {
            h_inertial(&m, &g, &s, h1);
            v3_sub(h1, h0, d);
            *dh_rel = fmax(*dh_rel, v3_norm(d) / v3_norm(h0));
            double e1 = fdm_att_energy(&m, &g, &s);
            if (e1 > e * (1.0 + 1e-12))
                *energy_rose = 1;
            e = e1;
        }
    }
    return theta(&m, &g, &s);
}

/* Major axis (sigma = 800/600): theta(t) = theta0 exp(-(sigma - 1) t / tau). Tolerance 2 % of the
 * predicted angle: the model's rate is (1/tau) sin(angle of w from H), whose small-angle
 * linearisation is good to theta^2 (3 deg: 0.3 %), plus the RK4 error at 10 ms (1e-9). */
static void test_damper_major_axis(void **state)
{
    (void)state;
    double dh, th0 = 3.0 * DEG, tau = 120.0, sigma = 800.0 / 600.0, t = 720.0;
    int rose;
    double th = run_damped(600.0, 800.0, tau, th0, t, &dh, &rose);
    double want = th0 * exp(-(sigma - 1.0) * t / tau);
    printf("major axis: theta %.4f deg after %.0f s, theory %.4f deg; |dH|/H %.2e\n", th / DEG, t,
           want / DEG, dh);
    assert_near(th, want, 0.02 * want);
    /* The damper is internal: the inertial momentum stays. What moves it is rounding in the
     * attitude and rate rebuilt every step (~1e-14 a step over 72,000 steps). */
    assert_true(dh < 1e-8);
    assert_false(rose);
}

/* Minor axis (sigma = 600/800): the same model makes the nutation grow, theta0 exp((1 - sigma)
 * t / tau) while it is small; after 480 s (one time constant) from 0.5 deg, 1.36 deg within 5 %
 * (theta^2 terms at 1.4 deg and the change of sin over the growth). */
static void test_damper_minor_axis_unstable(void **state)
{
    (void)state;
    double dh, th0 = 0.5 * DEG, tau = 120.0, sigma = 600.0 / 800.0, t = 480.0;
    int rose;
    double th = run_damped(800.0, 600.0, tau, th0, t, &dh, &rose);
    double want = th0 * exp((1.0 - sigma) * t / tau);
    printf("minor axis: theta %.4f deg after %.0f s, theory %.4f deg\n", th / DEG, t, want / DEG);
    assert_near(th, want, 0.05 * want);
    assert_true(dh < 1e-8);
    assert_false(rose); /* it still loses energy: toward the flat spin */
}

static struct fdm_harness *leop_harness(double tau_s)
{
    struct fdm_harness *h = malloc(sizeof(*h));
    assert_non_null(h);
    assert_int_equal(fdm_h_load(h, "2027-06-10T21:30:00Z"), 0);
    assert_true(h->params->n_mass_sets >= 3);
    for (unsigned i = 0; i < h->params->n_mass_sets; i++)
        h->params->mass_sets[i].damper_tau_s = tau_s;
    memset(&h->init, 0, sizeof(h->init));
    h->init.orbit = FDM_ORBIT_KEPLER;
    h->init.sma_km = 24371.137;
    h->init.ecc = 0.730085;
    h->init.inc_deg = 7.0;
    h->init.raan_deg = 300.0;
    h->init.aop_deg = 178.0;
    h->init.ta_deg = 180.0;
    h->init.attitude = FDM_ATT_SPIN_RADEC;
    h->init.spin_axis[1] = 1.0;
    h->init.spin_radec_deg[0] = 27.7;
    h->init.spin_radec_deg[1] = -7.6;
    h->init.spin_rpm = 50.0;
    h->init.w_body_dps[0] = 2.0; /* some nutation */
    h->init.n_wheel_rpm = 2;
    snprintf(h->init.mass_set, sizeof(h->init.mass_set), "transfer");
    h->init.akm_propellant_kg = 1075.0;
    h->initp = &h->init;
    return h;
}

/* The transfer-orbit set's mass and inertia come from the set plus its propellant; torque-free
 * (no damper, no inputs) the spin keeps the inertial momentum and the energy to 1e-9 over 10
 * minutes (RK4 at 10 ms; the environment torques are zero without surfaces or dipoles: SRP acts
 * through a 3 cm offset, ~1e-5 N m, below 1e-9 of H over this time). */
static void test_transfer_set_torque_free(void **state)
{
    (void)state;
    struct fdm_harness *h = leop_harness(0.0);
    h->params->srp.area_m2 = 0.0;
    assert_int_equal(fdm_h_start(h), 0);
    const struct fdm_mass_set *ts = &h->params->mass_sets[0];
    assert_near(fdm_h_get(h, "FDM.MASS"), ts->dry_mass_kg + h->params->propellant_kg + 1075.0,
                1e-9);
    assert_near(fdm_h_get(h, "FDM.MASS_SET"), 0.0, 0.0);
    /* Body yy: dry + hydrazine + grain per kg, plus the wheels' share. */
    double iyy = ts->inertia.yy + h->params->propellant_kg * ts->propellant_inertia.yy +
                 1075.0 * ts->akm_inertia.yy;
    assert_true(h->st.am.i_sys[1][1] > iyy && h->st.am.i_sys[1][1] < iyy + 10.0);
    double h0[3], h1[3], d[3];
    h_inertial(&h->st.am, &h->st.geom, &h->st.att, h0);
    double e0 = fdm_att_energy(&h->st.am, &h->st.geom, &h->st.att);
    for (int i = 0; i < 60000; i++)
        fdm_h_step(h);
    h_inertial(&h->st.am, &h->st.geom, &h->st.att, h1);
    v3_sub(h1, h0, d);
    double e1 = fdm_att_energy(&h->st.am, &h->st.geom, &h->st.att);
    printf("transfer set torque-free 600 s: |dH|/H %.2e, dE/E %.2e\n", v3_norm(d) / v3_norm(h0),
           fabs(e1 - e0) / e0);
    assert_true(v3_norm(d) / v3_norm(h0) < 1e-9);
    assert_true(fabs(e1 - e0) / e0 < 1e-9);
    fdm_h_free(h);
    free(h);
}

/* Deployment (a test input standing in for EPS.SA.DEPLOYED) switches to the deployed set with
 * the inertial momentum kept: the spin rate about pitch scales with the inverse of the pitch
 * inertia (conservation of angular momentum), here within 1 % (the nutation's share). */
static void test_deployment_keeps_momentum(void **state)
{
    (void)state;
    struct fdm_harness *h = leop_harness(0.0);
    h->init.w_body_dps[0] = 0.0;
    h->init.spin_rpm = 5.0;
    h->params->srp.area_m2 = 0.0;
    snprintf(h->params->deploy_input, sizeof(h->params->deploy_input), "TST.DEPLOYED");
    char err[128];
    pool_id dep = pool_define(&h->pool, "TST.DEPLOYED", "", "test", err, sizeof(err));
    assert_true(dep >= 0);
    pool_put(&h->pool, dep, 0.0, 0);
    assert_int_equal(fdm_h_start(h), 0);
    for (int i = 0; i < 100; i++)
        fdm_h_step(h);
    double h0[3], h1[3], d[3];
    h_inertial(&h->st.am, &h->st.geom, &h->st.att, h0);
    double iyy0 = h->st.am.i_sys[1][1], spin0 = fdm_h_get(h, "FDM.SPIN_RATE");
    pool_put(&h->pool, dep, 1.0, h->t_ns);
    fdm_h_step(h);
    assert_near(fdm_h_get(h, "FDM.MASS_SET"), 2.0, 0.0);
    h_inertial(&h->st.am, &h->st.geom, &h->st.att, h1);
    v3_sub(h1, h0, d);
    assert_true(v3_norm(d) / v3_norm(h0) < 1e-9);
    double iyy1 = h->st.am.i_sys[1][1], spin1 = fdm_h_get(h, "FDM.SPIN_RATE");
    printf("deployment: Iyy %.1f -> %.1f kg m^2, spin %.3f -> %.3f rpm\n", iyy0, iyy1, spin0,
           spin1);
    assert_near(spin1, spin0 * iyy0 / iyy1, 0.01 * spin1);
    fdm_h_free(h);
    free(h);
}

/* The density function reproduces its table (band bases exact, inside a band the exponential),
 * gives none above 1000 km, and a malformed table is refused with its line. */
static void test_atmosphere_table(void **state)
{
    (void)state;
    struct fdm_harness *h = leop_harness(0.0);
    const struct fdm_atmos *a = &h->params->atmos;
    assert_true(a->n >= 20);
    assert_near(fdm_atmos_density(a, 200.0), 2.789e-10, 1e-15);
    assert_near(fdm_atmos_density(a, 225.0), 2.789e-10 * exp(-25.0 / 37.105), 1e-16);
    assert_near(fdm_atmos_density(a, 0.0), 1.225, 1e-12);
    assert_true(fdm_atmos_density(a, 1000.5) == 0.0);
    assert_true(fdm_atmos_density(a, 35786.0) == 0.0);
    char path[] = "/tmp/artss_atm_XXXXXX", err[256];
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fputs("# test\n0 1.225 7.2\n25 -1 6.3\n", f);
    fclose(f);
    struct fdm_atmos bad;
    assert_int_equal(fdm_atmos_load(path, &bad, err, sizeof(err)), -1);
    printf("refused: %s\n", err);
    assert_non_null(strstr(err, ":3:"));
    remove(path);
    fdm_h_free(h);
    free(h);
}

/* Drag decay of a GTO (perigee 200 km) over one revolution, central gravity and drag only,
 * against Gauss's equation da/dt = 2 a^2 / mu (v . a_drag), integrated in true anomaly along the
 * unperturbed ellipse with the same density model and the atmosphere turning with the Earth.
 * Tolerance 2 % of the decay: the orbit's own change over the revolution (the decay shifts the
 * perigee passage by a fraction of Delta a / a ~ 1e-5) and the quadrature (20000 points, 1e-4)
 * are far below it; the frame difference (GCRS vs the Earth's rotation axis of date, 0.4 deg)
 * changes the co-rotation term's 5 % share by 0.7 %. */
static void test_drag_decay_gto(void **state)
{
    (void)state;
    struct fdm_harness *h = leop_harness(0.0);
    struct fdm_force_model fm;
    struct fdm_orbit_caches c;
    struct fdm_orbit_load ld;
    ou_model(h, 0, 0, false, false, false, false, &fm);
    fm.atm = &h->params->atmos;
    fm.cd_area_m2 = h->params->drag.cd * h->params->drag.area_m2;
    ou_caches(h, 3600, &c);
    ou_load(h, &ld);
    ld.mass_kg = 2630.0;
    double mu = h->params->grav.gm_m3s2, re = h->params->grav.r_m;
    double rp = re + 200e3, ra = re + 35786e3, a0 = 0.5 * (rp + ra), e = (ra - rp) / (ra + rp);
    /* Start at apogee in the equator plane (i = 0), so one period brings it back to apogee. */
    double vap = sqrt(mu * (2.0 / ra - 1.0 / a0));
    double x[6] = {-ra, 0, 0, 0, -vap, 0}, t = 0.0;
    double period = 2.0 * M_PI * sqrt(a0 * a0 * a0 / mu);
    fdm_orbit_propagate(&fm, &c, &ld, &t, x, period, 60.0);
    double r = v3_norm(x), v2 = v3_dot(x + 3, x + 3);
    double a1 = 1.0 / (2.0 / r - v2 / mu);
    /* Reference: quadrature in true anomaly. */
    double p = a0 * (1 - e * e), hh = sqrt(mu * p), da = 0.0, we = 7.292115e-5;
    int n = 20000;
    for (int k = 0; k < n; k++) {
        double f = (k + 0.5) * 2.0 * M_PI / n, rr = p / (1 + e * cos(f));
        double rv[3] = {rr * cos(f), rr * sin(f), 0};
        double vv[3] = {-mu / hh * sin(f), mu / hh * (e + cos(f)), 0};
        double vr[3] = {vv[0] + we * rv[1], vv[1] - we * rv[0], 0};
        double rho = fdm_atmos_density(fm.atm, (rr - re) * 1e-3);
        double ad = -0.5 * rho * fm.cd_area_m2 / ld.mass_kg * v3_norm(vr);
        double adot = 2.0 * a0 * a0 / mu * ad * v3_dot(vv, vr);
        da += adot * rr * rr / hh * (2.0 * M_PI / n);
    }
    printf("drag, one GTO revolution: Delta a %.2f m (simulated), %.2f m (Gauss quadrature)\n",
           a1 - a0, da);
    assert_true(da < -1.0); /* a real decay, not rounding */
    assert_near(a1 - a0, da, 0.02 * fabs(da));
    fdm_h_free(h);
    free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_damper_major_axis),
        cmocka_unit_test(test_damper_minor_axis_unstable),
        cmocka_unit_test(test_transfer_set_torque_free),
        cmocka_unit_test(test_deployment_keeps_momentum),
        cmocka_unit_test(test_atmosphere_table),
        cmocka_unit_test(test_drag_decay_gto),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

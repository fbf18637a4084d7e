/* The FDM through its model interface: the real spacecraft and scenario files through the
 * kernel's loader, pool outputs, thrust on/off honoured to the 10 ms tick with propellant use,
 * magnetic torquer and pivot inputs, and start-up errors that name what is wrong. Inputs come
 * from test-only pool entries (TST.*) standing in for actuator models of a later issue. */
#include "testutil.h"

#include <string.h>

#include "fdm_harness.h"
#include "kernel/sim.h"
#include "models/fdm/fdm_vec.h"

#define DEG (M_PI / 180.0)

static struct fdm_harness *load(void)
{
    struct fdm_harness *h = malloc(sizeof(*h));
    assert_non_null(h);
    assert_int_equal(fdm_h_load(h, "2027-03-15T00:00:00Z"), 0);
    return h;
}

static void define(struct fdm_harness *h, const char *name)
{
    char err[200];
    assert_true(pool_define(&h->pool, name, "", "test", err, sizeof(err)) >= 0);
}

static void put(struct fdm_harness *h, const char *name, double v)
{
    pool_put(&h->pool, pool_find(&h->pool, name), v, h->t_ns);
}

static void test_default_scenario_through_kernel(void **state)
{
    (void)state;
    char err[512];
    struct evlog *log = malloc(sizeof(*log));
    assert_int_equal(evlog_init(log, NULL, err, sizeof(err)), 0);
    const char *dd = getenv("ARTSS_DATA_DIR");
    struct sim_core *c = sim_core_build(dd ? dd : ARTSS_DATA_DIR, "default", log, err, sizeof(err));
    if (!c)
        fail_msg("%s", err);
    for (int i = 0; i < 360000; i++) /* one hour */
        sim_core_tick(c, log);
    const struct pool *p = &c->pool;
#define G(n) pool_get(p, pool_find(p, n))
    printf("after 1 h: lon %.6f lat %.6f alt %.3f km, sma %.3f, inc %.5f, rpy %.4f %.4f %.4f, "
           "|B| %.1f nT, H %.3f\n",
           G("FDM.LON"), G("FDM.LAT"), G("FDM.ALT"), G("FDM.SMA"), G("FDM.INC"), G("FDM.ROLL"),
           G("FDM.PITCH"), G("FDM.YAW"),
           sqrt(G("FDM.MAG_B_X") * G("FDM.MAG_B_X") + G("FDM.MAG_B_Y") * G("FDM.MAG_B_Y") +
                G("FDM.MAG_B_Z") * G("FDM.MAG_B_Z")),
           G("FDM.H_TOTAL"));
    /* On station at 116 E: in an hour the longitude moves by < 0.001 deg (drift accelerations
     * are 0.002 deg/day^2), the altitude is the geostationary 35786 km within 5 km (J2 and
     * luni-solar radial terms), the orbit equatorial to 0.01 deg. */
    assert_near(G("FDM.LON"), 116.0, 1e-3);
    assert_near(G("FDM.LAT"), 0.0, 0.01);
    assert_near(G("FDM.ALT"), 35786.0, 5.0);
    assert_true(G("FDM.INC") < 0.01);
    /* Uncontrolled, the nadir attitude departs only through disturbance torques (1e-5 N m on
     * 1500 kg m^2 for an hour: ~0.05 deg) and the wheel's gyroscopic stiffness. */
    assert_true(fabs(G("FDM.ROLL")) < 0.5 && fabs(G("FDM.YAW")) < 0.5);
    /* The wheel holds 0.0955 kg m^2 x 5000 rpm = 50.0 N m s; the body adds I w. */
    assert_near(G("FDM.H_TOTAL"), 0.0955 * 5000 * M_PI / 30, 0.1);
    assert_near(G("FDM.MASS"), 1500.0, 1e-9);
    double q2 = G("FDM.Q0") * G("FDM.Q0") + G("FDM.Q1") * G("FDM.Q1") + G("FDM.Q2") * G("FDM.Q2") +
                G("FDM.Q3") * G("FDM.Q3");
    assert_near(q2, 1.0, 1e-12);
#undef G
    sim_core_free(c);
    evlog_close(log);
    free(log);
}

/* Runs to end_tick; a force of f_n along body x and the matching mass flow from tick on_tick
 * (inclusive) for n_ticks ticks. Returns the final GCRS velocity [m/s] and propellant. */
static void burn(int on_tick, int n_ticks, int end_tick, double f_n, double isp_s, double v[3],
                 double *prop)
{
    struct fdm_harness *h = load();
    h->params->n_force_inputs = 1;
    snprintf(h->params->force_inputs[0].name, FDM_NAME_LEN, "TST.FORCE_B");
    h->params->n_mass_flow_inputs = 1;
    snprintf(h->params->mass_flow_inputs[0], FDM_NAME_LEN, "TST.MDOT");
    define(h, "TST.FORCE_B_X");
    define(h, "TST.FORCE_B_Y");
    define(h, "TST.FORCE_B_Z");
    define(h, "TST.MDOT");
    assert_int_equal(fdm_h_start(h), 0);
    for (int k = 1; k <= end_tick; k++) {
        /* What an actuator model wrote in tick k-1 acts during tick k. */
        int on = k >= on_tick && k < on_tick + n_ticks;
        put(h, "TST.FORCE_B_X", on ? f_n : 0.0);
        put(h, "TST.MDOT", on ? f_n / (isp_s * 9.80665) : 0.0);
        fdm_h_step(h);
    }
    memcpy(v, h->st.x + 3, 3 * sizeof(double));
    *prop = h->st.propellant_kg;
    fdm_h_free(h);
    free(h);
}

static void test_thrust_honours_tick(void **state)
{
    (void)state;
    double v0[3], v1[3], v2[3], v3[3], p0, p1, p2, d1[3], d2[3];
    const double f = 22.0, isp = 290.0;              /* a bipropellant REA */
    const int on = 1001, n = 2345, end = on + n - 1; /* 23.45 s from t = 10.00 s */
    burn(on, 0, end, f, isp, v0, &p0);
    burn(on, n, end, f, isp, v1, &p1);
    double m0 = 1500.0, ve = isp * 9.80665, tb = n * 0.01;
    double dv1 = ve * log(m0 / (m0 - f / ve * tb));
    v3_sub(v1, v0, d1);
    /* Differences between the runs: the body x axis turns with the orbit (7.3e-5 rad/s) during
     * the burn, shortening the vector sum by (w T)^2/24 = 1e-7 of dv; and the burn displaces
     * the satellite by up to a T^2/2, where the gravity differs by at most 3 n^2 that. */
    double n2 = 3.986e14 / pow(42164e3, 3);
    double tol = 1.2e-7 * dv1 + 3 * n2 * (0.5 * f / m0 * tb * tb) * tb;
    printf("burn %.2f s: dv %.9f m/s (rocket equation %.9f, tolerance %.2g)\n", tb, v3_norm(d1),
           dv1, tol);
    assert_near(v3_norm(d1), dv1, tol);
    assert_near(p0 - p1, f / ve * tb, 1e-9);
    assert_near(p0, 670.0, 0.0); /* no flow, no use */
    /* One tick more, compared at t = 60 s with the same burn: adds F/m * 0.01 s = 0.147 mm/s;
     * the gravity term is now 3 n^2 (0.147 mm/s x 27 s) x 27 s ~ 2e-9 m/s: 1e-4 relative. */
    burn(on, n, 6000, f, isp, v3, &p1);
    burn(on, n + 1, 6000, f, isp, v2, &p2);
    v3_sub(v2, v3, d2);
    double step = f / (m0 - f / ve * tb) * 0.01;
    printf("one more tick adds %.6f mm/s (F/m dt = %.6f)\n", v3_norm(d2) * 1e3, step * 1e3);
    assert_near(v3_norm(d2), step, 1e-4 * step);
}

static void test_torquer_and_pivot_inputs(void **state)
{
    (void)state;
    struct fdm_harness *h = load();
    h->params->n_dipole_inputs = 1;
    snprintf(h->params->dipole_inputs[0], FDM_NAME_LEN, "TST.DIPOLE_B");
    snprintf(h->params->wheels[0].pivot_angle_input, FDM_NAME_LEN, "TST.PIVOT1");
    define(h, "TST.DIPOLE_B_X");
    define(h, "TST.DIPOLE_B_Y");
    define(h, "TST.DIPOLE_B_Z");
    define(h, "TST.PIVOT1");
    /* Only the magnetic torque acts on H: switch off SRP for this check. */
    h->params->srp.area_m2 = 0.0;
    assert_int_equal(fdm_h_start(h), 0);
    double hi0[3], hi1[3], hb[3], a[3][3], tsum[3] = {0, 0, 0};
    fdm_att_momentum(&h->params->att, &h->st.geom, &h->st.att, hb);
    q_to_dcm(h->st.att.q, a);
    m3t_mul_v(a, hb, hi0);
    for (int k = 1; k <= 10000; k++) { /* 100 s, 20 A m^2 along roll */
        put(h, "TST.DIPOLE_B_X", 20.0);
        put(h, "TST.PIVOT1", k > 5000 ? 1.5 : 0.0);
        double m[3] = {20.0, 0, 0}, bb[3], tq[3], ti[3];
        q_to_dcm(h->st.att.q, a);
        m3_mul_v(a, h->st.b_gcrs_nt, bb);
        v3_scale(bb, 1e-9, bb);
        v3_cross(m, bb, tq);
        m3t_mul_v(a, tq, ti);
        v3_axpy(tsum, 0.01, ti, tsum);
        fdm_h_step(h);
    }
    fdm_att_momentum(&h->params->att, &h->st.geom, &h->st.att, hb);
    q_to_dcm(h->st.att.q, a);
    m3t_mul_v(a, hb, hi1);
    double dh[3];
    v3_sub(hi1, hi0, dh);
    /* Inertial H changes by the integral of M x B (2e-6 N m for 100 s = 2e-4 N m s); the pivot
     * step at 50 s is internal and must not change it. The torque is sampled at the start of
     * each tick while the body turns by 7e-7 rad per tick: 1e-3 relative. */
    printf("torquer: dH = (%.4e, %.4e, %.4e), integral of torque (%.4e, %.4e, %.4e)\n", dh[0],
           dh[1], dh[2], tsum[0], tsum[1], tsum[2]);
    double e[3];
    v3_sub(dh, tsum, e);
    assert_true(v3_norm(e) < 1e-3 * v3_norm(tsum));
    assert_near(fdm_h_get(h, "FDM.MWA1_PIVOT"), 1.5, 1e-12);
    fdm_h_free(h);
    free(h);
}

static void test_lever_torque_and_state_orbit(void **state)
{
    (void)state;
    struct fdm_harness *h = load();
    /* A GCRS state vector: what goes in comes out at t = 0. */
    h->init.orbit = FDM_ORBIT_STATE;
    double r[3] = {-20000.0, 36000.0, 1500.0}, v[3] = {-2.62, -1.46, 0.05};
    memcpy(h->init.r_gcrs_km, r, sizeof(r));
    memcpy(h->init.v_gcrs_kms, v, sizeof(v));
    h->init.attitude = FDM_ATT_QUATERNION;
    h->init.q_gcrs2body[0] = 1.0;
    h->initp = &h->init;
    /* AKM-like force with a 1 cm offset from the centre of mass: torque = lever x F. */
    h->params->n_force_inputs = 1;
    snprintf(h->params->force_inputs[0].name, FDM_NAME_LEN, "TST.AKM_B");
    h->params->force_inputs[0].lever_m[0] = 0.01;
    h->params->srp.area_m2 = 0.0;
    define(h, "TST.AKM_B_X");
    define(h, "TST.AKM_B_Y");
    define(h, "TST.AKM_B_Z");
    assert_int_equal(fdm_h_start(h), 0);
    assert_near(fdm_h_get(h, "FDM.R_ECI_X"), r[0], 1e-9);
    assert_near(fdm_h_get(h, "FDM.V_ECI_Z"), v[2], 1e-12);
    assert_near(fdm_h_get(h, "FDM.SUN_ASPECT_Y"), acos(fdm_h_get(h, "FDM.SUN_B_Y")) / DEG, 1e-9);
    double w0[3], hb0[3], hb1[3], a[3][3], hi0[3], hi1[3];
    memcpy(w0, h->st.att.w_b, sizeof(w0));
    fdm_att_momentum(&h->params->att, &h->st.geom, &h->st.att, hb0);
    q_to_dcm(h->st.att.q, a);
    m3t_mul_v(a, hb0, hi0);
    for (int k = 0; k < 100; k++) { /* 1 s of 400 N along +z: torque (0.01,0,0) x (0,0,400) */
        put(h, "TST.AKM_B_Z", 400.0);
        fdm_h_step(h);
    }
    fdm_att_momentum(&h->params->att, &h->st.geom, &h->st.att, hb1);
    q_to_dcm(h->st.att.q, a);
    m3t_mul_v(a, hb1, hi1);
    /* lever x F = (0.01, 0, 0) x (0, 0, 400) = (0, -4, 0) N m for 1 s; the body hardly turns
     * (wheel bias), so inertial and body changes agree to ~1e-4. */
    assert_near(hi1[1] - hi0[1], -4.0, 4e-3);
    assert_near(hi1[0] - hi0[0], 0.0, 4e-3);
    assert_near(hi1[2] - hi0[2], 0.0, 4e-3);
    fdm_h_free(h);
    free(h);
}

static void test_tick_output_matches_orbit_propagator(void **state)
{
    (void)state;
    struct fdm_harness *h = load();
    assert_int_equal(fdm_h_start(h), 0);
    double x0[6];
    memcpy(x0, h->st.x, sizeof(x0));
    const long ticks = 6 * 360000 + 1234; /* 6 h 12.34 s: between two orbit steps */
    for (long k = 0; k < ticks; k++)
        fdm_h_step(h);
    /* The same force model propagated alone, its last step cut to land on that instant. */
    struct fdm_force_model fm = {&h->params->grav, 8,    8,  true, true, true, true,
                                 h->params->surf,  NULL, 0.0};
    struct fdm_orbit_caches c;
    fdm_time_init(&h->epoch, &c.time);
    fdm_earth_cache_init(&c.earth, 3600);
    fdm_ephem_cache_init(&c.ephem, 3600);
    struct fdm_orbit_load ld;
    memset(&ld, 0, sizeof(ld));
    ld.mass_kg = 1500.0;
    double t = 0, x[6], d[3];
    memcpy(x, x0, sizeof(x));
    fdm_orbit_propagate(&fm, &c, &ld, &t, x, (double)ticks * 0.01, 60.0);
    v3_sub(x, h->st.x, d);
    double dv[3];
    v3_sub(x + 3, h->st.x + 3, dv);
    printf("model tick output vs orbit propagator after 6 h: %.3g m, %.3g m/s\n", v3_norm(d),
           v3_norm(dv));
    /* Differences: cubic Hermite interpolation inside the 60 s step (4e-5 m at GEO) and the
     * different last step (RK4 error of a 12 s step vs a 60 s one, < 1e-3 m). */
    assert_true(v3_norm(d) < 1e-3);
    assert_true(v3_norm(dv) < 1e-6);
    fdm_h_free(h);
    free(h);
}

static void test_field_hold_cost(void **state)
{
    (void)state;
    struct fdm_harness *h = load();
    assert_int_equal(fdm_h_start(h), 0);
    double worst_b = 0, worst_s = 0;
    for (int k = 0; k < 60000; k++) { /* 10 minutes, against the exact values at every tick */
        fdm_h_step(h);
        double m[3][3], ri[3], bi[3], bg[3], d[3], sun[3];
        fdm_earth_itrs(&h->st.earth, &h->st.oc.time, h->st.t_s, m, NULL);
        m3_mul_v(m, h->st.x, ri);
        fdm_igrf_field(&h->st.igrf, ri, bi);
        m3t_mul_v(m, bi, bg);
        v3_sub(bg, h->st.b_gcrs_nt, d);
        if (v3_norm(d) / v3_norm(bg) > worst_b)
            worst_b = v3_norm(d) / v3_norm(bg);
        fdm_ephem_eval(&h->st.ephem, &h->st.oc.time, h->st.t_s, sun, NULL);
        double us[3], uh[3];
        v3_sub(sun, h->st.x, us);
        v3_unit(us, us);
        v3_sub(h->st.sun_gcrs_m, h->st.x, uh);
        v3_unit(uh, uh);
        v3_sub(us, uh, d);
        if (v3_norm(d) > worst_s)
            worst_s = v3_norm(d);
    }
    printf("1 s hold of the slow environment: B error %.2g (relative), Sun direction %.2g rad\n",
           worst_b, worst_s);
    /* B turns with the Earth (7.3e-5 rad/s) as seen in GCRS; the Sun line turns with the
     * spacecraft's orbital motion seen from 1 au (3 km/s / 1.5e11 m) plus the Sun's (2e-7 rad/s):
     * 1 s of each. */
    assert_true(worst_b < 1e-4);
    assert_true(worst_s < 1e-6);
    fdm_h_free(h);
    free(h);
}

static void test_errors_name_the_problem(void **state)
{
    (void)state;
    struct fdm_harness *h = load();
    h->params->n_torque_inputs = 1;
    snprintf(h->params->torque_inputs[0], FDM_NAME_LEN, "NOPE.TORQUE_B");
    assert_int_not_equal(fdm_h_start(h), 0);
    assert_non_null(strstr(h->setup.err, "NOPE.TORQUE_B_X"));

    char field[64], why[200];
    struct fdm_params *p = h->params;
    p->n_torque_inputs = 0;
    assert_int_equal(fdm_params_check(p, field, sizeof(field), why, sizeof(why)), 0);
    p->gravity_degree = 13;
    assert_int_equal(fdm_params_check(p, field, sizeof(field), why, sizeof(why)), -1);
    assert_string_equal(field, "gravity_degree");
    p->gravity_degree = 8;
    double zz = p->inertia.zz;
    p->inertia.zz = 5000.0;
    assert_int_equal(fdm_params_check(p, field, sizeof(field), why, sizeof(why)), -1);
    assert_string_equal(field, "inertia_kgm2");
    p->inertia.zz = zz;
    p->orbit_step_s = 60.005;
    assert_int_equal(fdm_params_check(p, field, sizeof(field), why, sizeof(why)), -1);
    assert_string_equal(field, "orbit_step_s");
    p->orbit_step_s = 60.0;
    p->srp.cr = 2.5;
    assert_int_equal(fdm_params_check(p, field, sizeof(field), why, sizeof(why)), -1);
    assert_string_equal(field, "srp.cr");
    p->srp.cr = 1.3;
    snprintf(p->gravity_file, FDM_PATH_LEN, "env/missing.cof");
    char err[512];
    assert_int_equal(fdm_params_prepare(p, ARTSS_DATA_DIR, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "env/missing.cof"));
    fdm_h_free(h);
    free(h);
}

static void test_initial_conditions(void **state)
{
    (void)state;
    struct fdm_harness *h = load();
    /* Keplerian transfer orbit, spinning at 55 rpm about roll. */
    h->init.orbit = FDM_ORBIT_KEPLER;
    h->init.sma_km = 24400;
    h->init.ecc = 0.73;
    h->init.inc_deg = 7.0;
    h->init.raan_deg = 30;
    h->init.aop_deg = 178;
    h->init.ta_deg = 10;
    h->init.attitude = FDM_ATT_QUATERNION;
    h->init.q_gcrs2body[0] = 1.0;
    h->init.spin_rpm = 55.0;
    h->init.spin_axis[0] = 1.0;
    h->init.n_wheel_rpm = 2; /* wheels off in transfer orbit */
    h->initp = &h->init;
    assert_int_equal(fdm_h_start(h), 0);
    assert_near(fdm_h_get(h, "FDM.SMA"), 24400, 1e-3);
    assert_near(fdm_h_get(h, "FDM.ECC"), 0.73, 1e-9);
    assert_near(fdm_h_get(h, "FDM.INC"), 7.0, 1e-9);
    assert_near(fdm_h_get(h, "FDM.RAAN"), 30, 1e-9);
    assert_near(fdm_h_get(h, "FDM.AOP"), 178, 1e-9);
    assert_near(fdm_h_get(h, "FDM.TA"), 10, 1e-9);
    assert_near(fdm_h_get(h, "FDM.W_B_X"), 55 * 6.0, 1e-9);
    double h0 = fdm_h_get(h, "FDM.H_TOTAL");
    for (int k = 0; k < 1000; k++)
        fdm_h_step(h);
    /* Ten seconds later |H| is unchanged: the only torque is SRP (~1e-5 N m x 10 s on 8000
     * N m s: 1e-8). The roll rate itself nutates, roll not being exactly a principal axis. */
    assert_near(fdm_h_get(h, "FDM.H_TOTAL"), h0, 1e-7 * h0);
    assert_true(fdm_h_get(h, "FDM.TA") > 10.0);

    /* Nadir with offsets: the reported roll/pitch/yaw are the offsets asked. */
    h->init.orbit = FDM_ORBIT_GEO;
    h->init.lon_deg = -15.0;
    h->init.attitude = FDM_ATT_NADIR;
    h->init.spin_rpm = 0;
    h->init.rpy_deg[0] = 0.3;
    h->init.rpy_deg[1] = -0.2;
    h->init.rpy_deg[2] = 1.1;
    h->init.n_wheel_rpm = 0;
    pool_clear(&h->pool);
    assert_int_equal(fdm_h_start(h), 0);
    assert_near(fdm_h_get(h, "FDM.ROLL"), 0.3, 1e-9);
    assert_near(fdm_h_get(h, "FDM.PITCH"), -0.2, 1e-9);
    assert_near(fdm_h_get(h, "FDM.YAW"), 1.1, 1e-9);
    assert_near(fdm_h_get(h, "FDM.LON"), -15.0, 1e-9);
    assert_near(fdm_h_get(h, "FDM.MWA1_SPEED"), 5000.0, 1e-9); /* nominal_rpm */
    /* Nadir in body axes is +z rotated by the offsets: mostly +z. */
    assert_true(fdm_h_get(h, "FDM.NADIR_B_Z") > 0.999);
    fdm_h_free(h);
    free(h);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_scenario_through_kernel),
        cmocka_unit_test(test_thrust_honours_tick),
        cmocka_unit_test(test_torquer_and_pivot_inputs),
        cmocka_unit_test(test_lever_torque_and_state_orbit),
        cmocka_unit_test(test_tick_output_matches_orbit_propagator),
        cmocka_unit_test(test_field_hold_cost),
        cmocka_unit_test(test_errors_name_the_problem),
        cmocka_unit_test(test_initial_conditions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

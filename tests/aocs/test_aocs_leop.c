/* The AKM on the whole simulator core (tests/aocs/gto_apogee.yaml: the LEOP spacecraft just
 * before its first apogee): firing gated by the commanded apogee pass (early fires refused and
 * logged, immediate or timed), the burn's velocity change against the rocket equation from the
 * motor data, and the orbit after the burn against a two-body computation from that velocity
 * change; then the mass set switched at burn-out. */
#include "aocs_core.h"

#include "models/fdm/fdm_params.h"
#include "models/fdm/fdm_vec.h"

#define ISP_S 292.0 /* akm.isp_s in data/spacecraft/artss-geo/spacecraft.yaml */
#define G0    9.80665

static void start(struct aocs_t *t)
{
    at_build_scenario(t, ARTSS_AOCS_TEST_DIR "/gto_apogee.yaml");
    /* Separation configuration: no three-axis control while spinning. */
    assert_int_equal(at_cmd(t, "ace", "power", 0), 0);
    assert_int_equal(at_cmd(t, "mwa", "power1", 0), 0);
    assert_int_equal(at_cmd(t, "ryt", "power", 0), 0);
    at_run(t, 1.0);
}

static int log_has(struct aocs_t *t, const char *text)
{
    static struct ev_entry e[64];
    uint64_t after = 0;
    int n;
    while ((n = evlog_since(t->log, after, e, 64)) > 0) {
        for (int i = 0; i < n; i++)
            if (strstr(e[i].text, text))
                return 1;
        after = e[n - 1].seq;
    }
    return 0;
}

/* Pass 2 authorised, the spacecraft in pass 1: AKM_FIRE and a timed fire are both refused, the
 * log says why, the motor stays armed with its grain. */
static void test_early_fire_refused(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t);
    assert_near(at_get(&t, "AKM.APOGEE_PASS"), 1.0, 0.0);  /* inside the window before apogee 1 */
    assert_int_not_equal(at_cmd(&t, "akm", "fire", 1), 0); /* not armed */
    assert_int_equal(at_cmd(&t, "akm", "apogee", 2), 0);
    assert_int_equal(at_cmd(&t, "akm", "arm", 1), 0);
    assert_int_not_equal(at_cmd(&t, "akm", "fire", 1), 0);
    assert_true(log_has(&t, "AKM fire refused: apogee pass 1 is before the authorised pass 2"));
    assert_int_equal(at_cmd(&t, "akm", "fire_time", NS_TO_S(t.c->t_ns) + 5.0), 0);
    at_run(&t, 6.0);
    assert_true(log_has(&t, "timed AKM fire refused"));
    assert_near(at_get(&t, "AKM.STATE"), 1.0, 0.0);
    assert_near(at_get(&t, "AKM.FIRE_TIME"), 0.0, 0.0);
    assert_near(at_get(&t, "AKM.PROPELLANT"), 1075.0, 0.0);
    assert_near(at_get(&t, "FDM.AKM_PROPELLANT"), 1075.0, 0.0);
    /* Safing and re-arming are allowed; a spent-free motor refuses nothing else. */
    assert_int_equal(at_cmd(&t, "akm", "arm", 0), 0);
    assert_near(at_get(&t, "AKM.APOGEE_AUTH"), 2.0, 0.0);
    at_free(&t);
}

static void get3(struct aocs_t *t, const char *base, double scale, double v[3])
{
    static const char *const sfx[3] = {"_X", "_Y", "_Z"};
    char n[64];
    for (int i = 0; i < 3; i++) {
        snprintf(n, sizeof(n), "%s%s", base, sfx[i]);
        v[i] = at_get(t, n) * scale;
    }
}

/* Two-body RK4 propagation (10 ms steps: errors ~1e-12 of the state over minutes). */
static void kepler_rk4(double gm, double x[6], double dt_total)
{
    int n = (int)llround(dt_total / 0.01);
    double h = dt_total / n;
    for (int i = 0; i < n; i++) {
        double k[4][6], y[6];
        for (int st = 0; st < 4; st++) {
            const double c = st == 0 ? 0.0 : (st == 3 ? 1.0 : 0.5);
            for (int j = 0; j < 6; j++)
                y[j] = x[j] + (st ? c * h * k[st - 1][j] : 0.0);
            double r = v3_norm(y), f = -gm / (r * r * r);
            for (int j = 0; j < 3; j++) {
                k[st][j] = y[3 + j];
                k[st][3 + j] = f * y[j];
            }
        }
        for (int j = 0; j < 6; j++)
            x[j] += h / 6.0 * (k[0][j] + 2 * k[1][j] + 2 * k[2][j] + k[3][j]);
    }
}

static void radii(double gm, const double x[6], double *rp, double *ra)
{
    double r = v3_norm(x), v2 = v3_dot(x + 3, x + 3), h[3];
    double a = 1.0 / (2.0 / r - v2 / gm);
    v3_cross(x, x + 3, h);
    double e = sqrt(fmax(0.0, 1.0 - v3_dot(h, h) / (gm * a)));
    *rp = a * (1.0 - e);
    *ra = a * (1.0 + e);
}

/* The burn at the authorised apogee. Delta-v: the velocity after the burn less the two-body
 * coast from ignition, against Isp g0 ln(m0 / m1) with the masses before and after, times the
 * burn's pointing efficiency (the sum of the thrust vectors over the sum of their magnitudes,
 * from the attitude: the misalignment torque cones the spin axis by ~2 deg). Tolerance 1e-4 of
 * the burn: the FDM uses each tick's mass at its start (a bias of half a tick's mass fraction,
 * 4e-5), the Earth's oblateness and the Sun and Moon over 72 s (~1e-3 m/s) and the gravity
 * gradient over the burn's 54 km displacement (~0.01 m/s) that the two-body coast leaves out.
 * Orbit: two-body from the coast state at the thrust centroid plus the rocket-equation
 * delta-v along the measured direction, coasted to the end; perigee and apogee radii against
 * the simulated ones, within what the delta-v tolerance itself moves them (computed below). */
static void test_burn_delta_v_and_orbit(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t);
    const struct fdm_params *fp = at_model(&t, "fdm")->params;
    double gm = fp->grav.gm_m3s2;
    assert_int_equal(at_cmd(&t, "akm", "apogee", 1), 0);
    assert_int_equal(at_cmd(&t, "akm", "arm", 1), 0);
    while (at_get(&t, "FDM.TA") < 179.92)
        at_run(&t, 0.01);
    double x0[6], m0 = at_get(&t, "FDM.MASS"), t0 = NS_TO_S(t.c->t_ns);
    get3(&t, "FDM.R_ECI", 1e3, x0);
    get3(&t, "FDM.V_ECI", 1e3, x0 + 3);
    assert_int_equal(at_cmd(&t, "akm", "fire", 1), 0);
    assert_near(at_get(&t, "FDM.MASS_SET"), 0.0, 0.0);
    /* Impulse centroid from the thrust acceleration the FDM applies (the AKM's output of the
     * tick before, over the mass of that tick). */
    double sum_a = 0.0, sum_ta = 0.0, sum_av[3] = {0, 0, 0}, nut = 0.0;
    while (at_get(&t, "AKM.STATE") != 3.0) {
        double m = at_get(&t, "FDM.MASS"), fb[3], fi[3], q[4], a[3][3];
        get3(&t, "AKM.FORCE_B", 1.0 / m, fb);
        q[0] = at_get(&t, "FDM.Q0"), q[1] = at_get(&t, "FDM.Q1"), q[2] = at_get(&t, "FDM.Q2"),
        q[3] = at_get(&t, "FDM.Q3");
        q_to_dcm(q, a);
        m3t_mul_v(a, fb, fi);
        at_run(&t, 0.01);
        double acc = v3_norm(fi);
        sum_a += acc;
        v3_axpy(sum_av, 1.0, fi, sum_av);
        sum_ta += acc * (NS_TO_S(t.c->t_ns) - 0.005 - t0);
        nut = fmax(nut, at_get(&t, "FDM.NUTATION"));
    }
    /* Pointing efficiency of the burn: the misalignment torque (3 mm lever, ~150 N m) makes the
     * spin axis cone, so the thrust vectors do not all add up. */
    double eta = v3_norm(sum_av) / sum_a;
    at_run(&t, 0.02); /* the FDM takes the last tick's thrust and mass flow */
    /* After the burn, before the case separates (the FDM's mass already shows that). */
    double t1 = NS_TO_S(t.c->t_ns), m1 = m0 - (1075.0 - at_get(&t, "FDM.AKM_PROPELLANT")), x1[6];
    get3(&t, "FDM.R_ECI", 1e3, x1);
    get3(&t, "FDM.V_ECI", 1e3, x1 + 3);
    double xc[6];
    memcpy(xc, x0, sizeof(xc));
    kepler_rk4(gm, xc, t1 - t0);
    double dv[3];
    v3_sub(x1 + 3, xc + 3, dv);
    double dv_sim = v3_norm(dv), dv_rocket = ISP_S * G0 * log(m0 / m1) * eta;
    printf("AKM: m %.2f -> %.2f kg, burn %.2f s, nutation up to %.2f deg, pointing efficiency "
           "%.6f; delta-v %.3f m/s simulated, %.3f m/s rocket equation x efficiency\n",
           m0, m1, at_get(&t, "AKM.BURN_TIME"), nut, eta, dv_sim, dv_rocket);
    assert_true(dv_rocket > 1400.0);
    assert_near(dv_sim, dv_rocket, 1e-4 * dv_rocket);

    /* Two-body orbit from an impulse at the centroid. */
    double tc = sum_ta / sum_a, u[3], rp_ref[3], ra_ref[3];
    v3_unit(dv, u);
    for (int k = 0; k < 3; k++) {
        double mag = dv_rocket * (1.0 + (k - 1) * 1e-4); /* nominal and +-tolerance */
        double y[6];
        memcpy(y, x0, sizeof(y));
        kepler_rk4(gm, y, tc);
        v3_axpy(y + 3, mag, u, y + 3);
        kepler_rk4(gm, y, t1 - t0 - tc);
        radii(gm, y, &rp_ref[k], &ra_ref[k]);
    }
    double rp, ra;
    radii(gm, x1, &rp, &ra);
    double tol_p = fmax(fabs(rp_ref[2] - rp_ref[1]), fabs(rp_ref[0] - rp_ref[1]));
    double tol_a = fmax(fabs(ra_ref[2] - ra_ref[1]), fabs(ra_ref[0] - ra_ref[1]));
    printf("after the burn: perigee %.1f km (two-body %.1f +- %.1f), apogee %.1f km (two-body "
           "%.1f +- %.1f), thrust centroid %.2f s after ignition\n",
           rp * 1e-3, rp_ref[1] * 1e-3, tol_p * 1e-3, ra * 1e-3, ra_ref[1] * 1e-3, tol_a * 1e-3,
           tc);
    assert_near(rp, rp_ref[1], tol_p);
    assert_near(ra, ra_ref[1], tol_a);
    /* Near-synchronous: both radii within 1000 km of the geostationary 42164 km. */
    assert_near(rp, 42164e3, 1000e3);
    assert_near(ra, 42164e3, 1000e3);
    /* Burn-out switched the mass set and separated the case; the motor refuses everything. */
    assert_near(at_get(&t, "AKM.BURNT_OUT"), 1.0, 0.0);
    at_run(&t, 1.0);
    assert_near(at_get(&t, "FDM.MASS_SET"), 1.0, 0.0);
    assert_near(at_get(&t, "FDM.MASS"), m1 - 55.0, 1e-6); /* the 55 kg case */
    assert_true(log_has(&t, "mass properties: set burnout"));
    assert_int_not_equal(at_cmd(&t, "akm", "arm", 1), 0);
    at_free(&t);
}

/* Under-performance (Isp 80 % of nominal): the same grain gives 80 % of the thrust. */
static void test_underperformance(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t);
    double f = 0.8;
    at_anomaly(&t, "akm", "underperformance", true, &f);
    assert_int_equal(at_cmd(&t, "akm", "apogee", 1), 0);
    assert_int_equal(at_cmd(&t, "akm", "arm", 1), 0);
    assert_int_equal(at_cmd(&t, "akm", "fire", 1), 0);
    at_run(&t, 20.0);
    double mdot = at_get(&t, "AKM.MASS_FLOW"), thr = at_get(&t, "AKM.THRUST");
    assert_near(thr, f * mdot * ISP_S * G0, 1e-6 * thr);
    at_free(&t);
}

static void h_inertial(struct aocs_t *t, double hi[3])
{
    double hb[3], q[4], a[3][3];
    get3(t, "FDM.H_B", 1.0, hb);
    q[0] = at_get(t, "FDM.Q0"), q[1] = at_get(t, "FDM.Q1"), q[2] = at_get(t, "FDM.Q2"),
    q[3] = at_get(t, "FDM.Q3");
    q_to_dcm(q, a);
    m3t_mul_v(a, hb, hi);
}

/* One sun-synchronous precession manoeuvre: returns the angle the angular momentum turned and
 * the CPS impulse it took [N s]. */
static double precess(struct aocs_t *t, double phase, int count, double hi0[3], double hi1[3],
                      double *impulse)
{
    h_inertial(t, hi0);
    double i0 = at_get(t, "CPS.IMPULSE");
    assert_int_equal(at_cmd(t, "toc", "prec_phase", phase), 0);
    assert_int_equal(at_cmd(t, "toc", "prec_start", 1), 0);
    at_run(t, 0.02);
    assert_near(at_get(t, "TOC.MODE"), 1.0, 0.0);
    while (at_get(t, "TOC.MODE") != 0.0)
        at_run(t, 0.01);
    at_run(t, 0.1);
    assert_near(at_get(t, "TOC.PULSES_DONE"), count, 0.0);
    h_inertial(t, hi1);
    *impulse = at_get(t, "CPS.IMPULSE") - i0;
    double c = v3_dot(hi0, hi1) / (v3_norm(hi0) * v3_norm(hi1));
    return acos(fmin(1.0, c));
}

/* Sun-synchronous precession with REA 1 (3 N m about +roll from the torque-force table: 10 N at
 * a 0.3 m lever): the momentum turns by the torque impulse across it over |H|, the torque
 * impulse being the REA's impulse times the lever, reduced by sinc(omega w / 2) because the
 * body turns by omega w (30 deg at 50 rpm for 100 ms) during each pulse (the pulses add up in
 * one inertial direction only because they are synchronised to the sun pulse). Tolerance 1 %:
 * the nutation (< 1 deg) spreads the pulse directions (1e-4), the REA's force through the
 * centre of mass offset of the wheels (~1 cm of 30 cm: the table is about the body origin) and
 * the damper moving the body under H (the momentum itself is only changed by the pulses).
 * Then the same pulses half a spin later (phase + 180 deg) turn it back. */
static void test_sun_synchronous_precession(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t);
    assert_int_equal(at_cmd(&t, "toc", "prec_rea", 1), 0);
    assert_int_equal(at_cmd(&t, "toc", "prec_width", 100), 0);
    assert_int_equal(at_cmd(&t, "toc", "prec_count", 60), 0);
    at_run(&t, 3.0); /* two sun pulses: a period */
    double w = 2.0 * M_PI / at_get(&t, "SSA.SPIN_PERIOD");
    double h0[3], h1[3], h2[3], imp;
    double ang = precess(&t, 90.0, 60, h0, h1, &imp);
    double x = 0.5 * w * 0.1, want = imp * 0.3 * sin(x) / x / v3_norm(h0);
    printf("precession: %.4f deg for %.1f N s of REA impulse, theory %.4f deg\n", ang / M_PI * 180,
           imp, want / M_PI * 180);
    assert_near(imp, 60 * 10.0 * 0.1, 10.0 * 0.01 * 60); /* 100 ms each, to a tick */
    assert_near(ang, want, 0.01 * want);
    double back = precess(&t, 270.0, 60, h1, h2, &imp);
    double c = v3_dot(h0, h2) / (v3_norm(h0) * v3_norm(h2));
    double res = acos(fmin(1.0, c));
    printf("back: %.4f deg, residual %.5f deg\n", back / M_PI * 180, res / M_PI * 180);
    assert_near(back, ang, 0.02 * ang);
    assert_true(res < 0.05 * ang);
    /* Parameters are refused while a manoeuvre runs; a lost sun pulse suspends one. */
    assert_int_equal(at_cmd(&t, "toc", "prec_start", 1), 0);
    assert_int_not_equal(at_cmd(&t, "toc", "prec_count", 5), 0);
    double head = 0.0;
    at_anomaly(&t, "ssa", "head_failure", true, &head);
    at_run(&t, 0.1);
    assert_near(at_get(&t, "TOC.MODE"), 0.0, 0.0);
    assert_true(log_has(&t, "precession suspended"));
    at_free(&t);
}

/* Spin-axis attitude from telemetry alone (docs/leop.md, "Determining the spin axis"): the SSA
 * sun angle beta and the HSA telescope 1 chord (half-width mu from its duration, dihedral angle
 * Delta between Sun and Earth about the spin axis from its middle after the sun pulse), averaged
 * over 60 s (50 spins, which averages out the body axis's 0.6 deg coning about the momentum),
 * with the Sun direction and the position a ground station has from the ephemeris and orbit
 * determination, after the transfer-orbit nutation has damped. The result against the simulated
 * angular momentum direction (the mean spin axis): within 0.02 deg. Budget: the SSA noise
 * averaged (0.05 deg / sqrt(6000) = 0.0006 deg), the coning's second-order bias (0.003 deg), the
 * Sun and the position moving over the window (the middle is used: 0.002 deg). */
static void test_spin_axis_from_telemetry(void **s)
{
    (void)s;
    struct aocs_t t;
    start(&t);
    at_run(&t, 1500.0); /* nutation damped (time constant ~8 min) */
    const double gam = 85.0 * M_PI / 180.0, rh = 6418.0; /* hsa.cone_deg[0], hsa.horizon_km */
    double sum_b = 0.0, sum_mid = 0.0, sum_dur = 0.0;
    static double mus[400], rhos[400];
    int n = 0, nh = 0;
    double r_mid[3] = {0, 0, 0}, u_mid[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int i = 0; i < 6000; i++) {
        at_run(&t, 0.01);
        if (at_get(&t, "SSA.VALID") > 0.5) {
            sum_b += at_get(&t, "SSA.SUN_ANGLE");
            n++;
        }
        if (i % 25 == 0 && at_get(&t, "HSA.EARTH1") > 0.5 && at_get(&t, "SSA.SPIN_PERIOD") > 0.0) {
            double per = at_get(&t, "SSA.SPIN_PERIOD"), tin = at_get(&t, "HSA.T1_IN"),
                   tout = at_get(&t, "HSA.T1_OUT");
            if (tout < tin)
                tout += per;
            sum_mid += 0.5 * (tin + tout) / per;
            sum_dur += (tout - tin) / per;
            double rr3[3];
            get3(&t, "FDM.R_ECI", 1.0, rr3);
            if (nh < 400) {
                mus[nh] = M_PI * (tout - tin) / per;
                rhos[nh] = asin(rh / v3_norm(rr3));
            }
            nh++;
        }
        if (i == 3000) {
            get3(&t, "FDM.R_ECI", 1.0, r_mid);
            get3(&t, "FDM.SUN_ECI", 1.0, u_mid);
            h_inertial(&t, hi);
        }
    }
    assert_true(n > 5000 && nh > 200);
    double beta = sum_b / n * M_PI / 180.0;
    double mu = M_PI * sum_dur / nh, delta = 2.0 * M_PI * sum_mid / nh;
    double nad[3], u[3];
    v3_scale(r_mid, -1.0 / v3_norm(r_mid), nad);
    v3_unit(u_mid, u);
    double rho = asin(rh / v3_norm(r_mid));
    /* cos rho = cos g cos eta + sin g sin eta cos mu: two roots for eta; the one that closes the
     * spherical triangle (spin axis, Sun, nadir) with beta and Delta. */
    double ca = cos(gam), cb = sin(gam) * cos(mu), rr = hypot(ca, cb), al = atan2(cb, ca);
    double cpsi = v3_dot(u, nad), best = 1e9, eta = 0.0;
    int root = 0;
    for (int k = -1; k <= 1; k += 2) {
        double e = al + k * acos(fmin(1.0, cos(rho) / rr));
        double miss = fabs(cos(beta) * cos(e) + sin(beta) * sin(e) * cos(delta) - cpsi);
        if (e > 0.0 && e < M_PI && miss < best)
            best = miss, root = k;
    }
    /* With the root chosen, eta chord by chord and then averaged: the body axis the sensors are
     * fixed to cones about the momentum (0.6 deg, the products of inertia), and the chord width
     * is far from linear in eta near the chord's end, so averaging widths would bias eta. */
    int nm = nh < 400 ? nh : 400;
    for (int i = 0; i < nm; i++) {
        double cbi = sin(gam) * cos(mus[i]), ri = hypot(ca, cbi);
        eta += (atan2(cbi, ca) + root * acos(fmin(1.0, cos(rhos[i]) / ri))) / nm;
    }
    /* s = x u + y n + z (u x n): s.u = cos beta, s.n = cos eta, the sign of z from Delta. */
    double c = cpsi, x = (cos(beta) - c * cos(eta)) / (1 - c * c),
           y = (cos(eta) - c * cos(beta)) / (1 - c * c), un[3], sv[3];
    v3_cross(u, nad, un);
    double in_plane = x * x + y * y + 2 * x * y * c;
    double z = sqrt(fmax(0.0, 1.0 - in_plane)) / v3_norm(un) * (sin(delta) >= 0.0 ? 1.0 : -1.0);
    for (int k = 0; k < 3; k++)
        sv[k] = x * u[k] + y * nad[k] + z * un[k];
    double hu[3];
    v3_unit(hi, hu);
    double err = acos(fmin(1.0, v3_dot(sv, hu))) * 180.0 / M_PI;
    printf("spin axis from TM: beta %.3f deg, eta %.3f deg (triangle miss %.1e), Delta %.2f deg; "
           "RA %.3f Dec %.3f deg, momentum RA %.3f Dec %.3f deg: %.4f deg apart\n",
           beta * 180 / M_PI, eta * 180 / M_PI, best, delta * 180 / M_PI,
           atan2(sv[1], sv[0]) * 180 / M_PI, asin(sv[2]) * 180 / M_PI,
           atan2(hu[1], hu[0]) * 180 / M_PI, asin(hu[2]) * 180 / M_PI, err);
    assert_true(err < 0.02);
    at_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_early_fire_refused),
        cmocka_unit_test(test_burn_delta_v_and_orbit),
        cmocka_unit_test(test_underperformance),
        cmocka_unit_test(test_sun_synchronous_precession),
        cmocka_unit_test(test_spin_axis_from_telemetry),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

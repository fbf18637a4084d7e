/* Spin-phase sensors on a spinning spacecraft (tests/aocs/spin5.yaml, 5 rpm about pitch): the
 * SSA's spin period and sun angle against the FDM's body rate and Sun aspect, and the HSA's
 * closed-form Earth chord times against a tick-by-tick search of the telescope-nadir angle. */
#include "aocs_core.h"

static struct aocs_t T;

static int setup_core(void **s)
{
    (void)s;
    at_build_scenario(&T, ARTSS_AOCS_TEST_DIR "/spin5.yaml");
    /* No three-axis control while spinning: ACE, wheel drive and torquer off. */
    assert_int_equal(at_cmd(&T, "ace", "power", 0), 0);
    assert_int_equal(at_cmd(&T, "mwa", "power1", 0), 0);
    assert_int_equal(at_cmd(&T, "ryt", "power", 0), 0);
    at_run(&T, 60.0);
    return 0;
}

static int free_core(void **s)
{
    (void)s;
    at_free(&T);
    return 0;
}

/* Nutation half-cone of the spin (rad): the transverse over the spin rate, at its largest over
 * one revolution. The spin about pitch is not about a principal axis (products of inertia) and
 * starts from the nadir attitude, so the spin axis cones. */
static double nutation(double *mean_w)
{
    double th = 0.0, sum = 0.0;
    for (int i = 0; i < 1300; i++) {
        at_run(&T, 0.01);
        double wx = at_get(&T, "FDM.W_B_X"), wy = at_get(&T, "FDM.W_B_Y"),
               wz = at_get(&T, "FDM.W_B_Z");
        th = fmax(th, sqrt(wx * wx + wz * wz) / fabs(wy));
        sum += fabs(wy);
    }
    if (mean_w)
        *mean_w = sum / 1300.0;
    return th;
}

/* The pulse-to-pulse period against 360 / mean |w_y| over a revolution: the coning moves the
 * Sun's azimuth rate about the body axis away from w_y by at most ~theta^2 of it (second order
 * in the cone angle), plus 1e-4 s for the interpolation inside a 10 ms tick. */
static void check_period(void)
{
    double w;
    double th = nutation(&w);
    double p = at_get(&T, "SSA.SPIN_PERIOD"), want = 360.0 / w;
    printf("SSA period %.5f s, 360/mean rate %.5f s, nutation %.3f deg\n", p, want,
           th * 180.0 / M_PI);
    assert_near(p, want, want * th * th + 1e-4);
}

static void test_ssa_period_and_angle(void **s)
{
    (void)s;
    double wy = at_get(&T, "FDM.W_B_Y");
    double period = 360.0 / fabs(wy);
    printf("spin period %.5f s (body rate), SSA %.5f s; sun angle %.3f vs aspect %.3f deg\n",
           period, at_get(&T, "SSA.SPIN_PERIOD"), at_get(&T, "SSA.SUN_ANGLE"),
           at_get(&T, "FDM.SUN_ASPECT_Y"));
    check_period();
    assert_true(at_get(&T, "SSA.VALID") == 1.0);
    /* 4 sigma of the 0.05 deg noise */
    assert_near(at_get(&T, "SSA.SUN_ANGLE"), at_get(&T, "FDM.SUN_ASPECT_Y"), 0.2);
    /* head failure: no output; the other head takes over */
    double h[1] = {0};
    at_anomaly(&T, "ssa", "head_failure", true, h);
    at_run(&T, 1.0);
    assert_true(at_get(&T, "SSA.VALID") == 0.0);
    assert_int_equal(at_cmd(&T, "ssa", "select", 1), 0);
    at_run(&T, 30.0);
    assert_true(at_get(&T, "SSA.VALID") == 1.0);
    check_period();
    at_anomaly(&T, "ssa", "head_failure", false, NULL);
    assert_int_equal(at_cmd(&T, "ssa", "select", 0), 0);
    at_run(&T, 30.0);
}

/* Angle between telescope k (cone 85/95 deg from +y, azimuth 0/45 deg from +x toward y x x = -z)
 * and the Earth's centre, and the Earth's angular radius to the 6418 km horizon. */
static double tel_nadir(int k, double *rho)
{
    double cone = (k ? 95.0 : 85.0) * M_PI / 180.0, az = (k ? 45.0 : 0.0) * M_PI / 180.0;
    /* e1 = x, e2 = s x e1 = y x x = -z */
    double b[3] = {sin(cone) * cos(az), cos(cone), -sin(cone) * sin(az)};
    double n[3] = {at_get(&T, "FDM.NADIR_B_X"), at_get(&T, "FDM.NADIR_B_Y"),
                   at_get(&T, "FDM.NADIR_B_Z")};
    double r = sqrt(at_get(&T, "FDM.R_ECI_X") * at_get(&T, "FDM.R_ECI_X") +
                    at_get(&T, "FDM.R_ECI_Y") * at_get(&T, "FDM.R_ECI_Y") +
                    at_get(&T, "FDM.R_ECI_Z") * at_get(&T, "FDM.R_ECI_Z"));
    *rho = asin(6418.0 / r);
    return acos(b[0] * n[0] + b[1] * n[1] + b[2] * n[2]);
}

static void test_hsa_chords_against_search(void **s)
{
    (void)s;
    double th = nutation(NULL), rate = fabs(at_get(&T, "FDM.W_B_Y")) * M_PI / 180.0;
    printf("nutation %.3f deg: chord edge tolerance %.4f s\n", th * 180 / M_PI, 0.01 + th / rate);
    /* Wait for a fresh sun pulse, then take the HSA's predictions for this revolution. */
    double p0 = at_get(&T, "SSA.PULSE_TIME");
    assert_true(at_get(&T, "SSA.HEAD") == 0.0); /* the HSA counts from head A's pulse */
    while (at_get(&T, "SSA.PULSE_TIME") == p0)
        at_run(&T, 0.01);
    at_run(&T, 0.25); /* the HSA runs every 250 ms */
    double tp = at_get(&T, "SSA.PULSE_TIME");
    for (int k = 0; k < 2; k++) {
        char in[16], out[16];
        snprintf(in, sizeof(in), "HSA.T%d_IN", k + 1);
        snprintf(out, sizeof(out), "HSA.T%d_OUT", k + 1);
        assert_true(at_get(&T, k ? "HSA.EARTH2" : "HSA.EARTH1") == 1.0);
        printf("telescope %d: predicted in %.3f out %.3f s after the pulse\n", k + 1,
               at_get(&T, in), at_get(&T, out));
    }
    double pin[2] = {at_get(&T, "HSA.T1_IN"), at_get(&T, "HSA.T2_IN")};
    double pout[2] = {at_get(&T, "HSA.T1_OUT"), at_get(&T, "HSA.T2_OUT")};
    double fin[2] = {-1, -1}, fout[2] = {-1, -1};
    int prev[2];
    double rho;
    for (int k = 0; k < 2; k++)
        prev[k] = tel_nadir(k, &rho) < rho;
    double period = at_get(&T, "SSA.SPIN_PERIOD");
    double t_now = NS_TO_S(T.c->t_ns);
    while (NS_TO_S(T.c->t_ns) < tp + period + 0.5) {
        at_run(&T, 0.01);
        double t = NS_TO_S(T.c->t_ns) - tp;
        for (int k = 0; k < 2; k++) {
            int seen = tel_nadir(k, &rho) < rho;
            double tm = t > period ? t - period : t;
            if (seen && !prev[k] && fin[k] < 0)
                fin[k] = tm;
            if (!seen && prev[k] && fout[k] < 0)
                fout[k] = tm;
            prev[k] = seen;
        }
    }
    (void)t_now;
    for (int k = 0; k < 2; k++) {
        printf("telescope %d: search in %.3f out %.3f s\n", k + 1, fin[k], fout[k]);
        /* The search finds the first 10 ms tick inside (0..0.01 s late). The HSA takes the
         * geometry of one instant; the nutation cone (theta) tilts the scan and moves a chord
         * edge by up to ~theta / rate (edge sensitivity to elevation < 1 for these chords). */
        double tol = 0.01 + th / rate;
        assert_true(fin[k] >= 0 && fout[k] >= 0);
        assert_near(fin[k], pin[k], tol);
        assert_near(fout[k], pout[k], tol);
    }
}

static void test_akm_spent_on_station(void **s)
{
    (void)s;
    assert_true(at_get(&T, "AKM.STATE") == 3.0);
    assert_int_not_equal(at_cmd(&T, "akm", "arm", 1), 0);
    assert_true(at_get(&T, "AKM.FORCE_B_Y") == 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ssa_period_and_angle),
        cmocka_unit_test(test_hsa_chords_against_search),
        cmocka_unit_test(test_akm_spent_on_station),
    };
    return cmocka_run_group_tests(tests, setup_core, free_core);
}

/* North/south stationkeeping on a core from the real spacecraft files: RMA warm-up and the
 * paper's bias calibration, then an EHT pair burn in stationkeeping N/S mode with REA attitude
 * control from the RMA estimates. Checks the attitude held during the burn and the inclination
 * (orbit normal) change against the delta-v the thrusters delivered. */
#include "aocs_core.h"

static void hvec(struct aocs_t *t, double h[3])
{
    double r[3] = {at_get(t, "FDM.R_ECI_X"), at_get(t, "FDM.R_ECI_Y"), at_get(t, "FDM.R_ECI_Z")};
    double v[3] = {at_get(t, "FDM.V_ECI_X"), at_get(t, "FDM.V_ECI_Y"), at_get(t, "FDM.V_ECI_Z")};
    h[0] = r[1] * v[2] - r[2] * v[1];
    h[1] = r[2] * v[0] - r[0] * v[2];
    h[2] = r[0] * v[1] - r[1] * v[0];
}

static double angle(const double a[3], const double b[3])
{
    double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    return atan2(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]),
                 a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

static void test_ns_manoeuvre(void **s)
{
    (void)s;
    struct aocs_t t;
    at_build(&t);
    at_run(&t, 600.0);
    /* Not before calibration: the ACE refuses stationkeeping. */
    assert_int_not_equal(at_cmd(&t, "ace", "mode", 1), 0);
    assert_int_equal(at_cmd(&t, "rma", "roll_power", 1), 0);
    assert_int_equal(at_cmd(&t, "rma", "yaw_power", 1), 0);
    at_run(&t, 3600.0); /* the paper: on at least 60 minutes before the manoeuvre */
    assert_int_equal(at_cmd(&t, "ace", "cal_start", 0), 0);
    at_run(&t, 100.0); /* 90.25 s + 8 s */
    assert_true(at_get(&t, "ACE.CAL_STATE") == 2.0);
    /* Bias: drift 0.8 / -0.6 deg/h + the warm-up transient 3 exp(-3650/900) = 0.05 deg/h. The
     * estimate also takes the body's own rate as bias (the paper says so): the nutation cancels
     * between the two windows half a period apart, the orbit-rate terms (w0 x yaw ~ 0.05 deg x
     * 15 deg/h = 0.01 deg/h) do not; ARW and quantisation add ~0.05 deg/h (1 sigma). */
    printf("bias estimate roll %.3f yaw %.3f deg/h\n", at_get(&t, "ACE.ROLL_BIAS"),
           at_get(&t, "ACE.YAW_BIAS"));
    assert_near(at_get(&t, "ACE.ROLL_BIAS"), 0.85, 0.2);
    assert_near(at_get(&t, "ACE.YAW_BIAS"), -0.55, 0.2);
    assert_near(at_get(&t, "ACE.ROLL_EST"), at_get(&t, "FDM.ROLL"), 0.01); /* 8 s ESA mean */
    assert_true(at_get(&t, "ACE.YAW_EST") == 0.0 || fabs(at_get(&t, "ACE.YAW_EST")) < 0.01);

    assert_int_equal(at_cmd(&t, "ace", "mode", 1), 0);
    assert_int_equal(at_cmd(&t, "cps", "eca_enable", 1), 0);
    assert_int_equal(at_cmd(&t, "ace", "eht_pair", 1), 0);
    at_run(&t, 60.0);
    double h0[3], h1[3];
    hvec(&t, h0);
    double mass = at_get(&t, "FDM.MASS");
    const double burn = 1500.0;
    assert_int_equal(at_cmd(&t, "ace", "ns_burn", burn), 0);
    struct at_range r, p, y;
    ar_reset(&r);
    ar_reset(&p);
    ar_reset(&y);
    double dv_n = 0.0; /* integral of the body-y force over mass: the orbit-normal delta-v */
    pool_id fy = pool_find(&t.c->pool, "CPS.FORCE_B_Y");
    for (int k = 0; k < (int)(burn * 100) + 200; k++) {
        sim_core_tick(t.c, t.log);
        dv_n += pool_get(&t.c->pool, fy) / mass * 0.01;
        if (k % 25 == 0) {
            ar_add(&r, at_get(&t, "FDM.ROLL"));
            ar_add(&p, at_get(&t, "FDM.PITCH"));
            ar_add(&y, at_get(&t, "FDM.YAW"));
        }
    }
    assert_true(at_get(&t, "CPS.EHT_MASK") == 0.0);
    hvec(&t, h1);
    double di = angle(h0, h1);
    double v = sqrt(at_get(&t, "FDM.V_ECI_X") * at_get(&t, "FDM.V_ECI_X") +
                    at_get(&t, "FDM.V_ECI_Y") * at_get(&t, "FDM.V_ECI_Y") +
                    at_get(&t, "FDM.V_ECI_Z") * at_get(&t, "FDM.V_ECI_Z")) *
               1e3;
    /* A normal burn spread over the arc theta = w0 T turns the orbit normal by
     * dv/v sin(theta/2)/(theta/2). */
    double th = 7.2921159e-5 * burn;
    double want = fabs(dv_n) / v * sin(th / 2) / (th / 2);
    printf("burn: roll %.4f..%.4f pitch %.4f..%.4f yaw %.4f..%.4f deg; dv %.4f m/s, "
           "orbit normal turned %.6f deg, expected %.6f deg\n",
           r.lo, r.hi, p.lo, p.hi, y.lo, y.hi, dv_n, di * 180.0 / M_PI, want * 180.0 / M_PI);
    /* 1 %: the natural luni-solar turn of the normal in 1500 s (0.9 deg/yr: 4e-5 deg, 0.3 % of
     * the 0.015 deg burn) and the orbit's own eccentricity (1e-4) in v. */
    assert_near(di, want, 0.01 * want);
    /* Held attitude during the burn (design: REA limit cycle of ~0.03 deg in roll/yaw from the
     * 0.03 N m s minimum impulse bit on a 50 N m s wheel; pitch still on the wheel). */
    assert_true(ar_abs(&r) < 0.1);
    assert_true(ar_abs(&y) < 0.3);
    assert_true(ar_abs(&p) < 0.05);
    at_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_ns_manoeuvre)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}

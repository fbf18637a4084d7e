/* The dual-spin turn on the whole simulator core (tests/aocs/dst_geo.yaml: after burn-out and the
 * despin, 0.5 rpm about pitch with the angular momentum along the orbit normal, arrays stowed).
 * MWA1's momentum (positive speed) is along -pitch, against the body's spin: as the spin-up mode
 * ramps the wheel, the spin about pitch stops being the state of least energy once the wheel
 * holds more than H (I_pitch / I_transverse - 1), the nutation damper turns the body over, and it
 * ends with the wheel along the momentum. Checks: the total angular momentum conserved
 * (inertially), the turn only after the wheel passed that threshold, and the wheel axis along the
 * momentum, so within a stated angle of the orbit normal, at the end. */
#include "aocs_core.h"

#include "models/fdm/fdm_vec.h"

static void test_dual_spin_turn(void **s)
{
    (void)s;
    struct aocs_t t;
    at_build_scenario(&t, ARTSS_AOCS_TEST_DIR "/dst_geo.yaml");
    assert_int_equal(at_cmd(&t, "ace", "power", 0), 0);
    assert_int_equal(at_cmd(&t, "ryt", "power", 0), 0);
    at_run(&t, 600.0);
    double h0[3], h1[3];
    at_h_inertial(&t, h0);
    double hn0 = at_get(&t, "FDM.H_NORMAL"), wn0 = at_get(&t, "FDM.WHEEL_NORMAL");
    assert_int_equal(at_cmd(&t, "mwa", "spinup1", 5000.0), 0);
    at_run(&t, 0.3);
    assert_near(at_get(&t, "MWA.MWA1_SOURCE"), 2.0, 0.0);
    /* The threshold from the data: pitch and roll inertia of the burnout set with the hydrazine
     * (670 kg at 0.25 and 0.16 kg m^2/kg) and the two wheels at their offsets; MWA1's spin
     * inertia 0.0955 kg m^2; the spin-up ramp 5 rpm/s. */
    double iy = 770.0 + 0.25 * 670.0 + 2.0 * (7.5 * (0.09 + 0.01) + 0.052);
    double ix = 575.0 + 0.16 * 670.0 + 2.0 * (7.5 * (0.0625 + 0.01) + 0.052);
    double h_wheel = v3_norm(h0) * (iy / ix - 1.0);
    double t_thr = h_wheel / 0.0955 / AOCS_RPM_T / 5.0;
    double flip_t = -1.0, max_dh = 0.0;
    for (int i = 0; i < 4000; i++) {
        at_run(&t, 1.0);
        at_h_inertial(&t, h1);
        double d[3];
        v3_sub(h1, h0, d);
        max_dh = fmax(max_dh, v3_norm(d));
        if (flip_t < 0.0 && at_get(&t, "FDM.WHEEL_NORMAL") < 90.0)
            flip_t = i;
        if (i % 400 == 0)
            printf("%5d s: wheel %7.1f rpm, wheel from normal %7.3f deg, H from normal %.3f\n", i,
                   at_get(&t, "FDM.MWA1_SPEED"), at_get(&t, "FDM.WHEEL_NORMAL"),
                   at_get(&t, "FDM.H_NORMAL"));
    }
    /* MWA1's axis: body -pitch (spin_axis [0, -1, 0], pivot at zero), in inertial axes. */
    double q[4] = {at_get(&t, "FDM.Q0"), at_get(&t, "FDM.Q1"), at_get(&t, "FDM.Q2"),
                   at_get(&t, "FDM.Q3")},
           dcm[3][3], wb[3] = {0.0, -1.0, 0.0}, wi[3];
    q_to_dcm(q, dcm);
    m3t_mul_v(dcm, wb, wi);
    double wheel_h = acos(fmin(1.0, v3_dot(wi, h1) / v3_norm(h1))) * 180.0 / M_PI;
    printf("H %.3f N m s, %.3f deg from the orbit normal, wheel %.3f deg from it at the start; "
           "threshold %.1f N m s (%.0f s into the ramp); turned over at %.0f s; wheel %.3f deg "
           "from the normal, %.4f deg from H at the end; |dH| up to %.4f N m s\n",
           v3_norm(h0), hn0, wn0, h_wheel, t_thr, flip_t, at_get(&t, "FDM.WHEEL_NORMAL"), wheel_h,
           max_dh);
    assert_true(wn0 > 179.0);
    /* The body turns over only once the spin about pitch is no longer of least energy. */
    assert_true(flip_t > t_thr);
    /* Angular momentum conserved, to 1e-3 of it: what changes it is the environment, SRP about
     * the 3-6 cm centre-of-pressure offset (~1e-5 N m) and the gravity gradient on the turning
     * body (~3e-6 N m), over 4000 s: up to 0.05 N m s of the 49. */
    assert_true(max_dh < 1e-3 * v3_norm(h0));
    /* The wheel ends along the momentum within 0.05 deg (the principal axis is 0.6 deg off pitch,
     * but the wheel holds 97 % of the momentum, and the damper leaves the body coning by less
     * than the remaining 3 % of that), so within 0.05 deg of H's own angle from the orbit normal
     * (the momentum does not move: 0.25 deg here, which the reorientation before sets). */
    assert_true(wheel_h < 0.05);
    assert_true(at_get(&t, "FDM.WHEEL_NORMAL") < hn0 + 0.05);
    at_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_dual_spin_turn),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

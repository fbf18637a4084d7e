/* FARM-1 (CCSDS 232.1-B) through the events of its state table, and the CLCW bit layout
 * (232.0-B 4.2.1). Window W = 10: positive and negative windows of 5. */
#include "testutil.h"

#include <string.h>

#include "link/lk_farm.h"

static struct lk_tcf_hdr ad(uint8_t ns)
{
    struct lk_tcf_hdr h = {.seq = ns};
    return h;
}

static enum lk_farm_result bc(struct lk_farm *f, const uint8_t *d, size_t n)
{
    struct lk_tcf_hdr h = {.bypass = true, .ctrl = true};
    return lk_farm_frame(f, &h, d, n, true);
}

static void test_in_sequence_ahead_behind(void **st)
{
    (void)st;
    struct lk_farm f;
    lk_farm_init(&f, 10);
    struct lk_tcf_hdr h = ad(0);
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_ACCEPT_AD); /* E1 */
    assert_int_equal(f.vr, 1);
    h = ad(2); /* frame 1 was lost: E3, retransmit flag */
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_AHEAD);
    assert_true(f.retransmit);
    assert_int_equal(f.vr, 1);
    h = ad(1);
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_ACCEPT_AD);
    assert_false(f.retransmit);
    h = ad(1); /* the ground resent what we had: E4, no flag */
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_BEHIND);
    assert_false(f.retransmit);
    assert_int_equal(f.state, LK_FARM_OPEN);
    /* Edges of the windows: V(R) = 2; N(S) = 2 + 4 is the last ahead, 2 - 5 the last behind */
    h = ad(6);
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_AHEAD);
    h = ad((uint8_t)(2 - 5));
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_BEHIND);
    assert_int_equal(f.ad_accepted, 2);
    assert_int_equal(f.discarded, 4);
}

static void test_lockout_and_unlock(void **st)
{
    (void)st;
    struct lk_farm f;
    lk_farm_init(&f, 10);
    struct lk_tcf_hdr h = ad(7); /* V(R) = 0: 7 is past the positive window (1..4): E5 */
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_LOCKED_OUT);
    assert_int_equal(f.state, LK_FARM_LOCKOUT);
    assert_true(f.lockout);
    h = ad(0); /* locked out: even the expected frame is discarded */
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_IN_LOCKOUT);
    const uint8_t setvr[3] = {0x82, 0x00, 50};
    assert_int_equal(bc(&f, setvr, 3), LK_FARM_SET_VR); /* no effect in lockout */
    assert_int_equal(f.vr, 0);
    assert_true(f.lockout);
    const uint8_t unlock = 0;
    assert_int_equal(bc(&f, &unlock, 1), LK_FARM_UNLOCK); /* E7 */
    assert_false(f.lockout);
    assert_int_equal(f.state, LK_FARM_OPEN);
    assert_int_equal(f.farm_b, 2);                      /* both control commands counted */
    assert_int_equal(bc(&f, setvr, 3), LK_FARM_SET_VR); /* E8 in Open */
    assert_int_equal(f.vr, 50);
    const uint8_t junk[2] = {0x82, 0x00};
    assert_int_equal(bc(&f, junk, 2), LK_FARM_BC_INVALID); /* E9 */
    assert_int_equal(f.farm_b, 3);
    h = ad(50);
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_ACCEPT_AD);
}

static void test_wait_for_buffer(void **st)
{
    (void)st;
    struct lk_farm f;
    lk_farm_init(&f, 10);
    struct lk_tcf_hdr h = ad(0);
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, false), LK_FARM_NO_BUFFER); /* E2 */
    assert_int_equal(f.state, LK_FARM_WAIT);
    assert_true(f.wait);
    assert_true(f.retransmit);
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, false), LK_FARM_IN_LOCKOUT);
    lk_farm_buffer_free(&f); /* the queue drained */
    assert_false(f.wait);
    assert_int_equal(lk_farm_frame(&f, &h, NULL, 0, true), LK_FARM_ACCEPT_AD);
    assert_false(f.retransmit);
    /* Bypass frames pass whatever V(R) is */
    struct lk_tcf_hdr bd = {.bypass = true, .seq = 99};
    assert_int_equal(lk_farm_frame(&f, &bd, NULL, 0, true), LK_FARM_ACCEPT_BD);
    assert_int_equal(f.vr, 1);
}

static void test_clcw_bits(void **st)
{
    (void)st;
    struct lk_farm f;
    lk_farm_init(&f, 10);
    f.vr = 0xA5;
    f.lockout = f.retransmit = true;
    f.farm_b = 2;
    uint32_t w = lk_farm_clcw(&f, 0x15);
    /* 0 00 000 01 010101 00 | 0 0 1 0 1 10 0 | 10100101 */
    assert_int_equal(w, 0x01542CA5u);
    struct lk_clcw c;
    lk_clcw_decode(w, &c);
    assert_int_equal(c.type, 0);
    assert_int_equal(c.cop, 1);
    assert_int_equal(c.vcid, 0x15);
    assert_true(c.lockout);
    assert_false(c.wait);
    assert_true(c.retransmit);
    assert_int_equal(c.farm_b, 2);
    assert_int_equal(c.report, 0xA5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_in_sequence_ahead_behind),
        cmocka_unit_test(test_lockout_and_unlock),
        cmocka_unit_test(test_wait_for_buffer),
        cmocka_unit_test(test_clcw_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

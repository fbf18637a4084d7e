/* Unit tests of the data pool: names, definition, binding errors, telemetry modification. */
#include "testutil.h"

#include <string.h>

#include "kernel/pool.h"

static struct pool *new_pool(void)
{
    struct pool *p = malloc(sizeof(*p));
    assert_non_null(p);
    pool_clear(p);
    return p;
}

static void test_names(void **st)
{
    (void)st;
    assert_true(pool_name_ok("AOCS.ESA.ROLL"));
    assert_true(pool_name_ok("FDM.R_ECI_X"));
    assert_true(pool_name_ok("X"));
    assert_false(pool_name_ok(""));
    assert_false(pool_name_ok("aocs.esa"));
    assert_false(pool_name_ok("AOCS..ROLL"));
    assert_false(pool_name_ok(".AOCS"));
    assert_false(pool_name_ok("AOCS."));
    assert_false(pool_name_ok("AOCS ESA"));
    char longname[POOL_NAME_MAX + 4];
    memset(longname, 'A', sizeof(longname) - 1);
    longname[sizeof(longname) - 1] = '\0';
    assert_false(pool_name_ok(longname));
}

static void test_define_find(void **st)
{
    (void)st;
    struct pool *p = new_pool();
    char err[200];
    pool_id a = pool_define(p, "FDM.ROLL", "deg", "fdm", err, sizeof(err));
    pool_id b = pool_define(p, "FDM.PITCH", "deg", "fdm", err, sizeof(err));
    assert_int_equal(a, 0);
    assert_int_equal(b, 1);
    assert_int_equal(pool_find(p, "FDM.PITCH"), b);
    assert_int_equal(pool_find(p, "FDM.YAW"), -1);
    assert_false(p->e[a].valid);
    assert_int_equal(pool_define(p, "FDM.ROLL", "deg", "esa", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "defined twice"));
    assert_non_null(strstr(err, "esa"));
    assert_int_equal(pool_define(p, "bad name", "", "x", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "bad name"));
    assert_int_equal(pool_define(p, "FDM.U", "a-unit-that-is-too-long", "x", err, sizeof(err)), -1);
    free(p);
}

static void test_full(void **st)
{
    (void)st;
    struct pool *p = new_pool();
    char err[200], name[32];
    for (int i = 0; i < POOL_CAPACITY; i++) {
        snprintf(name, sizeof(name), "E.N%d", i);
        assert_int_equal(pool_define(p, name, "", "t", err, sizeof(err)), i);
    }
    assert_int_equal(pool_define(p, "E.ONE_MORE", "", "t", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "full"));
    free(p);
}

static void test_force_release(void **st)
{
    (void)st;
    struct pool *p = new_pool();
    char err[200];
    pool_id a = pool_define(p, "EPS.BUS_V", "V", "eps", err, sizeof(err));
    pool_put(p, a, 50.0, 1000);
    assert_true(p->e[a].valid);
    assert_int_equal(p->e[a].t_ns, 1000);
    pool_force(p, a, 42.0);
    /* Models keep seeing the truth; reports show the forced value. */
    assert_near(pool_get(p, a), 50.0, 0.0);
    assert_near(pool_reported(p, a), 42.0, 0.0);
    assert_int_equal(pool_forced_count(p), 1);
    pool_put(p, a, 51.0, 2000);
    assert_near(pool_reported(p, a), 42.0, 0.0);
    pool_release(p, a);
    assert_near(pool_reported(p, a), 51.0, 0.0);
    assert_int_equal(pool_forced_count(p), 0);
    free(p);
}

static void count_cb(const struct pool_entry *e, void *ctx)
{
    (void)e;
    (*(int *)ctx)++;
}

static void test_match(void **st)
{
    (void)st;
    struct pool *p = new_pool();
    char err[200];
    pool_define(p, "AOCS.ESA.ROLL", "deg", "esa", err, sizeof(err));
    pool_define(p, "AOCS.ESA.PITCH", "deg", "esa", err, sizeof(err));
    pool_define(p, "FDM.ROLL", "deg", "fdm", err, sizeof(err));
    int n = 0;
    assert_int_equal(pool_match(p, "AOCS.*", count_cb, &n), 2);
    assert_int_equal(n, 2);
    n = 0;
    assert_int_equal(pool_match(p, "*ROLL", count_cb, &n), 2);
    assert_int_equal(pool_match(p, NULL, count_cb, &n), 3);
    assert_int_equal(pool_match(p, "NOPE*", count_cb, &n), 0);
    free(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names), cmocka_unit_test(test_define_find),
        cmocka_unit_test(test_full),  cmocka_unit_test(test_force_release),
        cmocka_unit_test(test_match),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

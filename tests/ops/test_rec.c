/* Unit tests of the recorder's `change` rule on the probe test models, at the values the system
 * test's run never produces: a change of validity, -0 against 0, infinities and NaNs, with and
 * without a deadband. The expected samples are worked out by hand from docs/operations.md
 * ("Recording profiles": recorded when |value - last recorded| > deadband, fabs(NaN) <= d being
 * false, or when the validity changed), tick by tick, and read back through the documented view
 * `sample`. */
#include "testutil.h"

#include <sqlite3.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "kernel/sim.h"
#include "ops/rec.h"
#include "ops/rec_profile.h"
#include "probe_model.h"

/* One expected sample: tick and value; NULL in the database (invalid, or NaN) is `null`. */
struct want {
    int tick;
    bool null;
    double v;
};

static void expect_samples(sqlite3 *db, const char *name, const struct want *w, int n)
{
    sqlite3_stmt *q;
    assert_int_equal(sqlite3_prepare_v2(db,
                                        "SELECT t_ns, eng FROM sample WHERE name = ?"
                                        " ORDER BY t_ns",
                                        -1, &q, NULL),
                     SQLITE_OK);
    sqlite3_bind_text(q, 1, name, -1, SQLITE_STATIC);
    int k = 0;
    while (sqlite3_step(q) == SQLITE_ROW) {
        if (k >= n)
            fail_msg("%s: more than the %d samples expected (t_ns %lld)", name, n,
                     (long long)sqlite3_column_int64(q, 0));
        if (sqlite3_column_int64(q, 0) != (sqlite3_int64)w[k].tick * MODEL_TICK_NS)
            fail_msg("%s: sample %d at %lld ns, expected tick %d", name, k,
                     (long long)sqlite3_column_int64(q, 0), w[k].tick);
        bool null = sqlite3_column_type(q, 1) == SQLITE_NULL;
        if (null != w[k].null)
            fail_msg("%s: sample %d (tick %d) %s NULL", name, k, w[k].tick, null ? "is" : "is not");
        if (!null) {
            double v = sqlite3_column_double(q, 1);
            /* Exact: the value is stored as the model wrote it (an infinity too); the sign of
             * a zero is not compared, SQLite may keep an integral 0 as an integer. */
            if (!(v == w[k].v))
                fail_msg("%s: sample %d (tick %d) is %.17g, expected %.17g", name, k, w[k].tick, v,
                         w[k].v);
        }
        k++;
    }
    sqlite3_finalize(q);
    assert_int_equal(k, n);
}

/* A recording of S with the profile RULES into r.db of a new scratch directory DIR; the profile
 * into *pp (freed after rec_stop). */
static struct rec *start_recording(struct sim *s, char *dir, char *path, size_t pathlen,
                                   const struct rec_rule *rules, int n, struct rec_profile **pp)
{
    char err[600];
    assert_non_null(mkdtemp(dir));
    snprintf(path, pathlen, "%s/r.db", dir);
    struct rec_profile *p = calloc(1, sizeof(*p));
    assert_non_null(p);
    snprintf(p->name, sizeof(p->name), "test");
    p->nrules = n;
    memcpy(p->rule, rules, sizeof(*rules) * (size_t)n);
    struct rec *r = rec_start(s, path, p, err, sizeof(err));
    if (r == NULL)
        fail_msg("rec_start: %s", err);
    *pp = p;
    return r;
}

static void test_change_rule_special_values(void **st)
{
    (void)st;
    struct sim *s = probe_sim(true);
    assert_non_null(s);
    char dir[] = "/tmp/artss-test-rec-XXXXXX", path[64];
    const struct rec_rule rules[] = {
        {.match = "PROBE.BIAS", .kind = REC_CHANGE},
        {.match = "PROBE2.BIAS", .kind = REC_CHANGE, .deadband = 0.5},
        {.match = "*", .kind = REC_OFF},
    };
    struct rec_profile *p;
    struct rec *r = start_recording(s, dir, path, sizeof(path), rules, 3, &p);
    /* The BIAS outputs are the models' bias state, written at every step: PROBE's every tick,
     * PROBE2's every fifth. Tick k writes value[k - 1]. */
    const double pinf = INFINITY, qnan = NAN;
    static const int n1 = 14, n2 = 9;
    const double v1[14] = {0, 0, 0, 1, 1, 0, -0.0, pinf, pinf, qnan, qnan, 2, 2, -pinf};
    const double v2[9] = {0, 0.4, 0.6, 1.0, pinf, pinf, 1.0, qnan, 0.2};
    struct probe_state *s1 = s->core->models[0].state, *s2 = s->core->models[1].state;
    for (int k = 1; k <= 45; k++) {
        s1->bias = k <= n1 ? v1[k - 1] : 5.0;
        s2->bias = v2[(k - 1) / 5 < n2 ? (k - 1) / 5 : n2 - 1];
        sim_core_tick(s->core, &s->log);
        rec_tick(r, s->core);
    }
    rec_stop(r);
    free(p);
    sqlite3 *db;
    assert_int_equal(sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL), SQLITE_OK);
    /* PROBE.BIAS, deadband 0: invalid at the start (not yet written); valid at tick 1; -0 is no
     * change from 0; an infinity is recorded at every check (inf - inf is NaN), as is a NaN. */
    const struct want w1[] = {{0, true, 0},     {1, false, 0},      {4, false, 1}, {6, false, 0},
                              {8, false, pinf}, {9, false, pinf},   {10, true, 0}, {11, true, 0},
                              {12, false, 2},   {14, false, -pinf}, {15, false, 5}};
    expect_samples(db, "PROBE.BIAS", w1, (int)(sizeof(w1) / sizeof(w1[0])));
    /* PROBE2.BIAS, deadband 0.5, checked when PROBE2 runs (ticks 5, 10, ...; tick 5k writes
     * v2[k - 1]): 0.4 is within 0.5 of 0, 0.6 is not; 1.0 is within 0.5 of 0.6. */
    const struct want w2[] = {{0, true, 0},      {5, false, 0},     {15, false, 0.6},
                              {25, false, pinf}, {30, false, pinf}, {35, false, 1.0},
                              {40, true, 0},     {45, false, 0.2}};
    expect_samples(db, "PROBE2.BIAS", w2, (int)(sizeof(w2) / sizeof(w2[0])));
    sqlite3_close(db);
    unlink(path);
    rmdir(dir);
    probe_sim_free(s);
}

/* An entry that turns invalid without a change of value, on a tick where it is checked: the
 * recorder's quick test of deadband-0 entries compares values only and relies on the pool's
 * invalid_gen for this (ops/rec.c, exact_run); the invalid sample must be recorded all the same,
 * and the valid one after it. */
static void test_change_rule_invalidation(void **st)
{
    (void)st;
    struct sim *s = probe_sim(true);
    assert_non_null(s);
    char dir[] = "/tmp/artss-test-rec-XXXXXX", path[64];
    const struct rec_rule rules[] = {
        {.match = "PROBE2.BIAS", .kind = REC_CHANGE},
        {.match = "*", .kind = REC_OFF},
    };
    struct rec_profile *p;
    struct rec *r = start_recording(s, dir, path, sizeof(path), rules, 2, &p);
    pool_id id = pool_find(&s->core->pool, "PROBE2.BIAS");
    assert_true(id >= 0);
    struct probe_state *s2 = s->core->models[1].state;
    s2->bias = 1.0;
    /* PROBE2 writes (and is checked) at ticks 5, 10, ...; at tick 10 the entry is invalidated
     * after the write, before the check; tick 15 writes it valid again, with the same value. */
    for (int k = 1; k <= 20; k++) {
        sim_core_tick(s->core, &s->log);
        if (k == 10)
            pool_invalidate(&s->core->pool, id, s->core->t_ns);
        rec_tick(r, s->core);
    }
    rec_stop(r);
    free(p);
    sqlite3 *db;
    assert_int_equal(sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL), SQLITE_OK);
    const struct want w[] = {{0, true, 0}, {5, false, 1.0}, {10, true, 0}, {15, false, 1.0}};
    expect_samples(db, "PROBE2.BIAS", w, (int)(sizeof(w) / sizeof(w[0])));
    sqlite3_close(db);
    unlink(path);
    rmdir(dir);
    probe_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_change_rule_special_values),
        cmocka_unit_test(test_change_rule_invalidation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

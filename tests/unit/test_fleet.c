/* The fleet kernel: every spacecraft of a fleet stepped by the worker pool runs bit for bit as the
 * same spacecraft simulated alone; an anomaly injected into one leaves the others exactly as they
 * run alone; a fleet snapshot restores every spacecraft bit for bit (a damaged one changes
 * nothing); the control language's spacecraft prefixes parse as documented. */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ctl/cl.h"
#include "ctl/ctl_exec.h"
#include "kernel/sim.h"
#include "ops/ops.h"
#include "util/fconf.h"

#define TICKS 450 /* 4.5 s: every rate runs (10 ms, 250 ms, 2 s EPS and TM frames) */

static const char *data_dir(void)
{
    return getenv("ARTSS_DATA_DIR");
}

/* Identical state arenas and pool values. SIM.SPEED and SIM.LOAD are the host's measurements of
 * the run (written by the fleet tick only), not the spacecraft's state. */
static bool same_run(const struct sim_core *a, const struct sim_core *b)
{
    if (a->state_bytes != b->state_bytes || a->pool.count != b->pool.count || a->tick != b->tick)
        return false;
    if (memcmp(a->state_arena, b->state_arena, a->state_bytes) != 0)
        return false;
    for (pool_id i = 0; i < a->pool.count; i++) {
        const struct pool_entry *x = &a->pool.e[i], *y = &b->pool.e[i];
        if (strcmp(x->name, "SIM.SPEED") == 0 || strcmp(x->name, "SIM.LOAD") == 0)
            continue;
        if (memcmp(&x->eng, &y->eng, sizeof(x->eng)) != 0 || x->valid != y->valid ||
            x->t_ns != y->t_ns)
            return false;
    }
    return true;
}

static struct sim *fleet_sim(int workers)
{
    struct sim *s = calloc(1, sizeof(*s));
    char err[1024];
    assert_non_null(s);
    int rc = sim_init(s, data_dir(), "fleet", NULL, err, sizeof(err));
    if (rc != 0)
        fail_msg("%s", err);
    s->nworkers_asked = workers;
    assert_int_equal(sim_workers_setup(s, err, sizeof(err)), 0);
    assert_int_equal(sim_workers_count(s), workers);
    return s;
}

static struct sim_core *solo(struct sim *s, int k, int ticks)
{
    char err[1024];
    struct sim_core *c = sim_core_build_at(data_dir(), "fleet", k, NULL, &s->log, err, sizeof(err));
    if (c == NULL)
        fail_msg("%s", err);
    for (int t = 0; t < ticks; t++)
        sim_core_tick(c, &s->log);
    return c;
}

static void test_fleet_equals_solo(void **state)
{
    (void)state;
    struct sim *s = fleet_sim(1); /* the sim thread and one worker: cores change threads */
    assert_int_equal(s->nfleet, 8);
    for (int t = 0; t < TICKS; t++)
        sim_fleet_tick(s);
    for (int k = 0; k < s->nfleet; k++) {
        struct sim_core *c = solo(s, k, TICKS);
        assert_true(same_run(s->fleet[k], c));
        sim_core_free(c);
    }
    /* Not vacuous: the spacecraft are different runs (seeds, orbits). */
    assert_false(same_run(s->fleet[0], s->fleet[1]));
    assert_false(same_run(s->fleet[4], s->fleet[5]));
    sim_destroy(s);
    free(s);
}

static int run_line(struct sim *s, const char *line)
{
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    char err[600];
    struct ctl_out o;
    ctl_out_init(&o);
    assert_int_equal(cl_parse(line, cmd, err, sizeof(err)), 0);
    int rc = ctl_run(s, cmd, "test", &o, err, sizeof(err));
    ctl_out_free(&o);
    free(cmd);
    return rc;
}

/* Member K's schedule is shifted by its phase (10 ms times K by default): its 2 s models and TM
 * frames run K ticks before the first member's, so a large fleet spreads that work over the
 * 200 ticks of 2 s instead of doing it all in one. */
static void test_phases_spread_the_slow_work(void **state)
{
    (void)state;
    struct sim *s = fleet_sim(0);
    pool_id soc[8];
    for (int k = 0; k < s->nfleet; k++) {
        assert_int_equal(s->fleet[k]->phase, k);
        soc[k] = pool_find(&s->fleet[k]->pool, "EPS.BATT.SOC");
        assert_true(soc[k] >= 0);
    }
    for (int t = 0; t < 250; t++)
        sim_fleet_tick(s);
    for (int k = 0; k < s->nfleet; k++) /* the EPS's last step: tick 200 - K */
        assert_int_equal(s->fleet[k]->pool.e[soc[k]].t_ns, (200 - k) * MODEL_TICK_NS);
    sim_destroy(s);
    free(s);
}

static void test_anomaly_on_one(void **state)
{
    (void)state;
    struct sim *s = fleet_sim(1);
    char err[300];
    assert_int_equal(ops_attach(s, false, err, sizeof(err)), 0);
    for (int t = 0; t < 100; t++)
        sim_fleet_tick(s);
    assert_int_equal(run_line(s, "C3: anomaly inject esa.loss_of_earth"), 0);
    assert_int_equal(s->ops->anom[2].n, 1);
    assert_int_equal(s->ops->anom[0].n, 0);
    assert_true(s->core == s->fleet[0]); /* the selection lasted one command */
    for (int t = 100; t < TICKS; t++)
        sim_fleet_tick(s);
    for (int k = 0; k < s->nfleet; k++) {
        struct sim_core *c = solo(s, k, TICKS);
        if (k == 2)
            assert_false(same_run(s->fleet[k], c)); /* the anomaly took effect there */
        else
            assert_true(same_run(s->fleet[k], c));
        sim_core_free(c);
    }
    assert_int_not_equal(run_line(s, "Z9: get FDM.LON"), 0); /* no such spacecraft */
    ops_detach(s);
    sim_destroy(s);
    free(s);
}

/* A copy of a core's state and pool, to compare with after a restore. */
struct copy {
    unsigned char *arena;
    struct pool_entry *pool;
    int64_t tick;
};

static void take(const struct sim_core *c, struct copy *k)
{
    k->arena = malloc(c->state_bytes);
    k->pool = malloc(sizeof(struct pool_entry) * (size_t)c->pool.count);
    memcpy(k->arena, c->state_arena, c->state_bytes);
    memcpy(k->pool, c->pool.e, sizeof(struct pool_entry) * (size_t)c->pool.count);
    k->tick = c->tick;
}

static bool equal(const struct sim_core *c, const struct copy *k)
{
    return c->tick == k->tick && memcmp(c->state_arena, k->arena, c->state_bytes) == 0 &&
           memcmp(c->pool.e, k->pool, sizeof(struct pool_entry) * (size_t)c->pool.count) == 0;
}

static void test_fleet_save_restore(void **state)
{
    (void)state;
    struct sim *s = fleet_sim(1);
    char err[600], dir[] = "/tmp/test_fleet_XXXXXX";
    assert_non_null(mkdtemp(dir));
    assert_int_equal(fconf_root(dir, s->files_dir, sizeof(s->files_dir), err, sizeof(err)), 0);
    assert_int_equal(ops_attach(s, false, err, sizeof(err)), 0);
    for (int t = 0; t < 250; t++)
        sim_fleet_tick(s);
    assert_int_equal(run_line(s, "C2: anomaly inject esa.loss_of_earth"), 0);
    assert_int_equal(run_line(s, "set A3:FDM.LON 1.5"), 0);
    assert_int_equal(run_line(s, "save fleet.snap --fleet"), 0);
    assert_int_equal(run_line(s, "C4: save c4.snap"), 0);
    struct copy k[8];
    for (int i = 0; i < s->nfleet; i++)
        take(s->fleet[i], &k[i]);
    for (int t = 0; t < 250; t++)
        sim_fleet_tick(s);
    assert_int_equal(run_line(s, "A3: release FDM.LON"), 0);
    assert_int_equal(run_line(s, "C2: anomaly clear esa.loss_of_earth"), 0);
    for (int i = 0; i < s->nfleet; i++)
        assert_false(equal(s->fleet[i], &k[i])); /* the run moved on */
    /* One spacecraft cannot jump in time alone. */
    assert_int_not_equal(run_line(s, "C4: restore c4.snap"), 0);
    assert_int_equal(run_line(s, "restore fleet.snap"), 0);
    for (int i = 0; i < s->nfleet; i++)
        assert_true(equal(s->fleet[i], &k[i])); /* bit for bit, every spacecraft */
    assert_int_equal(s->ops->anom[1].n, 1);
    assert_int_equal(s->ops->anom[0].n, 0);
    /* At the fleet's time, one spacecraft restores alone. */
    assert_int_equal(run_line(s, "C4: restore c4.snap"), 0);
    assert_true(equal(s->fleet[3], &k[3]));

    /* A damaged file changes nothing. */
    char path[600];
    snprintf(path, sizeof(path), "%s/fleet.snap", dir);
    FILE *f = fopen(path, "r+b");
    assert_non_null(f);
    fseek(f, 5000, SEEK_SET);
    int ch = fgetc(f);
    fseek(f, 5000, SEEK_SET);
    fputc(ch ^ 0x01, f);
    fclose(f);
    for (int t = 0; t < 10; t++)
        sim_fleet_tick(s);
    struct copy now[8];
    for (int i = 0; i < s->nfleet; i++)
        take(s->fleet[i], &now[i]);
    assert_int_not_equal(run_line(s, "restore fleet.snap"), 0);
    for (int i = 0; i < s->nfleet; i++) {
        assert_true(equal(s->fleet[i], &now[i]));
        free(now[i].arena);
        free(now[i].pool);
        free(k[i].arena);
        free(k[i].pool);
    }
    unlink(path);
    snprintf(path, sizeof(path), "%s/c4.snap", dir);
    unlink(path);
    rmdir(dir);
    ops_detach(s);
    sim_destroy(s);
    free(s);
}

static void test_prefix_parse(void **state)
{
    (void)state;
    struct cl_cmd cmd;
    char err[600];
    assert_int_equal(cl_parse("get C2:FDM.LON C2:SIM.TIME", &cmd, err, sizeof(err)), 0);
    assert_string_equal(cmd.sc, "C2");
    assert_string_equal(cmd.args[0], "FDM.LON");
    assert_string_equal(cmd.args[1], "SIM.TIME");
    assert_int_equal(cl_parse("A1: status", &cmd, err, sizeof(err)), 0);
    assert_string_equal(cmd.sc, "A1");
    assert_int_equal(cmd.verb, CL_STATUS);
    assert_int_equal(cl_parse("get FDM.LON", &cmd, err, sizeof(err)), 0);
    assert_string_equal(cmd.sc, "");
    assert_int_equal(cl_parse("get C1:FDM.LON C2:FDM.LON", &cmd, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "one spacecraft"));
    assert_int_equal(cl_parse("A1:", &cmd, err, sizeof(err)), -1);
    /* A file path keeps its colon: only names, patterns and mnemonics carry a spacecraft. */
    assert_int_equal(cl_parse("save a:b.snap", &cmd, err, sizeof(err)), 0);
    assert_string_equal(cmd.sc, "");
    assert_string_equal(cmd.args[0], "a:b.snap");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fleet_equals_solo),
        cmocka_unit_test(test_phases_spread_the_slow_work),
        cmocka_unit_test(test_anomaly_on_one),
        cmocka_unit_test(test_fleet_save_restore),
        cmocka_unit_test(test_prefix_parse),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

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
#include "ops/evf.h"
#include "ops/ops.h"
#include "tmtc/tms.h"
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

/* One spacecraft's model error halts that spacecraft only: its FDM's state is made NaN here (the
 * fault), and the kernel's own check finds it within a simulated second, logs it, stops that
 * spacecraft's models and telemetry, and keeps its clock with the fleet's; every other spacecraft
 * runs on bit-identical to its solo run. */
static void test_model_fault_halts_one(void **state)
{
    (void)state;
    struct sim *s = fleet_sim(1);
    for (int t = 0; t < 150; t++)
        sim_fleet_tick(s);
    struct sim_core *bad = s->fleet[3];
    int fdm = -1;
    for (int i = 0; i < bad->nmodels; i++)
        if (strcmp(bad->models[i].def->name, "fdm") == 0)
            fdm = i;
    assert_true(fdm >= 0);
    memset(bad->models[fdm].state, 0xFF, bad->models[fdm].def->state_size); /* NaN, all of it */
    uint64_t seen = evlog_last_seq(&s->log);
    for (int t = 150; t < 250; t++)
        sim_fleet_tick(s);
    assert_true(bad->halted);
    assert_int_equal(bad->halt_model, fdm); /* the first model, and the one that failed */
    for (int k = 0; k < s->nfleet; k++)
        assert_true(k == 3 || !s->fleet[k]->halted);
    /* Said once, with the spacecraft and the model. */
    struct ev_entry ev[64];
    int n = evlog_since(&s->log, seen, ev, 64), said = 0;
    for (int i = 0; i < n; i++)
        if (strstr(ev[i].text, "spacecraft C4 halted: model fdm: ") != NULL)
            said++;
    assert_int_equal(said, 1);
    /* Halted: its models and telemetry stop, its clock goes on with the fleet's. */
    pool_id lon = pool_find(&bad->pool, "FDM.LON");
    struct pool_entry before = bad->pool.e[lon];
    uint64_t frames = bad->tms->next_seq;
    for (int t = 250; t < TICKS; t++)
        sim_fleet_tick(s);
    assert_int_equal(bad->tick, s->fleet[0]->tick);
    assert_int_equal(bad->pool.e[lon].t_ns, before.t_ns);
    assert_int_equal(bad->tms->next_seq, frames);
    for (int k = 0; k < s->nfleet; k++) {
        if (k == 3)
            continue;
        struct sim_core *c = solo(s, k, TICKS);
        assert_true(same_run(s->fleet[k], c));
        sim_core_free(c);
    }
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

static int init_line(struct sim *s, const char *line, char *err, size_t errlen)
{
    struct cl_cmd *cmd = malloc(sizeof(*cmd));
    struct ctl_out o;
    ctl_out_init(&o);
    assert_int_equal(cl_parse(line, cmd, err, errlen), 0);
    int rc = ctl_init(s, cmd, "test", &o, err, errlen);
    ctl_out_free(&o);
    free(cmd);
    return rc;
}

/* `init C4:` restarts the halted C4 alone: built again from its scenario entry and brought up to
 * the fleet's time, it runs on as its solo run (the same ticks from the epoch, no fault), while
 * every other spacecraft stays bit-identical to its own solo run, untouched by the restart. */
static void test_restart_one_halted(void **state)
{
    (void)state;
    struct sim *s = fleet_sim(1);
    for (int t = 0; t < 150; t++)
        sim_fleet_tick(s);
    struct sim_core *bad = s->fleet[3];
    for (int i = 0; i < bad->nmodels; i++)
        if (strcmp(bad->models[i].def->name, "fdm") == 0)
            memset(bad->models[i].state, 0xFF, bad->models[i].def->state_size);
    for (int t = 150; t < 250; t++)
        sim_fleet_tick(s);
    assert_true(s->fleet[3]->halted);
    char err[600];
    uint64_t seen = evlog_last_seq(&s->log);
    assert_int_equal(init_line(s, "init C4:", err, sizeof(err)), 0);
    assert_false(s->fleet[3]->halted);
    assert_int_equal(s->fleet[3]->tick, s->fleet[0]->tick);
    assert_ptr_equal(s->core, s->fleet[0]);
    struct ev_entry ev[64];
    int n = evlog_since(&s->log, seen, ev, 64), said = 0;
    for (int i = 0; i < n; i++)
        said += strstr(ev[i].text, "spacecraft C4 restarted from its initial conditions") != NULL;
    assert_int_equal(said, 1); /* and nothing of its replayed past (those lines are kept apart) */
    assert_int_equal(n, 1);
    /* The telemetry made while it was brought up to time is never read by a link. */
    uint64_t lost = 0;
    assert_true(s->fleet[3]->tms->next_seq > 0);
    assert_int_equal(tms_read(s->fleet[3]->tms, 0, &lost, NULL, NULL), s->fleet[3]->tms->next_seq);
    assert_int_equal(lost, 0);
    for (int t = 250; t < TICKS; t++)
        sim_fleet_tick(s);
    for (int k = 0; k < s->nfleet; k++) {
        struct sim_core *c = solo(s, k, TICKS);
        assert_true(same_run(s->fleet[k], c));
        sim_core_free(c);
    }
    /* Refused, and nothing changed: a spacecraft the fleet lacks, a bad name. */
    assert_int_equal(init_line(s, "init Q9:", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "no such spacecraft"));
    assert_int_equal(init_line(s, "init :", err, sizeof(err)), -1);
    sim_destroy(s);
    free(s);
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

/* A condition's NAME:ENTRY reads spacecraft NAME's pool: unbound (and never true) until looked
 * up in the fleet, then against the pool of the spacecraft it names, whoever else has the entry. */
static void test_prefixed_conditions(void **state)
{
    (void)state;
    struct sim *s = fleet_sim(0);
    struct evf_cond c;
    char why[300];
    bool prefixed = false;
    const struct pool *first = &s->core->pool;
    /* C1 and A2 have their own longitudes (fleet.yaml: 116 deg E and 75 deg E). */
    const char *text = "A2:FDM.LON > 74 and A2:FDM.LON < 76 and FDM.LON > 115";
    for (int t = 0; t < 30; t++) /* the FDM's outputs, written at its first steps */
        sim_fleet_tick(s);
    assert_int_equal(evf_cond_parse(text, first, NULL, &c, &prefixed, why, sizeof(why)), 0);
    assert_true(prefixed);
    assert_false(evf_cond_eval(&c, first, s)); /* unbound: no comparison holds */
    assert_int_equal(evf_cond_parse(text, first, s, &c, &prefixed, why, sizeof(why)), 0);
    assert_true(evf_cond_eval(&c, first, s));
    char vals[400];
    evf_cond_values(&c, first, s, vals, sizeof(vals));
    assert_non_null(strstr(vals, "A2:FDM.LON=75"));
    assert_true(strlen(vals) < evf_cond_values_max(&c, first));
    /* The same entry of the first spacecraft does not satisfy it. */
    assert_int_equal(
        evf_cond_parse("C1:FDM.LON > 74 and C1:FDM.LON < 76", first, s, &c, NULL, why, sizeof(why)),
        0);
    assert_false(evf_cond_eval(&c, first, s));
    assert_int_equal(evf_cond_parse("Q9:FDM.LON > 0", first, s, &c, NULL, why, sizeof(why)), -1);
    assert_non_null(strstr(why, "no spacecraft 'Q9'"));
    assert_int_equal(evf_cond_parse("A2:NO.SUCH > 0", first, s, &c, NULL, why, sizeof(why)), -1);
    assert_int_equal(evf_cond_parse("A:2:FDM.LON > 0", first, NULL, &c, NULL, why, sizeof(why)),
                     -1);
    sim_destroy(s);
    free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fleet_equals_solo),
        cmocka_unit_test(test_phases_spread_the_slow_work),
        cmocka_unit_test(test_anomaly_on_one),
        cmocka_unit_test(test_model_fault_halts_one),
        cmocka_unit_test(test_restart_one_halted),
        cmocka_unit_test(test_fleet_save_restore),
        cmocka_unit_test(test_prefix_parse),
        cmocka_unit_test(test_prefixed_conditions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

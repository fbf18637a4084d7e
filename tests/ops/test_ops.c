/* Unit tests of the anomaly framework and of save/restore, on the probe test models: anomalies
 * are listed, resolved (qualified and ambiguous names), checked against their declared ranges and
 * reach the model's state; a snapshot round trip gives the same states and the same noise, bit
 * for bit; wrong, damaged and truncated files are refused with the simulation untouched. */
#include "testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "kernel/sim.h"
#include "ctl/ctl_exec.h"
#include "ops/ops.h"
#include "probe_model.h"

static char reply[8192];

static struct probe_state *probe(struct sim *s, int i)
{
    return (struct probe_state *)s->core->models[i].state;
}

static void test_anomaly_list_and_names(void **st)
{
    (void)st;
    struct sim *s = probe_sim(true);
    assert_non_null(s);
    assert_int_equal(probe_cmd(s, "anomaly list", reply, sizeof(reply)), 0);
    assert_non_null(strstr(reply, "probe.stuck model probe : the level output freezes"));
    assert_non_null(strstr(reply, "probe.bias model probe offset=1[-10..10]V : "));
    assert_non_null(strstr(reply, "probe2.stuck model probe2 : "));
    /* Two models have 'stuck': the short name is ambiguous and changes nothing. */
    assert_int_equal(probe_cmd(s, "anomaly inject stuck", reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "ambiguous: name one of probe.stuck, probe2.stuck"));
    assert_int_equal(ops_anom(s)->n, 0);
    assert_int_equal(probe_cmd(s, "anomaly inject nosuch", reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "no anomaly 'nosuch'"));
    /* Qualified: only probe2 freezes. */
    assert_int_equal(probe_cmd(s, "anomaly inject probe2.stuck", reply, sizeof(reply)), 0);
    assert_string_equal(reply, "injected probe2.stuck\n");
    probe_ticks(s, 100);
    assert_near(probe(s, 0)->level, 1.0, 1e-9); /* 100 steps of 10 ms */
    assert_near(probe(s, 1)->level, 0.0, 0.0);
    probe_sim_free(s);
}

static void test_anomaly_params(void **st)
{
    (void)st;
    struct sim *s = probe_sim(true);
    /* Unknown parameter, out of range, not a number, refused by the model: all change nothing. */
    assert_int_equal(probe_cmd(s, "anomaly inject bias gain=2", reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "'gain=2': expected PARAM=VALUE with PARAM one of: offset"));
    assert_int_equal(probe_cmd(s, "anomaly inject bias offset=11", reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "offset: expected a number from -10 to 10 V, got '11'"));
    assert_int_equal(probe_cmd(s, "anomaly inject bias offset=x", reply, sizeof(reply)), -1);
    assert_int_equal(probe_cmd(s, "anomaly inject bias offset=7", reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "offset 7 is refused by the model"));
    assert_int_equal(ops_anom(s)->n, 0);
    assert_near(probe(s, 0)->bias, 0.0, 0.0);
    /* The default, then a new value for the active anomaly: still one entry. */
    assert_int_equal(probe_cmd(s, "anomaly inject bias", reply, sizeof(reply)), 0);
    assert_string_equal(reply, "injected probe.bias offset=1\n");
    assert_near(probe(s, 0)->bias, 1.0, 0.0);
    assert_int_equal(probe_cmd(s, "anomaly inject probe.bias offset=-2.5", reply, sizeof(reply)),
                     0);
    assert_int_equal(ops_anom(s)->n, 1);
    assert_near(probe(s, 0)->bias, -2.5, 0.0);
    /* status shows it; the pool (telemetry) shows the effect after the next step. */
    struct ctl_out o;
    ctl_out_init(&o);
    ops_status(s, &o);
    assert_non_null(strstr(o.sb.p, "anomalies 1\nanomaly probe.bias offset=-2.5 since 0.000\n"));
    ctl_out_free(&o);
    probe_ticks(s, 1);
    assert_near(pool_get(&s->core->pool, pool_find(&s->core->pool, "PROBE.LEVEL")), 0.01 - 2.5,
                1e-12);
    assert_int_equal(probe_cmd(s, "anomaly clear bias", reply, sizeof(reply)), 0);
    assert_near(probe(s, 0)->bias, 0.0, 0.0);
    assert_int_equal(probe_cmd(s, "anomaly clear bias", reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "probe.bias is not active"));
    assert_int_equal(ops_anom(s)->n, 0);
    probe_sim_free(s);
}

/* The noise of 300 ticks from now, and the arena at the end. */
static void run_noise(struct sim *s, double *noise, unsigned char *arena)
{
    pool_id id = pool_find(&s->core->pool, "PROBE.NOISE");
    for (int i = 0; i < 300; i++) {
        probe_ticks(s, 1);
        noise[i] = pool_get(&s->core->pool, id);
    }
    memcpy(arena, s->core->state_arena, s->core->state_bytes);
}

static void test_snapshot_round_trip(void **st)
{
    (void)st;
    char path[] = "/tmp/artss-snap-XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    struct sim *s = probe_sim(true);
    probe_ticks(s, 123);
    assert_int_equal(probe_cmd(s, "anomaly inject probe.bias offset=3", reply, sizeof(reply)), 0);
    assert_int_equal(probe_cmd(s, "set PROBE2.LEVEL 9.5", reply, sizeof(reply)), 0);
    char line[300];
    snprintf(line, sizeof(line), "save %s", path);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), 0);
    assert_non_null(strstr(reply, "t=1.230 layout "));
    size_t nb = s->core->state_bytes;
    double a[300], b[300];
    unsigned char *arena_a = malloc(nb), *arena_b = malloc(nb);
    run_noise(s, a, arena_a);
    /* Change everything the snapshot holds, then go back. */
    assert_int_equal(probe_cmd(s, "anomaly clear probe.bias", reply, sizeof(reply)), 0);
    assert_int_equal(probe_cmd(s, "release --all", reply, sizeof(reply)), 0);
    snprintf(line, sizeof(line), "restore %s", path);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), 0);
    assert_string_equal(strchr(reply, ' ') + strlen(path) + 1, " t=1.230\n");
    assert_int_equal(s->core->tick, 123);
    assert_int_equal(ops_anom(s)->n, 1);
    assert_true(s->core->pool.e[pool_find(&s->core->pool, "PROBE2.LEVEL")].forced);
    run_noise(s, b, arena_b);
    /* Bit for bit: the generator state came back with the model state. */
    assert_memory_equal(a, b, sizeof(a));
    assert_memory_equal(arena_a, arena_b, nb);
    free(arena_a);
    free(arena_b);
    probe_sim_free(s);
    unlink(path);
}

static void test_snapshot_refused(void **st)
{
    (void)st;
    char path[] = "/tmp/artss-snap-XXXXXX";
    int fd = mkstemp(path);
    close(fd);
    struct sim *s = probe_sim(true);
    probe_ticks(s, 10);
    char line[300];
    snprintf(line, sizeof(line), "save %s", path);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), 0);
    /* No temporary file is left beside it. */
    char tmp[400];
    snprintf(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid());
    assert_int_not_equal(access(tmp, F_OK), 0);
    probe_ticks(s, 10);
    size_t nb = s->core->state_bytes;
    unsigned char *before = malloc(nb);
    memcpy(before, s->core->state_arena, nb);
    snprintf(line, sizeof(line), "restore %s", path);

    /* Damaged: one byte of the payload flipped. */
    FILE *f = fopen(path, "r+b");
    fseek(f, -40, SEEK_END);
    int c = fgetc(f);
    fseek(f, -40, SEEK_END);
    fputc(c ^ 0x10, f);
    fclose(f);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "is damaged (checksum mismatch)"));
    assert_int_equal(s->core->tick, 20);
    assert_memory_equal(before, s->core->state_arena, nb);

    /* Truncated. */
    assert_int_equal(truncate(path, 200), 0);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "is truncated"));
    /* Not a snapshot at all. */
    f = fopen(path, "wb");
    fputs("hello", f);
    fclose(f);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "is not an ARTSS snapshot"));

    /* Another layout: a snapshot of a core with only one of the models. */
    struct sim *one = probe_sim(false);
    snprintf(tmp, sizeof(tmp), "save %s", path);
    assert_int_equal(probe_cmd(one, tmp, reply, sizeof(reply)), 0);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "another state layout (fingerprint"));
    assert_int_equal(s->core->tick, 20);
    assert_memory_equal(before, s->core->state_arena, nb);
    probe_sim_free(one);
    /* Missing file. */
    unlink(path);
    assert_int_equal(probe_cmd(s, line, reply, sizeof(reply)), -1);
    assert_non_null(strstr(reply, "cannot open"));
    free(before);
    probe_sim_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_anomaly_list_and_names),
        cmocka_unit_test(test_anomaly_params),
        cmocka_unit_test(test_snapshot_round_trip),
        cmocka_unit_test(test_snapshot_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

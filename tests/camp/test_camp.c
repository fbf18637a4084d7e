/* Unit tests of campaigns: the generator's uniform, normal and choice samples against their
 * distributions (tolerances are stated sampling errors), determinism from (seed, id) alone,
 * the expansion's ids and their inverse, and overrides going through the data files' own
 * validation with the file's own line numbers. */
#include "testutil.h"

#include <string.h>
#include <unistd.h>

#include "camp/camp.h"
#include "config/cfg.h"

#define N 200000

/* Mean and variance of U(0,1) are 1/2 and 1/12; over N samples the standard error of the mean is
 * sqrt(1/12/N) = 6.5e-4: 5 standard errors is 3.2e-3. The variance's standard error is
 * sqrt((1/80 - 1/144)/N) = 1.7e-4: 5 of them 8.4e-4. */
static void uniform_moments(void **st)
{
    (void)st;
    struct camp_rng r;
    camp_rng_seed(&r, 42, camp_fnv1a("a.b.c.1"), 0);
    double s = 0, s2 = 0, lo = 1, hi = 0;
    for (int i = 0; i < N; i++) {
        double u = camp_rng_uniform(&r);
        s += u;
        s2 += u * u;
        lo = u < lo ? u : lo;
        hi = u > hi ? u : hi;
    }
    double m = s / N, v = s2 / N - m * m;
    assert_near(m, 0.5, 3.2e-3);
    assert_near(v, 1.0 / 12, 8.4e-4);
    assert_true(lo >= 0 && hi < 1);
}

/* N(0,1): the mean's standard error is 1/sqrt(N) = 2.2e-3 (5 of them: 1.1e-2); the variance's is
 * sqrt(2/N) = 3.2e-3 (5 of them: 1.6e-2). 68.27 % within one sigma: the fraction's standard
 * error sqrt(p(1-p)/N) = 1.04e-3, 5 of them 5.2e-3. */
static void normal_moments(void **st)
{
    (void)st;
    struct camp_rng r;
    camp_rng_seed(&r, 7, camp_fnv1a("x"), 3);
    double s = 0, s2 = 0;
    int in1 = 0;
    for (int i = 0; i < N; i++) {
        double z = camp_rng_normal(&r);
        s += z;
        s2 += z * z;
        in1 += fabs(z) < 1;
    }
    double m = s / N;
    assert_near(m, 0, 1.1e-2);
    assert_near(s2 / N - m * m, 1, 1.6e-2);
    assert_near((double)in1 / N, 0.682689, 5.2e-3);
}

static const char *campaign_text =
    "name: u\nseed: 5\nseeds: {from: 3, count: 4}\nscenarios: [default]\n"
    "procedures: [a.evt, b.evt]\n"
    "anomalies:\n  - name: none\n  - name: two\n    inject:\n"
    "      - {at: 1, anomaly: esa.bias, args: [roll_deg=0.1]}\n"
    "dispersions:\n"
    "  - {path: \"spacecraft:esa.bias_roll_deg\", dist: normal, mean: 1.0, sigma: 0.5}\n"
    "  - {path: \"scenario:initial.fdm.lon_deg\", dist: uniform, min: 10, max: 20}\n"
    "  - {path: \"spacecraft:esa.noise_deg\", dist: choice, values: [\"0.01\", \"0.02\", "
    "\"0.04\"]}\n";

static void load(struct camp *c, const char *text)
{
    FILE *f = fopen("test_camp.yaml", "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    char err[1200];
    int rc = camp_load(c, "test_camp.yaml", err, sizeof(err));
    if (rc != 0)
        fail_msg("%s", err);
}

/* Over the runs of a campaign (different ids), the samples follow their distributions: 2000
 * seeds give the choice frequencies 1/3 each within 5 standard errors (sqrt(2/9/2000) = 0.0105:
 * 0.053), the normal's mean 1 within 5 x 0.5/sqrt(2000) = 0.056. */
static void samples_over_runs(void **st)
{
    (void)st;
    static struct camp c;
    load(&c, campaign_text);
    c.seed_count = 2000;
    int count[3] = {0};
    double s = 0;
    for (long i = 0; i < 2000; i++) {
        struct camp_run r;
        camp_run_at(&c, i, &r);
        assert_int_equal(r.ov.n, 4);
        assert_string_equal(r.ov.o[0].path, "seed");
        s += strtod(r.ov.o[1].value, NULL);
        double lon = strtod(r.ov.o[2].value, NULL);
        assert_true(lon >= 10 && lon < 20);
        for (int k = 0; k < 3; k++)
            count[k] += strcmp(r.ov.o[3].value, c.disp[2].values[k]) == 0;
    }
    assert_int_equal(count[0] + count[1] + count[2], 2000);
    for (int k = 0; k < 3; k++)
        assert_near(count[k] / 2000.0, 1.0 / 3, 0.053);
    assert_near(s / 2000, 1.0, 0.056);
}

static void expansion_ids(void **st)
{
    (void)st;
    static struct camp c;
    load(&c, campaign_text);
    assert_int_equal(camp_nruns(&c), 1 * 2 * 2 * 4);
    struct camp_run r;
    camp_run_at(&c, 5, &r); /* seed fastest: proc a, anomaly two, seed 3 + 1 */
    assert_string_equal(r.id, "default.a.two.4");
    assert_string_equal(r.ov.o[0].value, "4");
    for (long i = 0; i < camp_nruns(&c); i++) {
        camp_run_at(&c, i, &r);
        assert_int_equal(camp_find(&c, r.id), i);
    }
    assert_int_equal(camp_find(&c, "default.a.two.7"), -1); /* seed out of range */
    assert_int_equal(camp_find(&c, "default.c.two.4"), -1);
    assert_int_equal(camp_find(&c, "default.a.two"), -1);
    /* The samples follow from the campaign seed and the id only: the same run in a campaign with
     * more procedures and seeds (so another index) has the same overrides. */
    struct camp_run r2;
    camp_run_at(&c, 5, &r);
    snprintf(c.proc[2].name, sizeof(c.proc[2].name), "z");
    c.nproc = 3;
    c.seed_count = 9;
    long k = camp_find(&c, "default.a.two.4");
    assert_int_not_equal(k, 5);
    camp_run_at(&c, k, &r2);
    for (int i = 0; i < r.ov.n; i++)
        assert_string_equal(r.ov.o[i].value, r2.ov.o[i].value);
    c.seed++;
    camp_run_at(&c, k, &r2);
    assert_string_not_equal(r.ov.o[1].value, r2.ov.o[1].value);
}

static void bad_campaigns(void **st)
{
    (void)st;
    static struct camp c;
    char err[1200];
    FILE *f = fopen("test_camp_bad.yaml", "w");
    fputs("name: u\nscenarios: [default]\nprocedures: [a.evt]\ndispersions:\n"
          "  - {path: \"nowhere:x\", dist: normal, mean: 0, sigma: 1}\n",
          f);
    fclose(f);
    assert_int_equal(camp_load(&c, "test_camp_bad.yaml", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "test_camp_bad.yaml:5: dispersions[0].path:"));
    f = fopen("test_camp_bad.yaml", "w");
    fputs("name: u\nscenarios: [default]\nprocedures: [a.evt]\ncollect:\n"
          "  - {name: v, pool: ESA.ROLL}\n",
          f);
    fclose(f);
    assert_int_equal(camp_load(&c, "test_camp_bad.yaml", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "test_camp_bad.yaml:5: collect[0]: give either"));
    f = fopen("test_camp_bad.yaml", "w");
    fputs("name: u\nscenarios: [default]\nprocedures: [a.evt]\nsedes: 3\n", f);
    fclose(f);
    assert_int_equal(camp_load(&c, "test_camp_bad.yaml", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "test_camp_bad.yaml:4: sedes:"));
    /* 0 s is no budget at all: refused, not taken for the default. */
    f = fopen("test_camp_bad.yaml", "w");
    fputs("name: u\nscenarios: [default]\nprocedures: [a.evt]\ntimeout: 0\n", f);
    fclose(f);
    assert_int_equal(camp_load(&c, "test_camp_bad.yaml", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "timeout"));
    assert_non_null(strstr(err, "above 0"));
}

/* An override replaces the value in place: the loaded configuration holds it, and a value the
 * file's checks refuse is refused with the file's own line. */
static void overrides(void **st)
{
    (void)st;
    const char *data = getenv("ARTSS_DATA_DIR");
    assert_non_null(data);
    static struct cfg c;
    struct cfg_overrides ov = {.n = 2};
    ov.o[0] = (struct cfg_override){CFG_SCENARIO, "seed", "77"};
    ov.o[1] = (struct cfg_override){CFG_SCENARIO, "initial.fdm.rpy_deg[1]", "0.25"};
    char err[1200];
    if (cfg_load_over(&c, data, "default", &ov, err, sizeof(err)) != 0)
        fail_msg("%s", err);
    assert_int_equal(c.scen->seed, 77);
    cfg_free(&c);
    ov.n = 1;
    ov.o[0] = (struct cfg_override){CFG_SCENARIO, "seed", "three"};
    assert_int_equal(cfg_load_over(&c, data, "default", &ov, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "default.yaml:7: seed:"));
    assert_non_null(strstr(err, "overridden: seed=three"));
    ov.o[0] = (struct cfg_override){CFG_SCENARIO, "initial.fdm.no_such_key", "1"};
    assert_int_equal(cfg_load_over(&c, data, "default", &ov, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "no such field to override"));
    ov.o[0] = (struct cfg_override){CFG_SCENARIO, "initial.fdm", "1"};
    assert_int_equal(cfg_load_over(&c, data, "default", &ov, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "not a single value"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(uniform_moments),   cmocka_unit_test(normal_moments),
        cmocka_unit_test(samples_over_runs), cmocka_unit_test(expansion_ids),
        cmocka_unit_test(bad_campaigns),     cmocka_unit_test(overrides),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

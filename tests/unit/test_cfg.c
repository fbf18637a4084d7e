/* Unit tests of configuration loading: the shipped scenario loads; broken scenario and spacecraft
 * files are refused with file, line, field and reason; the data directory is found from the flag,
 * the environment or beside the program. */
#include "testutil.h"

#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config/cfg.h"
#include "config/paths.h"

#define DIR "test_cfg_data"

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static int setup(void **st)
{
    (void)st;
    mkdir(DIR, 0755);
    mkdir(DIR "/scenarios", 0755);
    mkdir(DIR "/spacecraft", 0755);
    mkdir(DIR "/spacecraft/sc1", 0755);
    mkdir(DIR "/spacecraft/sc2", 0755);
    put(DIR "/spacecraft/sc1/spacecraft.yaml", "name: sc1\nmodels: []\n");
    put(DIR "/spacecraft/sc2/spacecraft.yaml", "name: sc2\nmodels:\n  - warpdrive\n");
    return 0;
}

static const char *good_scenario = "name: s\n"
                                   "spacecraft: sc1\n"
                                   "epoch: 2027-03-15T00:00:00Z\n"
                                   "speed: \"10\"\n"
                                   "network:\n"
                                   "  control: 127.0.0.1:6100\n";

static void test_shipped_default(void **st)
{
    (void)st;
    struct cfg c;
    char err[800];
    int rc = cfg_load(&c, getenv("ARTSS_DATA_DIR"), "default", err, sizeof(err));
    if (rc != 0)
        fail_msg("%s", err);
    assert_string_equal(c.scen->name, "default");
    assert_string_equal(c.sc->name, "artss-geo");
    assert_near(c.speed, 1.0, 0);
    cfg_free(&c);
}

static void test_good_and_path(void **st)
{
    (void)st;
    put(DIR "/scenarios/good.yaml", good_scenario);
    struct cfg c;
    char err[800];
    assert_int_equal(cfg_load(&c, DIR, "good", err, sizeof(err)), 0);
    assert_near(c.speed, 10.0, 0);
    assert_string_equal(c.scen->network->control, "127.0.0.1:6100");
    cfg_free(&c);
    assert_int_equal(cfg_load(&c, DIR, DIR "/scenarios/good.yaml", err, sizeof(err)), 0);
    cfg_free(&c);
    assert_int_equal(cfg_load(&c, DIR, "missing", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "no such file"));
}

/* A fleet: each member takes the scenario's settings and replaces those it gives. */
static void test_fleet_members(void **st)
{
    (void)st;
    put(DIR "/scenarios/fleet.yaml", "name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\n"
                                     "seed: 5\nfleet:\n  - name: A\n  - name: B\n    seed: 7\n"
                                     "    tm: 127.0.0.1:7001\n    tc: 127.0.0.1:7002\n"
                                     "  - name: C\n    phase_ms: 1230\n"
                                     "    station: {lon_deg: -30, half_width_deg: 0.1, "
                                     "inc_max_deg: 0.05, ecc_max: 0.001}\n"
                                     "station:\n  lon_deg: 116\n  half_width_deg: 0.05\n"
                                     "  inc_max_deg: 0.05\n  ecc_max: 0.0005\n");
    struct cfg c;
    char err[800];
    assert_int_equal(cfg_fleet_size(DIR, "fleet", err, sizeof(err)), 3);
    assert_int_equal(cfg_load_member(&c, DIR, "fleet", 0, err, sizeof(err)), 0);
    assert_string_equal(c.sc_name, "A");
    assert_int_equal(c.scen->seed, 5);
    assert_null(c.tm);
    assert_int_equal(c.phase_ms, 0);  /* by default 10 ms times the place in the list */
    assert_non_null(c.scen->station); /* the scenario's box */
    assert_true(c.scen->station->lon_deg == 116.0 && c.scen->station->half_width_deg == 0.05);
    cfg_free(&c);
    assert_int_equal(cfg_load_member(&c, DIR, "fleet", 1, err, sizeof(err)), 0);
    assert_string_equal(c.sc_name, "B");
    assert_int_equal(c.member, 1);
    assert_int_equal(c.scen->seed, 7);
    assert_string_equal(c.tm, "127.0.0.1:7001");
    assert_string_equal(c.tc, "127.0.0.1:7002");
    assert_int_equal(c.phase_ms, 10);
    cfg_free(&c);
    assert_int_equal(cfg_load_member(&c, DIR, "fleet", 2, err, sizeof(err)), 0);
    assert_int_equal(c.phase_ms, 1230); /* as given */
    assert_true(c.scen->station->lon_deg == -30.0 && c.scen->station->half_width_deg == 0.1 &&
                c.scen->station->ecc_max == 0.001); /* its own box */
    cfg_free(&c);
    assert_int_equal(cfg_load_member(&c, DIR, "fleet", 3, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "no #3"));
    /* Without a fleet: one spacecraft, named after the scenario. */
    put(DIR "/scenarios/one.yaml", good_scenario);
    assert_int_equal(cfg_fleet_size(DIR, "one", err, sizeof(err)), 1);
    assert_int_equal(cfg_load(&c, DIR, "one", err, sizeof(err)), 0);
    assert_string_equal(c.sc_name, "s");
    cfg_free(&c);
}

/* One broken scenario: its text and what the error must say. */
struct bad_case {
    const char *text;
    const char *expect[3];
};

static void test_bad_scenarios(void **st)
{
    (void)st;
    const struct bad_case cases[] = {
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nspeed: fast\n",
         {"bad.yaml:4:", "speed", "'fast'"}},
        {"name: s\nspacecraft: sc1\nepoch: yesterday\n", {"bad.yaml:3:", "epoch", "ISO 8601"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nseed: many\n",
         {"bad.yaml:4:", "seed", "Invalid"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nsped: \"2\"\n",
         {"bad.yaml:", "sped", NULL}},
        {"name: s\nepoch: 2027-03-15T00:00:00Z\n", {"bad.yaml", "spacecraft", NULL}},
        {"name: s\nspacecraft: nowhere\nepoch: 2027-03-15T00:00:00Z\n",
         {"bad.yaml:2:", "no spacecraft 'nowhere'", NULL}},
        {"name: s\nspacecraft: ../sc1\nepoch: 2027-03-15T00:00:00Z\n",
         {"bad.yaml:2:", "spacecraft name", NULL}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nnetwork:\n  tm: 5101\n",
         {"bad.yaml:5:", "network.tm", "HOST:PORT"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nnetwork:\n  tc: not_a_host:5102\n",
         {"bad.yaml:5:", "network.tc", "'not_a_host' is not an address"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nut1_utc: 2.5\n",
         {"bad.yaml:4:", "ut1_utc", "0.9"}},
        {"name: s\nspacecraft: sc2\nepoch: 2027-03-15T00:00:00Z\n",
         {"sc2/spacecraft.yaml:3:", "models[0]", "warpdrive"}},
        {"name: [s\nspacecraft: sc1\n", {"bad.yaml", NULL, NULL}},
        /* Fleets (docs/fleet.md). */
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: A\n"
         "  - name: A\n",
         {"bad.yaml:6:", "fleet[1].name", "names fleet[0] already"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: \"A:B\"\n",
         {"bad.yaml:5:", "fleet[0].name", "letters, digits"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: A\n"
         "    tm: 5101\n",
         {"bad.yaml:6:", "fleet[0].tm", "HOST:PORT"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: A\n"
         "    sead: 2\n",
         {"bad.yaml:", "sead", NULL}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: A\n"
         "    spacecraft: nowhere\n",
         {"bad.yaml:6:", "fleet[0].spacecraft", "no spacecraft 'nowhere'"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: A\n"
         "    phase_ms: 15\n",
         {"bad.yaml:6:", "fleet[0].phase_ms", "whole number of 10 ms ticks"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: A\n"
         "    phase_ms: 60000\n",
         {"bad.yaml:6:", "fleet[0].phase_ms", "0 to 59990"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet:\n  - name: A\n"
         "    station: {lon_deg: 10, half_width_deg: 0, inc_max_deg: 0.05, ecc_max: 0.0005}\n",
         {"bad.yaml:6:", "fleet[0].station.half_width_deg", "above 0"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nstation:\n  lon_deg: 400\n"
         "  half_width_deg: 0.05\n  inc_max_deg: 0.05\n  ecc_max: 0.0005\n",
         {"bad.yaml:5:", "station.lon_deg", "-180 to 360"}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nstation:\n  lon_deg: 10\n",
         {"bad.yaml:5:", "Missing required mapping field: half_width_deg", NULL}},
        {"name: s\nspacecraft: sc1\nepoch: 2027-03-15T00:00:00Z\nfleet: []\n",
         {"bad.yaml:4:", "Insufficient entries", NULL}},
        {"", {"bad.yaml:1:", "empty", NULL}},
        {"# only a comment\n", {"bad.yaml:1:", "empty", NULL}},
    };
    for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        put(DIR "/scenarios/bad.yaml", cases[i].text);
        struct cfg c;
        char err[800] = "";
        if (cfg_load(&c, DIR, "bad", err, sizeof(err)) == 0) {
            cfg_free(&c);
            fail_msg("case %zu loaded but should not have", i);
        }
        for (int k = 0; k < 3 && cases[i].expect[k] != NULL; k++)
            if (strstr(err, cases[i].expect[k]) == NULL)
                fail_msg("case %zu: error '%s' lacks '%s'", i, err, cases[i].expect[k]);
    }
}

static void test_parsers(void **st)
{
    (void)st;
    char host[64];
    uint16_t port;
    assert_int_equal(cfg_parse_addr("127.0.0.1:5100", host, sizeof(host), &port), 0);
    assert_string_equal(host, "127.0.0.1");
    assert_int_equal(port, 5100);
    assert_int_equal(cfg_parse_addr("localhost:0", host, sizeof(host), &port), 0);
    assert_int_equal(cfg_parse_addr("5100", host, sizeof(host), &port), -1);
    assert_int_equal(cfg_parse_addr("h:70000", host, sizeof(host), &port), -1);
    assert_int_equal(cfg_parse_addr("h:12x", host, sizeof(host), &port), -1);
    double s;
    assert_int_equal(cfg_parse_speed("max", &s), 0);
    assert_near(s, 0, 0);
    assert_int_equal(cfg_parse_speed("0.1", &s), 0);
    assert_int_equal(cfg_parse_speed("100", &s), 0);
    assert_int_equal(cfg_parse_speed("0.05", &s), -1);
    assert_int_equal(cfg_parse_speed("101", &s), -1);
    assert_int_equal(cfg_parse_speed("nan", &s), -1);
    assert_int_equal(cfg_parse_speed("2x", &s), -1);
}

/* --data-dir wins over $ARTSS_DATA_DIR, which wins over the data/ beside the program; an empty
 * variable counts as unset; with none of them, the error names where it looked and what to give. */
static void test_data_dir_lookup(void **st)
{
    (void)st;
    char buf[CFG_PATH_MAX], err[1200], saved[CFG_PATH_MAX];
    snprintf(saved, sizeof(saved), "%s", getenv("ARTSS_DATA_DIR"));
    setenv("ARTSS_DATA_DIR", "/from/env", 1);
    assert_string_equal(paths_data_dir("/from/flag", buf, sizeof(buf), err, sizeof(err)),
                        "/from/flag");
    assert_string_equal(paths_data_dir(NULL, buf, sizeof(buf), err, sizeof(err)), "/from/env");

    /* Nothing beside this test program yet: a clear refusal. */
    setenv("ARTSS_DATA_DIR", "", 1);
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
    assert_true(n > 0);
    exe[n] = '\0';
    *strrchr(exe, '/') = '\0';
    char beside[PATH_MAX + 8];
    snprintf(beside, sizeof(beside), "%s/data", exe);
    rmdir(beside);
    assert_null(paths_data_dir(NULL, buf, sizeof(buf), err, sizeof(err)));
    assert_non_null(strstr(err, beside));
    assert_non_null(strstr(err, "--data-dir DIR"));
    assert_non_null(strstr(err, "$ARTSS_DATA_DIR"));

    /* data/ beside the program (as in the build tree) is found, as an absolute path. */
    assert_int_equal(mkdir(beside, 0755), 0);
    unsetenv("ARTSS_DATA_DIR");
    assert_string_equal(paths_data_dir(NULL, buf, sizeof(buf), err, sizeof(err)), beside);
    /* A path that does not fit is refused rather than cut. */
    assert_null(paths_data_dir(NULL, buf, 8, err, sizeof(err)));
    rmdir(beside);
    assert_null(paths_web_dir(NULL, buf, sizeof(buf), err, sizeof(err)));
    assert_non_null(strstr(err, "--web-dir DIR"));
    setenv("ARTSS_DATA_DIR", saved, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_default), cmocka_unit_test(test_good_and_path),
        cmocka_unit_test(test_bad_scenarios),   cmocka_unit_test(test_parsers),
        cmocka_unit_test(test_data_dir_lookup), cmocka_unit_test(test_fleet_members),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}

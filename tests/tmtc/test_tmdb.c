/* Unit tests of the TM and TC database loaders: the shipped databases load and cross-check, and
 * broken copies are refused with the file, the line and the reason. */
#include "testutil.h"

#include <string.h>

#include "tmtc/tc.h"
#include "tmtc/tcdb.h"
#include "tmtc/tm_calib.h"
#include "tmtc/tmdb.h"

static struct tmdb *tm_db;
static struct tcdb *tc_db;

static int setup(void **st)
{
    (void)st;
    tm_db = calloc(1, sizeof(*tm_db));
    tc_db = calloc(1, sizeof(*tc_db));
    return tm_db && tc_db ? 0 : -1;
}

static int teardown(void **st)
{
    (void)st;
    free(tm_db);
    free(tc_db);
    return 0;
}

static const char *write_file(const char *name, const char *text)
{
    FILE *f = fopen(name, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return name;
}

static void shipped_path(char *buf, size_t n, const char *file)
{
    const char *d = getenv("ARTSS_DATA_DIR");
    assert_non_null(d);
    snprintf(buf, n, "%s/spacecraft/artss-geo/%s", d, file);
}

/* Every pool entry the shipped tm.yaml names, as the models and the TM/TC code define them. */
static bool have_shipped(void *ctx, const char *name)
{
    (void)ctx;
    return strncmp(name, "FDM.", 4) == 0 || strncmp(name, "TC.", 3) == 0 ||
           strncmp(name, "TM.", 3) == 0 || strcmp(name, "SIM.TIME") == 0 ||
           strncmp(name, "LINK.", 5) == 0 || strncmp(name, "EPS.", 4) == 0 ||
           strncmp(name, "THM.", 4) == 0 || strncmp(name, "TCRS.", 5) == 0 ||
           strncmp(name, "PLD.", 4) == 0 ||
           /* AOCS unit models */
           strncmp(name, "ESA.", 4) == 0 || strncmp(name, "RMA.", 4) == 0 ||
           strncmp(name, "ACE.", 4) == 0 || strncmp(name, "RYT.", 4) == 0 ||
           strncmp(name, "MWA.", 4) == 0 || strncmp(name, "CPS.", 4) == 0 ||
           /* transfer-orbit sensors, control and the AKM */
           strncmp(name, "SSA.", 4) == 0 || strncmp(name, "HSA.", 4) == 0 ||
           strncmp(name, "TOC.", 4) == 0 || strncmp(name, "AKM.", 4) == 0;
}

static void test_shipped_load(void **st)
{
    (void)st;
    char p[1024], err[512] = "";
    shipped_path(p, sizeof(p), "tm.yaml");
    int rc = tmdb_load(p, tm_db, err, sizeof(err));
    if (rc != 0)
        fail_msg("%s", err);
    assert_true(tm_db->nparams >= 40);
    assert_string_equal(tm_db->spacecraft, "artss-geo");
    assert_int_equal(tmdb_check_sources(tm_db, have_shipped, NULL, err, sizeof(err)), 0);
    shipped_path(p, sizeof(p), "tc.yaml");
    rc = tcdb_load(p, tc_db, err, sizeof(err));
    if (rc != 0)
        fail_msg("%s", err);
    assert_int_equal(tc_db->apid, 16);
    assert_int_equal(tcdb_check_tm(tc_db, tm_db, err, sizeof(err)), 0);
    int arm = tcdb_find(tc_db, "TC_ARM");
    assert_true(arm >= 0);
    assert_string_equal(tc_db->c[arm].handler, "arm");
    /* TC_LAST_REJECT names every reject code of the decoder, by the same number. */
    int lr = tmdb_find(tm_db, "TC_LAST_REJECT");
    assert_true(lr >= 0);
    for (int r = 0; r < TC_REJ_COUNT; r++)
        if (tm_calib_state(&tm_db->p[lr].cal, r) == NULL)
            fail_msg("reject code %d (%s) has no state in TC_LAST_REJECT", r,
                     tc_reject_name((enum tc_reject)r));
    int k = tmdb_find(tm_db, "FDM_SMA");
    assert_true(k >= 0);
    assert_false(tm_db->p[k].prime);
    assert_int_equal(tm_db->p[k].frames,
                     (1u << 1) | (1u << 6) | (1u << 11) | (1u << 16) | (1u << 21));
}

/* The pool check runs against a pool the test fills: one entry missing is reported with the
 * line of the parameter's source. */
static void test_pool_check(void **st)
{
    (void)st;
    char p[1024], err[512] = "";
    shipped_path(p, sizeof(p), "tm.yaml");
    assert_int_equal(tmdb_load(p, tm_db, err, sizeof(err)), 0);
    struct pool *pool = calloc(1, sizeof(*pool));
    assert_non_null(pool);
    for (int i = 0; i < tm_db->nparams; i++)
        if (strcmp(tm_db->p[i].source, "FDM.ROLL") != 0)
            assert_true(pool_define(pool, tm_db->p[i].source, "", "test", err, sizeof(err)) >= 0);
    assert_int_equal(tmdb_check_pool(tm_db, pool, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "'FDM.ROLL'"));
    assert_non_null(strstr(err, "not an entry of the data pool"));
    char want[64];
    snprintf(want, sizeof(want), ":%d:", 0);
    assert_null(strstr(err, want)); /* a real line number, not 0 */
    assert_true(pool_define(pool, "FDM.ROLL", "deg", "test", err, sizeof(err)) >= 0);
    assert_int_equal(tmdb_check_pool(tm_db, pool, err, sizeof(err)), 0);
    free(pool);
}

/* A valid two-parameter base; each broken variant changes one thing. Line numbers are counted
 * in these texts (line 1 is "spacecraft:"). */
#define TM_HEAD "spacecraft: t\nparameters:\n"
#define P_A                                                                                        \
    "  - name: A\n"                     /* 3 */                                                    \
    "    source: X.A\n"                 /* 4 */                                                    \
    "    word: 6\n"                     /* 5 */                                                    \
    "    bits: 16\n"                    /* 6 */                                                    \
    "    type: unsigned\n"              /* 7 */                                                    \
    "    calibration: {poly: [0, 1]}\n" /* 8 */

static void expect_tm_error(const char *text, int line, const char *what)
{
    char err[512] = "", want[64];
    const char *path = write_file("test_tmdb_bad.yaml", text);
    assert_int_equal(tmdb_load(path, tm_db, err, sizeof(err)), -1);
    snprintf(want, sizeof(want), "test_tmdb_bad.yaml:%d:", line);
    if (strstr(err, want) == NULL || strstr(err, what) == NULL)
        fail_msg("expected '%s' and '%s' in: %s", want, what, err);
    assert_int_equal(tm_db->nparams, 0);
}

static void test_tm_broken(void **st)
{
    (void)st;
    char err[512];
    assert_int_equal(
        tmdb_load(write_file("test_tmdb_ok.yaml", TM_HEAD P_A), tm_db, err, sizeof(err)), 0);
    /* Overlap: B starts inside A's second word. */
    expect_tm_error(TM_HEAD P_A "  - name: B\n"     /* 9 */
                                "    source: X.B\n" /* 10 */
                                "    word: 7\n"     /* 11 */
                                "    bit: 4\n"      /* 12 */
                                "    bits: 8\n"
                                "    type: unsigned\n"
                                "    calibration: {poly: [0, 1]}\n",
                    11, "overlaps 'A' (line 3) in minor frame 0 at word 7 bit 4");
    /* Subcommutated parameters sharing words in different minor frames do not overlap... */
    const char *shared = TM_HEAD "  - name: A\n    source: X.A\n    word: 6\n    bits: 8\n"
                                 "    type: unsigned\n    commutation: {every: 2, start: 0}\n"
                                 "    calibration: {poly: [0, 1]}\n"
                                 "  - name: B\n    source: X.B\n    word: 6\n    bits: 8\n"
                                 "    type: unsigned\n    commutation: {frames: [1, 3, 5]}\n"
                                 "    calibration: {poly: [0, 1]}\n";
    assert_int_equal(tmdb_load(write_file("test_tmdb_ok.yaml", shared), tm_db, err, sizeof(err)),
                     0);
    /* ...but do when one frame carries both (frame 4: every 2 from 0, and the list). */
    expect_tm_error(TM_HEAD "  - name: A\n    source: X.A\n    word: 6\n    bits: 8\n"
                            "    type: unsigned\n    commutation: {every: 2, start: 0}\n"
                            "    calibration: {poly: [0, 1]}\n"
                            "  - name: B\n    source: X.B\n    word: 6\n    bits: 8\n"
                            "    type: unsigned\n    commutation: {frames: [1, 4]}\n"
                            "    calibration: {poly: [0, 1]}\n",
                    12, "in minor frame 4");
    /* Duplicate name. */
    expect_tm_error(TM_HEAD P_A "  - name: A\n    source: X.B\n    word: 9\n    bits: 8\n"
                                "    type: unsigned\n    calibration: {poly: [0, 1]}\n",
                    9, "duplicate name 'A' (first at line 3)");
    /* Missing calibration: reported at the parameter. */
    expect_tm_error(TM_HEAD P_A "  - name: B\n    source: X.B\n    word: 9\n    bits: 8\n"
                                "    type: unsigned\n",
                    9, "calibration: missing");
    /* Non-monotonic calibrations: a table and a polynomial with a turning point. */
    expect_tm_error(TM_HEAD P_A "  - name: B\n    source: X.B\n    word: 9\n    bits: 8\n"
                                "    type: unsigned\n    calibration:\n      table:\n"
                                "        - {raw: 0, eng: 0}\n"   /* 16 */
                                "        - {raw: 100, eng: 5}\n" /* 17 */
                                "        - {raw: 50, eng: 9}\n", /* 18 */
                    18, "increase strictly in raw");
    expect_tm_error(TM_HEAD P_A "  - name: B\n    source: X.B\n    word: 9\n    bits: 8\n"
                                "    type: unsigned\n"
                                "    calibration: {poly: [0, 10, -0.1]}\n", /* 14 */
                    14, "not strictly monotonic");
    /* Limits out of order. */
    expect_tm_error(TM_HEAD P_A "    limits: {soft: [-1, 1], hard: [-0.5, 5]}\n", 9,
                    "must enclose the soft limits");
    expect_tm_error(TM_HEAD P_A "    limits: {soft: [2, 1]}\n", 9, "low must be below high");
    /* A limit context names another parameter (line 11: the comparison's param), takes one of
     * six operators, and needs limits to apply. */
    const char *ctx_b = "  - name: B\n    source: X.B\n    word: 9\n    bits: 8\n" /* 12-15 */
                        "    type: unsigned\n    calibration: {poly: [0, 1]}\n";
    expect_tm_error(TM_HEAD P_A "    limits:\n      soft: [-1, 1]\n      when:\n" /* 9-11 */
                                "        - {param: C, op: \"==\", value: 1}\n",   /* 12 */
                    12, "'C' is not a parameter of this database");
    expect_tm_error(TM_HEAD P_A "    limits:\n      soft: [-1, 1]\n      when:\n"
                                "        - {param: A, op: \"==\", value: 1}\n",
                    12, "cannot be its own limits' context");
    expect_tm_error(TM_HEAD P_A "    limits:\n      soft: [-1, 1]\n      when:\n"
                                "        - {param: B, op: \"=<\", value: 1}\n",
                    12, "op");
    expect_tm_error(TM_HEAD P_A
                    "    limits:\n      when:\n        - {param: B, op: \"==\", value: 1}\n",
                    10, "a context without soft or hard limits");
    char ok[1024];
    snprintf(ok, sizeof(ok),
             "%s%s    limits:\n      soft: [-1, 1]\n      when:\n"
             "        - {param: B, op: \">=\", value: 2}\n%s",
             TM_HEAD, P_A, ctx_b);
    assert_int_equal(tmdb_load(write_file("test_tmdb_ok.yaml", ok), tm_db, err, sizeof(err)), 0);
    assert_int_equal(tm_db->p[0].lim.nwhen, 1);
    assert_int_equal(tm_db->p[0].lim.when[0].param, 1);
    assert_int_equal(tm_db->p[0].lim.when[0].op, TM_CMP_GE);
    /* Positions over the header words and past the end of the frame. */
    expect_tm_error(TM_HEAD "  - name: A\n    source: X.A\n    word: 4\n    bits: 8\n"
                            "    type: unsigned\n    calibration: {poly: [0, 1]}\n",
                    5, "is a header word");
    expect_tm_error(TM_HEAD "  - name: A\n    source: X.A\n    word: 254\n    bits: 24\n"
                            "    type: unsigned\n    calibration: {poly: [0, 1]}\n",
                    5, "run past the end");
    expect_tm_error(TM_HEAD "  - name: A\n    source: X.A\n    word: 300\n    bits: 8\n"
                            "    type: unsigned\n    calibration: {poly: [0, 1]}\n",
                    5, "outside the frame");
    /* Schema errors come from libcyaml with its line: a string where a number belongs, and an
     * unknown raw type. */
    expect_tm_error(TM_HEAD "  - name: A\n    source: X.A\n    word: six\n    bits: 8\n"
                            "    type: unsigned\n    calibration: {poly: [0, 1]}\n",
                    5, "word");
    expect_tm_error(TM_HEAD "  - name: A\n    source: X.A\n    word: 6\n    bits: 8\n"
                            "    type: unsinged\n    calibration: {poly: [0, 1]}\n",
                    7, "type");
    /* An empty file (libcyaml accepts it and returns no data; found by fuzz_db_load). */
    expect_tm_error("", 1, "the file is empty");
    expect_tm_error("# only a comment\n", 1, "the file is empty");
    /* A misspelt key: the line of the key itself, not of its mapping. */
    expect_tm_error(TM_HEAD "  - name: A\n    source: X.A\n    word: 6\n    bitz: 8\n"
                            "    type: unsigned\n    calibration: {poly: [0, 1]}\n",
                    6, "bitz: not a field here");
    /* A bad subcommutation. */
    expect_tm_error(TM_HEAD P_A "    commutation: {every: 5, start: 7}\n", 9, "0 <= start < every");
}

#define TC_HEAD "spacecraft: t\napid: 16\ncommands:\n"
#define C_NOOP                                                                                     \
    "  - mnemonic: NOOP\n" /* 4 */                                                                 \
    "    opcode: 1\n"      /* 5 */                                                                 \
    "    target: tmtc\n"   /* 6 */                                                                 \
    "    handler: noop\n"  /* 7 */

static void expect_tc_error(const char *text, int line, const char *what)
{
    char err[512] = "", want[64];
    const char *path = write_file("test_tcdb_bad.yaml", text);
    assert_int_equal(tcdb_load(path, tc_db, err, sizeof(err)), -1);
    snprintf(want, sizeof(want), "test_tcdb_bad.yaml:%d:", line);
    if (strstr(err, want) == NULL || strstr(err, what) == NULL)
        fail_msg("expected '%s' and '%s' in: %s", want, what, err);
}

/* Unknown pool entry, with the exact line: B's source is line 10 of this text. */
static void test_unknown_source(void **st)
{
    (void)st;
    char err[512] = "";
    const char *path = write_file("test_tmdb_src.yaml",
                                  TM_HEAD P_A "  - name: B\n"        /* 9 */
                                              "    source: X.NOPE\n" /* 10 */
                                              "    word: 9\n    bits: 8\n    type: unsigned\n"
                                              "    calibration: {poly: [0, 1]}\n");
    assert_int_equal(tmdb_load(path, tm_db, err, sizeof(err)), 0);
    struct pool *pool = calloc(1, sizeof(*pool));
    assert_non_null(pool);
    assert_true(pool_define(pool, "X.A", "", "test", err, sizeof(err)) >= 0);
    assert_int_equal(tmdb_check_pool(tm_db, pool, err, sizeof(err)), -1);
    if (strstr(err, "test_tmdb_src.yaml:10: parameters[1].source: 'X.NOPE' (for B)") == NULL)
        fail_msg("%s", err);
    free(pool);
}

static bool have_handler(void *ctx, const char *target, const char *handler)
{
    (void)ctx;
    return strcmp(target, "aocs") == 0 && strcmp(handler, "set_angle") == 0;
}

static void test_tc_broken(void **st)
{
    (void)st;
    char err[512];
    assert_int_equal(
        tcdb_load(write_file("test_tcdb_ok.yaml", TC_HEAD C_NOOP), tc_db, err, sizeof(err)), 0);
    expect_tc_error(TC_HEAD C_NOOP "  - mnemonic: OTHER\n" /* 8 */
                                   "    opcode: 1\n"       /* 9 */
                                   "    target: tmtc\n    handler: noop\n",
                    9, "duplicate opcode 0x0001: already NOOP (line 4)");
    expect_tc_error(TC_HEAD C_NOOP "  - mnemonic: NOOP\n    opcode: 2\n"
                                   "    target: tmtc\n    handler: noop\n",
                    8, "duplicate mnemonic 'NOOP'");
    expect_tc_error(TC_HEAD C_NOOP "    critical: true\n", 4, "arm window");
    expect_tc_error(TC_HEAD "  - mnemonic: X\n    opcode: 3\n    target: tmtc\n"
                            "    handler: fly\n",
                    7, "not a handler of target tmtc");
    expect_tc_error(TC_HEAD C_NOOP "    data: {range: [5, 1]}\n", 8, "need finite min <= max");
    expect_tc_error(TC_HEAD C_NOOP "    data: {range: [0, 10], poly: [0, 0]}\n", 8, "c1 != 0");
    expect_tc_error(TC_HEAD "  - mnemonic: X\n    opcode: 70000\n    target: m\n"
                            "    handler: h\n",
                    5, "opcode is 1 to 65535");
    expect_tc_error(TC_HEAD C_NOOP "    critical: maybe\n", 8, "critical");
    expect_tc_error("", 1, "the file is empty");
    /* Model handlers are checked against the registry through a callback. */
    assert_int_equal(tcdb_load(write_file("test_tcdb_ok.yaml",
                                          TC_HEAD C_NOOP "  - mnemonic: SET\n    opcode: 9\n"
                                                         "    target: aocs\n"
                                                         "    handler: set_angle\n"
                                                         "  - mnemonic: FLY\n" /* 12 */
                                                         "    opcode: 10\n"
                                                         "    target: aocs\n"
                                                         "    handler: fly\n"), /* 15 */
                               tc_db, err, sizeof(err)),
                     0);
    assert_int_equal(tcdb_check_handlers(tc_db, have_handler, NULL, err, sizeof(err)), -1);
    if (strstr(err, "test_tcdb_ok.yaml:15: commands[2].handler: model 'aocs' has no command "
                    "handler 'fly'") == NULL)
        fail_msg("%s", err);
    /* Verification against the TM database. */
    assert_int_equal(
        tmdb_load(write_file("test_tmdb_ok.yaml", TM_HEAD P_A), tm_db, err, sizeof(err)), 0);
    assert_int_equal(tcdb_load(write_file("test_tcdb_ok.yaml",
                                          TC_HEAD C_NOOP "    verify: {param: B, expect: 1}\n"),
                               tc_db, err, sizeof(err)),
                     0);
    assert_int_equal(tcdb_check_tm(tc_db, tm_db, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "test_tcdb_ok.yaml:8:"));
    assert_non_null(strstr(err, "'B' is not a parameter"));
    assert_int_equal(tcdb_load(write_file("test_tcdb_ok.yaml",
                                          TC_HEAD C_NOOP "    verify: {param: A, expect: ON}\n"),
                               tc_db, err, sizeof(err)),
                     0);
    assert_int_equal(tcdb_check_tm(tc_db, tm_db, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "'ON' is not a state of A"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_load), cmocka_unit_test(test_pool_check),
        cmocka_unit_test(test_tm_broken),    cmocka_unit_test(test_unknown_source),
        cmocka_unit_test(test_tc_broken),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}

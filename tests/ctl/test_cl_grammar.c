/* Unit tests of the grammar table and what is built from it: every row is consistent (synopsis
 * shows every argument and option, every verb has one row, instructor marks as specified), help
 * texts and suggestions, tab completion, and the reference manual: every command word must be a
 * heading of docs/control-language.md so the two cannot drift apart. */
#include "testutil.h"

#include <string.h>

#include "ctl/cl.h"

static void test_table_consistent(void **st)
{
    (void)st;
    int n;
    const struct cl_verbspec *g = cl_grammar(&n);
    assert_int_equal(n, CL_NVERBS);
    bool seen[CL_NVERBS] = {false};
    for (int i = 0; i < n; i++) {
        const struct cl_verbspec *v = &g[i];
        assert_true(v->verb >= 0 && v->verb < CL_NVERBS);
        if (seen[v->verb])
            fail_msg("verb %d has two rows", v->verb);
        seen[v->verb] = true;
        assert_ptr_equal(cl_lookup(v->word), v);
        assert_string_equal(cl_verb_word(v->verb), v->word);
        /* The synopsis starts with the word and names every argument and option. */
        size_t wl = strlen(v->word);
        if (strncmp(v->synopsis, v->word, wl) != 0 || (v->synopsis[wl] && v->synopsis[wl] != ' '))
            fail_msg("%s: synopsis '%s' does not start with the word", v->word, v->synopsis);
        for (int a = 0; a < v->nargs; a++) {
            if (strstr(v->synopsis, v->args[a].name) == NULL)
                fail_msg("%s: synopsis lacks %s", v->word, v->args[a].name);
            if ((v->args[a].flags & CL_REPEAT) && a != v->nargs - 1)
                fail_msg("%s: only the last argument may repeat", v->word);
        }
        for (int o = 0; o < v->nopts; o++) {
            char opt[40];
            snprintf(opt, sizeof(opt), "--%s", v->opts[o].name);
            if (strstr(v->synopsis, opt) == NULL)
                fail_msg("%s: synopsis lacks %s", v->word, opt);
            assert_true(strlen(v->opts[o].name) < sizeof(((struct cl_opt *)0)->name));
        }
        assert_true(v->nargs <= CL_SPEC_ARGS && v->nopts <= CL_SPEC_OPTS);
        assert_true(strlen(v->summary) > 10 && strlen(v->help) > strlen(v->summary));
    }
    for (int i = 0; i < CL_NVERBS; i++)
        assert_true(seen[i]);
    assert_null(cl_lookup("nosuch"));
    assert_ptr_equal(cl_lookup("PaUsE"), cl_lookup("pause"));
}

static void test_instructor_marks(void **st)
{
    (void)st;
    /* Telecommands (tc) are the operator's; dwell forces the formatter's mode: instructor. */
    const char *instructor[] = {"init",     "start", "pause",   "continue", "speed",
                                "shutdown", "set",   "release", "dwell",    "event",
                                "anomaly",  "save",  "restore", "record"};
    int n;
    const struct cl_verbspec *g = cl_grammar(&n);
    for (int i = 0; i < n; i++) {
        bool want = false;
        for (size_t k = 0; k < sizeof(instructor) / sizeof(instructor[0]); k++)
            want = want || strcmp(g[i].word, instructor[k]) == 0;
        if (g[i].instructor != want)
            fail_msg("%s: instructor is %d, expected %d", g[i].word, g[i].instructor, want);
    }
}

static void test_help_text(void **st)
{
    (void)st;
    char buf[2048];
    const struct cl_verbspec *w = cl_lookup("watch");
    int n = cl_help_text(w, buf, sizeof(buf));
    assert_int_equal(n, (int)strlen(buf));
    assert_non_null(strstr(buf, "usage: watch NAME... [--every SECONDS]\n"));
    assert_non_null(strstr(buf, "\n--every SECONDS: a number from 0.1 to 3600"));
    assert_null(strstr(buf, "instructor"));
    n = cl_help_text(cl_lookup("speed"), buf, sizeof(buf));
    assert_non_null(strstr(buf, "(instructor command)"));
    n = cl_help_index_line(cl_lookup("log"), buf, sizeof(buf));
    assert_string_equal(buf, "log [--last N] [--severity S]    show the latest event-log entries");
    assert_int_equal(n, (int)strlen(buf));
    /* Cut output still reports the full length, like snprintf. */
    char small[16];
    int m = cl_help_text(w, small, sizeof(small));
    assert_int_equal(m, cl_help_text(w, buf, sizeof(buf)));
    assert_int_equal(strlen(small), sizeof(small) - 1);
}

static void test_suggest(void **st)
{
    (void)st;
    assert_string_equal(cl_suggest_verb("pasue"), "pause");   /* swap */
    assert_string_equal(cl_suggest_verb("statsu"), "status"); /* swap at the end */
    assert_string_equal(cl_suggest_verb("sped"), "speed");    /* deletion */
    assert_string_equal(cl_suggest_verb("wacth"), "watch");
    assert_string_equal(cl_suggest_verb("relase"), "release");
    assert_string_equal(cl_suggest_verb("HLEP"), "help");   /* case ignored */
    assert_string_equal(cl_suggest_verb("unw"), "unwatch"); /* unique prefix */
    assert_null(cl_suggest_verb("xyzzy"));
    assert_null(cl_suggest_verb("go"));
    assert_null(cl_suggest_verb(""));
    assert_null(cl_suggest_verb("averyveryveryverylongwordthatisnotacommandatall"));
}

/* All candidates for LINE completed at its end, joined by blanks. */
static const char *complete_all(const char *line, enum cl_comp_kind want_kind, char *out)
{
    static const char *const names[] = {"AOCS.ESA.ROLL", "AOCS.ESA.PITCH", "EPS.BAT.V"};
    struct cl_comp c = cl_complete_context(line, strlen(line));
    if (c.kind != want_kind)
        fail_msg("'%s': completion kind %d, expected %d", line, c.kind, want_kind);
    const char *prefix = line + c.start;
    out[0] = '\0';
    int state = 0;
    const char *m;
    while ((m = cl_complete_next(&c, prefix, &state, names, 3)) != NULL)
        snprintf(out + strlen(out), 512 - strlen(out), "%s%s", out[0] ? " " : "", m);
    return out;
}

static void test_complete(void **st)
{
    (void)st;
    char out[512]; /* complete_all's result */
    assert_string_equal(complete_all("", CL_COMP_VERB, out),
                        "status init start pause continue speed shutdown list get watch unwatch "
                        "set release log help tc dwell event anomaly save restore record sc");
    assert_string_equal(complete_all("st", CL_COMP_VERB, out), "status start");
    assert_string_equal(complete_all("  ST", CL_COMP_VERB, out), "status start");
    assert_string_equal(complete_all("get ", CL_COMP_NAME, out),
                        "AOCS.ESA.ROLL AOCS.ESA.PITCH EPS.BAT.V");
    assert_string_equal(complete_all("get EPS.BAT.V aocs.esa.r", CL_COMP_NAME, out),
                        "AOCS.ESA.ROLL");
    assert_string_equal(complete_all("list AO", CL_COMP_NAME, out), "AOCS.ESA.ROLL AOCS.ESA.PITCH");
    assert_string_equal(complete_all("watch A --", CL_COMP_OPTION, out), "--every");
    assert_string_equal(complete_all("log --", CL_COMP_OPTION, out), "--last --severity");
    assert_string_equal(complete_all("log --s", CL_COMP_OPTION, out), "--severity");
    assert_string_equal(complete_all("log --severity ", CL_COMP_SEVERITY, out),
                        "debug info warning error");
    assert_string_equal(complete_all("log --last 5 --severity w", CL_COMP_SEVERITY, out),
                        "warning");
    assert_string_equal(complete_all("log --last ", CL_COMP_NONE, out), "");
    assert_string_equal(complete_all("speed m", CL_COMP_SPEED, out), "max");
    assert_string_equal(complete_all("help pa", CL_COMP_VERB, out), "pause");
    assert_string_equal(complete_all("set EPS.BAT.V ", CL_COMP_NONE, out), ""); /* a number */
    assert_string_equal(complete_all("set ", CL_COMP_NAME, out),
                        "AOCS.ESA.ROLL AOCS.ESA.PITCH EPS.BAT.V");
    /* After an option and its value, positional counting goes on. */
    assert_string_equal(complete_all("watch --every 2 E", CL_COMP_NAME, out), "EPS.BAT.V");
    assert_string_equal(complete_all("status ", CL_COMP_NONE, out), "");
    assert_string_equal(complete_all("nosuch ", CL_COMP_NONE, out), "");
    assert_string_equal(complete_all("init \"my sc", CL_COMP_NONE, out), "");
    assert_string_equal(complete_all("get A # B", CL_COMP_NONE, out), "");
    /* Completion in the middle of a line looks only at what is before the cursor. */
    struct cl_comp c = cl_complete_context("get AO EPS.BAT.V", 6);
    assert_int_equal(c.kind, CL_COMP_NAME);
    assert_int_equal(c.start, 4);
}

static void test_docs_have_every_word(void **st)
{
    (void)st;
    FILE *f = fopen(DOCS_PATH, "r");
    if (f == NULL)
        fail_msg("cannot open %s", DOCS_PATH);
    size_t cap = 200000;
    char *doc = malloc(cap);
    assert_non_null(doc);
    size_t n = fread(doc, 1, cap - 1, f);
    fclose(f);
    doc[n] = '\0';
    int count;
    const struct cl_verbspec *g = cl_grammar(&count);
    for (int i = 0; i < count; i++) {
        /* A heading "### word" whose next line is the synopsis in a code span. */
        char heading[128];
        snprintf(heading, sizeof(heading), "\n### %s\n", g[i].word);
        const char *h = strstr(doc, heading);
        if (h == NULL)
            fail_msg("docs/control-language.md has no heading '### %s'", g[i].word);
        char synopsis[160];
        snprintf(synopsis, sizeof(synopsis), "`%s`", g[i].synopsis);
        const char *next = strstr(h + 1, "\n### ");
        const char *s = strstr(h, synopsis);
        if (s == NULL || (next != NULL && s > next))
            fail_msg("docs: section '%s' does not show the synopsis %s", g[i].word, synopsis);
        for (int o = 0; o < g[i].nopts; o++) {
            char opt[40];
            snprintf(opt, sizeof(opt), "--%s", g[i].opts[o].name);
            const char *p = strstr(h, opt);
            if (p == NULL || (next != NULL && p > next))
                fail_msg("docs: section '%s' does not describe %s", g[i].word, opt);
        }
    }
    free(doc);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_consistent), cmocka_unit_test(test_instructor_marks),
        cmocka_unit_test(test_help_text),        cmocka_unit_test(test_suggest),
        cmocka_unit_test(test_complete),         cmocka_unit_test(test_docs_have_every_word),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

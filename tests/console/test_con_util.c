/* The console server's pure parts: JSON strings, cookie and form parsing, the failed-login rate
 * limiter and the session table. */
#include "testutil.h"

#include <string.h>

#include "console/con_internal.h"
#include "console/con_util.h"

static void json_is(const char *in, const char *want)
{
    struct strbuf b;
    sb_init(&b);
    con_json_str(&b, in);
    sb_add(&b, "", 1);
    assert_string_equal(b.p, want);
    sb_free(&b);
}

static void test_json(void **st)
{
    (void)st;
    json_is("plain", "\"plain\"");
    json_is("a\"b\\c", "\"a\\\"b\\\\c\"");
    json_is("line\nnext\ttab\x01", "\"line\\nnext\\u0009tab\\u0001\"");
    json_is("grad \xc2\xb0", "\"grad \xc2\xb0\""); /* UTF-8 passes through */
    struct strbuf b;
    sb_init(&b);
    con_json_num(&b, 1.5);
    sb_add(&b, " ", 1);
    con_json_num(&b, NAN);
    sb_add(&b, " ", 1);
    con_json_num(&b, -INFINITY);
    sb_add(&b, "", 1);
    assert_string_equal(b.p, "1.5 null null");
    sb_free(&b);
}

static void test_cookie(void **st)
{
    (void)st;
    char v[70];
    assert_int_equal(con_cookie_get("a=1; artss_session=abc; b=2", "artss_session", v, sizeof(v)),
                     0);
    assert_string_equal(v, "abc");
    assert_int_equal(con_cookie_get("artss_session=xyz", "artss_session", v, sizeof(v)), 0);
    assert_string_equal(v, "xyz");
    /* A cookie whose name merely ends in ours is not ours. */
    assert_int_equal(con_cookie_get("my_artss_session=1", "artss_session", v, sizeof(v)), -1);
    assert_int_equal(con_cookie_get("", "artss_session", v, sizeof(v)), -1);
    char small[3];
    assert_int_equal(con_cookie_get("artss_session=abcd", "artss_session", small, sizeof(small)),
                     -1);
}

static void test_form(void **st)
{
    (void)st;
    const char *body = "user=alice&password=p%40ss+word%21&x=";
    char v[64];
    assert_int_equal(con_form_get(body, strlen(body), "user", v, sizeof(v)), 0);
    assert_string_equal(v, "alice");
    assert_int_equal(con_form_get(body, strlen(body), "password", v, sizeof(v)), 0);
    assert_string_equal(v, "p@ss word!");
    assert_int_equal(con_form_get(body, strlen(body), "x", v, sizeof(v)), 0);
    assert_string_equal(v, "");
    assert_int_equal(con_form_get(body, strlen(body), "pass", v, sizeof(v)), -1);
    /* Malformed escapes and embedded NULs are refused, not guessed at. */
    assert_int_equal(con_form_get("a=%4", 4, "a", v, sizeof(v)), -1);
    assert_int_equal(con_form_get("a=%zz", 5, "a", v, sizeof(v)), -1);
    assert_int_equal(con_form_get("a=%00", 5, "a", v, sizeof(v)), -1);
    /* The length bounds the body: no reading past it. */
    assert_int_equal(con_form_get("a=12345", 4, "a", v, sizeof(v)), 0);
    assert_string_equal(v, "12");
    char small[4];
    assert_int_equal(con_form_get("a=12345", 7, "a", small, sizeof(small)), -1);
}

#define S 1000000000LL

static void test_ratelimit(void **st)
{
    (void)st;
    struct con_ratelimit *rl = calloc(1, sizeof(*rl));
    int wait = 0;
    /* The first failures in a row cost nothing. */
    for (int i = 0; i < CON_RL_FREE; i++) {
        assert_true(con_rl_allowed(rl, "admin", i * S, &wait));
        assert_false(con_rl_fail(rl, "admin", i * S));
    }
    /* Then each failure blocks the name, 1 s, 2 s, 4 s ... up to the cap. */
    int64_t t = 10 * S, expect = S;
    for (int k = 0; k < 8; k++) {
        assert_true(con_rl_allowed(rl, "admin", t, &wait));
        assert_true(con_rl_fail(rl, "admin", t));
        assert_false(con_rl_allowed(rl, "admin", t + expect - S / 10, &wait));
        assert_int_equal(wait, 1);
        assert_true(con_rl_allowed(rl, "operator", t + 1, &wait)); /* other names unaffected */
        t += expect;
        assert_true(con_rl_allowed(rl, "admin", t, &wait));
        expect = expect * 2 < CON_RL_MAX_BLOCK_NS ? expect * 2 : CON_RL_MAX_BLOCK_NS;
    }
    assert_int_equal(expect, CON_RL_MAX_BLOCK_NS); /* the backoff reached its cap */
    /* A success clears the count. */
    con_rl_success(rl, "admin");
    for (int i = 0; i < CON_RL_FREE; i++)
        assert_false(con_rl_fail(rl, "admin", t + i * S));
    /* A name quiet for longer than the window starts afresh. */
    assert_false(con_rl_fail(rl, "admin", t + CON_RL_WINDOW_NS + 10 * S));
    /* More names than slots: the table stays bounded and keeps working. */
    char a[32];
    for (int i = 0; i < 3 * CON_RL_SLOTS; i++) {
        snprintf(a, sizeof(a), "192.168.0.%d", i);
        con_rl_fail(rl, a, 100 * S + i);
    }
    for (int i = 0; i < CON_RL_FREE; i++)
        con_rl_fail(rl, "instructor", 200 * S);
    assert_true(con_rl_fail(rl, "instructor", 200 * S));
    free(rl);
}

static void test_sessions(void **st)
{
    (void)st;
    struct con_sessions *t = calloc(1, sizeof(*t));
    char id[CON_SESSION_ID_HEX + 1], other[CON_SESSION_ID_HEX + 1];
    memset(id, 'a', CON_SESSION_ID_HEX);
    id[CON_SESSION_ID_HEX] = '\0';
    memcpy(other, id, sizeof(id));
    other[CON_SESSION_ID_HEX - 1] = 'b';
    con_session_new(t, id, "alice", CON_ROLE_INSTRUCTOR, 0);
    struct con_session *s = con_session_find(t, id, 10 * S);
    assert_non_null(s);
    assert_string_equal(s->user, "alice");
    assert_int_equal(s->role, CON_ROLE_INSTRUCTOR);
    assert_null(con_session_find(t, other, 10 * S));  /* one digit off */
    assert_null(con_session_find(t, "aaaa", 10 * S)); /* short ids never match */
    /* Idle for longer than the limit: gone. Used within it: kept alive. */
    assert_non_null(con_session_find(t, id, 10 * S + CON_SESSION_IDLE_NS - S));
    assert_null(con_session_find(t, id, 20 * S + 2 * CON_SESSION_IDLE_NS));
    con_session_new(t, id, "bob", CON_ROLE_OPERATOR, 0);
    con_session_drop_user(t, "bob");
    assert_null(con_session_find(t, id, 1));
    /* A full table reuses the least recently used slot. */
    char ids[CON_SESSIONS + 1][CON_SESSION_ID_HEX + 1];
    for (int i = 0; i <= CON_SESSIONS; i++) {
        snprintf(ids[i], sizeof(ids[i]), "%064d", i);
        con_session_new(t, ids[i], "u", CON_ROLE_OPERATOR, (int64_t)i);
    }
    assert_null(con_session_find(t, ids[0], CON_SESSIONS + 1));
    assert_non_null(con_session_find(t, ids[CON_SESSIONS], CON_SESSIONS + 1));
    assert_non_null(con_session_find(t, ids[1], CON_SESSIONS + 1));
    con_session_drop(t, ids[1]);
    assert_null(con_session_find(t, ids[1], CON_SESSIONS + 1));
    free(t);
}

static void test_roles(void **st)
{
    (void)st;
    enum con_role r;
    assert_int_equal(con_role_parse("instructor", &r), 0);
    assert_int_equal(r, CON_ROLE_INSTRUCTOR);
    assert_int_equal(con_role_parse("operator", &r), 0);
    assert_int_equal(r, CON_ROLE_OPERATOR);
    assert_int_equal(con_role_parse("admin", &r), -1);
    assert_string_equal(con_role_name(CON_ROLE_INSTRUCTOR), "instructor");
}

/* The static files: only names below the web directory, of safe characters, are served. */
static void test_static_paths(void **st)
{
    (void)st;
    assert_int_equal(con_static_path_ok("index.html"), 1);
    assert_int_equal(con_static_path_ok("openmct/fonts/Open-MCT-Symbols-16px.woff"), 1);
    assert_int_equal(con_static_path_ok(""), 0);
    assert_int_equal(con_static_path_ok("../users"), 0);
    assert_int_equal(con_static_path_ok("openmct/../../etc/passwd"), 0);
    assert_int_equal(con_static_path_ok("openmct//x.js"), 0);
    assert_int_equal(con_static_path_ok(".hidden"), 0);
    assert_int_equal(con_static_path_ok("a/./b.js"), 0);
    assert_int_equal(con_static_path_ok("a b.js"), 0);
    assert_int_equal(con_static_path_ok("a%2e%2e/b.js"), 0);
    assert_int_equal(con_static_path_ok("dir/"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_json),         cmocka_unit_test(test_cookie),
        cmocka_unit_test(test_form),         cmocka_unit_test(test_ratelimit),
        cmocka_unit_test(test_sessions),     cmocka_unit_test(test_roles),
        cmocka_unit_test(test_static_paths),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

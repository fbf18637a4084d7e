/* The console's users file: argon2id hashes that verify the right password and only it, roles,
 * and the add/passwd/remove rules, in a temporary directory. */
#include "testutil.h"

#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "console/con_users.h"

static char dir[64], path[128];

static int setup(void **st)
{
    (void)st;
    snprintf(dir, sizeof(dir), "/tmp/artss-users-XXXXXX");
    if (mkdtemp(dir) == NULL)
        return -1;
    snprintf(path, sizeof(path), "%s/users", dir);
    char err[200];
    return con_users_init(err, sizeof(err));
}

static int teardown(void **st)
{
    (void)st;
    unlink(path);
    rmdir(dir);
    return 0;
}

static void test_add_verify(void **st)
{
    (void)st;
    char err[300];
    enum con_role role = CON_ROLE_OPERATOR;
    assert_int_equal(con_users_count(path, err, sizeof(err)), 0); /* no file yet: no users */
    assert_int_equal(
        con_users_add(path, "alice", CON_ROLE_INSTRUCTOR, "correct horse", err, sizeof(err)), 0);
    assert_int_equal(
        con_users_add(path, "bob", CON_ROLE_OPERATOR, "battery staple", err, sizeof(err)), 0);
    assert_int_equal(con_users_count(path, err, sizeof(err)), 2);
    assert_int_equal(con_users_verify(path, "alice", "correct horse", &role, err, sizeof(err)), 0);
    assert_int_equal(role, CON_ROLE_INSTRUCTOR);
    assert_int_equal(con_users_verify(path, "bob", "battery staple", &role, err, sizeof(err)), 0);
    assert_int_equal(role, CON_ROLE_OPERATOR);
    assert_int_equal(con_users_verify(path, "alice", "correct horsE", &role, err, sizeof(err)), 1);
    assert_int_equal(con_users_verify(path, "alice", "battery staple", &role, err, sizeof(err)), 1);
    assert_int_equal(con_users_verify(path, "carol", "correct horse", &role, err, sizeof(err)), 1);

    /* The file holds argon2id hashes, never the password, and only its owner can read it. */
    FILE *f = fopen(path, "r");
    char text[2048] = {0};
    assert_non_null(f);
    size_t n = fread(text, 1, sizeof(text) - 1, f);
    fclose(f);
    assert_true(n > 0);
    assert_non_null(strstr(text, "alice instructor $argon2id$"));
    assert_null(strstr(text, "correct horse"));
    struct stat sb;
    assert_int_equal(stat(path, &sb), 0);
    assert_int_equal(sb.st_mode & 0777, 0600);
}

static void test_rules(void **st)
{
    (void)st;
    char err[300];
    enum con_role role;
    assert_int_equal(
        con_users_add(path, "alice", CON_ROLE_OPERATOR, "another one", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "already exists"));
    assert_int_equal(con_users_add(path, "dave", CON_ROLE_OPERATOR, "short", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "8 to 256 characters"));
    assert_int_equal(con_users_add(path, "Eve", CON_ROLE_OPERATOR, "long enough", err, sizeof(err)),
                     -1);
    assert_int_equal(
        con_users_add(path, "../x", CON_ROLE_OPERATOR, "long enough", err, sizeof(err)), -1);
    assert_int_equal(con_users_passwd(path, "alice", "new password", err, sizeof(err)), 0);
    assert_int_equal(con_users_verify(path, "alice", "correct horse", &role, err, sizeof(err)), 1);
    assert_int_equal(con_users_verify(path, "alice", "new password", &role, err, sizeof(err)), 0);
    assert_int_equal(role, CON_ROLE_INSTRUCTOR); /* a new password keeps the role */
    assert_int_equal(con_users_remove(path, "bob", err, sizeof(err)), 0);
    assert_int_equal(con_users_verify(path, "bob", "battery staple", &role, err, sizeof(err)), 1);
    assert_int_equal(con_users_remove(path, "bob", err, sizeof(err)), -1);
    assert_non_null(strstr(err, "no user 'bob'"));
    assert_int_equal(con_users_count(path, err, sizeof(err)), 1);
}

static void test_bad_file(void **st)
{
    (void)st;
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "# comment\nalice instructor $argon2id$x\nbroken line\n");
    fclose(f);
    char err[300];
    enum con_role role;
    assert_int_equal(con_users_verify(path, "alice", "whatever1", &role, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "users:3: expected"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_add_verify),
        cmocka_unit_test(test_rules),
        cmocka_unit_test(test_bad_file),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}

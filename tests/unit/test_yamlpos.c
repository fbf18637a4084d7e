/* Unit tests of yamlpos: the line of a key path in a YAML file. */
#include "testutil.h"

#include <string.h>

#include "config/yamlpos.h"

static const char *write_tmp(const char *text)
{
    static const char *path = "test_yamlpos.yaml";
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static void test_paths(void **st)
{
    (void)st;
    const char *p = write_tmp("# comment\n"
                              "name: x\n"
                              "fdm:\n"
                              "  mass: 1500\n"
                              "  inertia: {xx: 1, yy: 2}\n"
                              "list:\n"
                              "  - a: 1\n"
                              "  - a: 2\n"
                              "    b: [1, 2,\n"
                              "        3]\n"
                              "tail: 1\n");
    assert_int_equal(yamlpos_line(p, "name"), 2);
    assert_int_equal(yamlpos_line(p, "fdm"), 3);
    assert_int_equal(yamlpos_line(p, "fdm.mass"), 4);
    assert_int_equal(yamlpos_line(p, "fdm.inertia.yy"), 5);
    assert_int_equal(yamlpos_line(p, "list[1].b"), 9);
    assert_int_equal(yamlpos_line(p, "list[1].b[2]"), 10);
    assert_int_equal(yamlpos_line(p, "tail"), 11);
    assert_int_equal(yamlpos_line(p, "fdm.nothing"), 0);
    assert_int_equal(yamlpos_line(p, "list[5]"), 0);
    assert_int_equal(yamlpos_line("/nonexistent/file.yaml", "x"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_paths)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}

artss_unit_test(test_pool test_pool.c)
artss_unit_test(test_yamlpos test_yamlpos.c)

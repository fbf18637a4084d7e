artss_unit_test(test_pool test_pool.c)

# TM/TC unit tests, the XTCE validation and the artss-tmdump end-to-end check.
artss_unit_test(test_tmdb test_tmdb.c LABELS tmtc)
artss_unit_test(test_tc test_tc.c LABELS tmtc)
artss_unit_test(test_tm test_tm.c LABELS tmtc)

# Space link layer: codec and FARM-1 unit tests, the TC stream synchroniser, the CUC time code.
artss_unit_test(test_lk_code test_lk_code.c LABELS link)
artss_unit_test(test_lk_frames test_lk_frames.c LABELS link)
artss_unit_test(test_lk_farm test_lk_farm.c LABELS link)
artss_unit_test(test_lk_rs test_lk_rs.c LABELS link)

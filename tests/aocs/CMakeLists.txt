# AOCS tests: unit behaviour and anomalies on a core from the real spacecraft files (C), and the
# closed loop with the real binary over its control port (Python, reusing tests/system).
artss_unit_test(test_aocs_units test_aocs_units.c LABELS aocs)
artss_unit_test(test_aocs_spin test_aocs_spin.c LABELS aocs)
target_compile_definitions(test_aocs_spin PRIVATE ARTSS_AOCS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
artss_unit_test(test_aocs_sk test_aocs_sk.c LABELS aocs)
find_program(PYTHON3 python3 REQUIRED)
add_test(NAME system_aocs COMMAND ${PYTHON3} -m unittest -v test_aocs_system
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_aocs PROPERTIES LABELS "system;aocs" TIMEOUT 300 ENVIRONMENT
                     "ARTSS_BUILD=${CMAKE_BINARY_DIR};ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data;ARTSS_SANITIZED=$<BOOL:${ARTSS_SANITIZE}>")
artss_unit_test(test_aocs_leop test_aocs_leop.c LABELS aocs)
target_compile_definitions(test_aocs_leop PRIVATE ARTSS_AOCS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
artss_unit_test(test_aocs_spinctl test_aocs_spinctl.c LABELS aocs)
target_compile_definitions(test_aocs_spinctl PRIVATE ARTSS_AOCS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
artss_unit_test(test_aocs_dst test_aocs_dst.c LABELS aocs)
target_compile_definitions(test_aocs_dst PRIVATE ARTSS_AOCS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
artss_unit_test(test_aocs_acq test_aocs_acq.c LABELS aocs)
target_compile_definitions(test_aocs_acq PRIVATE ARTSS_AOCS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
artss_unit_test(test_aocs_eht_power test_aocs_eht_power.c LABELS aocs)
artss_unit_test(test_aocs_nutation test_aocs_nutation.c LABELS aocs)
target_compile_definitions(test_aocs_nutation PRIVATE ARTSS_AOCS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

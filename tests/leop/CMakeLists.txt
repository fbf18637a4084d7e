# LEOP system tests: the nominal procedure headless on the real artss, determinism, restore,
# the apogee gating seen by a user. Minutes of simulated transfer orbit: too slow under the
# sanitizers (the models' LEOP code runs there in tests/fdm/test_fdm_leop and
# tests/aocs/test_aocs_leop).
find_program(PYTHON3 python3 REQUIRED)
add_test(NAME system_leop COMMAND ${PYTHON3} -m unittest -v test_leop_system
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_leop PROPERTIES LABELS "system;leop;nosan" TIMEOUT 1500 ENVIRONMENT
                     "ARTSS_BUILD=${CMAKE_BINARY_DIR};ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
# The reorientation planner against spherical geometry (seconds, no simulator).
add_test(NAME leop_reorient_plan COMMAND ${PYTHON3} -m unittest -v test_reorient_plan
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(leop_reorient_plan PROPERTIES LABELS "leop;unit")
# The drift planner against the flight dynamics theory, and the nominal procedure holding its
# output (seconds, no simulator).
add_test(NAME leop_drift_plan COMMAND ${PYTHON3} -m unittest -v test_drift_plan
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(leop_drift_plan PROPERTIES LABELS "leop;unit")
# The raise planner (the low-apogee recovery) against the two-body problem (seconds).
add_test(NAME leop_raise_plan COMMAND ${PYTHON3} -m unittest -v test_raise_plan
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(leop_raise_plan PROPERTIES LABELS "leop;unit")

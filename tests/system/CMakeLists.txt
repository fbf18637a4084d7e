# System tests: Python's unittest drives the real binaries over their sockets.
find_program(PYTHON3 python3 REQUIRED)
# ARTSS_SANITIZED tells the tests that this build runs under ASan/UBSan: they check correctness
# there, and leave real-time figures to the optimised build.
set(_env "ARTSS_BUILD=${CMAKE_BINARY_DIR}" "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data"
    "ARTSS_SANITIZED=$<BOOL:${ARTSS_SANITIZE}>")
add_test(NAME system_control COMMAND ${PYTHON3} -m unittest -v test_control
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_control PROPERTIES LABELS "system" ENVIRONMENT "${_env}" TIMEOUT 300)
add_test(NAME system_link COMMAND ${PYTHON3} -m unittest -v test_link
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_link PROPERTIES LABELS "system" ENVIRONMENT "${_env}" TIMEOUT 300)
add_test(NAME system_ccsds_ground COMMAND ${PYTHON3} -m unittest -v test_ccsds_ground
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_ccsds_ground PROPERTIES LABELS "system;link" ENVIRONMENT "${_env}"
                     TIMEOUT 300)
add_test(NAME system_fleet COMMAND ${PYTHON3} -m unittest -v test_fleet
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_fleet PROPERTIES LABELS "system" ENVIRONMENT "${_env}" TIMEOUT 300)
add_test(NAME system_fleet_shared COMMAND ${PYTHON3} -m unittest -v test_fleet_shared
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_fleet_shared PROPERTIES LABELS "system;link" ENVIRONMENT "${_env}"
                     TIMEOUT 300)

# EPS, thermal, TC&R and payload tests: cmocka tests on a core built from the real data files,
# and system tests that drive the real artss (and artss-xpdsim) binaries.
add_library(eps_core STATIC eps_core.c)
target_link_libraries(eps_core PUBLIC artss_core PkgConfig::CMOCKA)
target_include_directories(eps_core PUBLIC ${CMAKE_SOURCE_DIR}/tests)
foreach(t eps_power thm pld unit_power)
  artss_unit_test(test_${t} test_${t}.c LABELS eps)
  target_link_libraries(test_${t} PRIVATE eps_core)
endforeach()

# System tests: the real artss (and artss-xpdsim) at max speed, through the control port.
find_program(PYTHON3 python3 REQUIRED)
set(_eps_env "ARTSS_BUILD=${CMAKE_BINARY_DIR}" "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
foreach(t power_day subsystems xpd_link eps_data shedding)
  add_test(NAME system_eps_${t} COMMAND ${PYTHON3} -m unittest -v test_${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # RUN_SERIAL: a day at max speed keeps a core busy for ~10 s; alone it cannot make the
  # real-time tests of the kernel (test_sched, system_control) late.
  set_tests_properties(system_eps_${t} PROPERTIES LABELS "system;eps" ENVIRONMENT "${_eps_env}"
                       TIMEOUT 120 RUN_SERIAL TRUE)
endforeach()

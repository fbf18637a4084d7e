# EPS, thermal, TC&R and payload tests: cmocka tests on a core built from the real data files,
# and system tests that drive the real artss (and artss-xpdsim) binaries.
add_library(eps_core STATIC eps_core.c)
target_link_libraries(eps_core PUBLIC artss_core PkgConfig::CMOCKA)
target_include_directories(eps_core PUBLIC ${CMAKE_SOURCE_DIR}/tests)
foreach(t eps_power thm pld)
  artss_unit_test(test_${t} test_${t}.c LABELS eps)
  target_link_libraries(test_${t} PRIVATE eps_core)
endforeach()

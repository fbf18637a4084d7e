# FDM tests: physics against conservation laws, published theory and ERFA; the model driven
# through its own setup/reset/step with test-only input entries (fdm_harness.c).
add_library(fdm_harness STATIC fdm_harness.c)
target_link_libraries(fdm_harness PUBLIC artss_core)
target_include_directories(fdm_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
foreach(t attitude orbit geo eclipse model env leop)
  artss_unit_test(test_fdm_${t} test_fdm_${t}.c LABELS fdm)
  target_link_libraries(test_fdm_${t} PRIVATE fdm_harness)
endforeach()

# Sun and Moon against libnova's VSOP87 and ELP 2000-82B: an ephemeris implementation independent
# of ERFA.
find_library(NOVA_LIB nova REQUIRED)
artss_unit_test(test_fdm_ephem_ref test_fdm_ephem_ref.c LABELS fdm)
target_link_libraries(test_fdm_ephem_ref PRIVATE fdm_harness ${NOVA_LIB})

# Tests: cmocka unit tests (tests/unit and any area's own folder below) and system tests that start
# the real programs and talk to them over their sockets (tests/system).
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
# Tests (unlike the programs) may name the source tree's data directory.
add_compile_definitions(ARTSS_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

# artss_unit_test(NAME SOURCES... [LABELS ...]) builds one cmocka test program and registers it.
function(artss_unit_test name)
  cmake_parse_arguments(T "" "" "LABELS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE artss_core PkgConfig::CMOCKA)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  # A hang guard, scaled for loaded and sanitized runs like every TIMEOUT (cmake/timeouts.cmake):
  # the slowest unit tests take some 800 s under the sanitizers at load average 20 on 2 cores.
  set_tests_properties(${name} PROPERTIES LABELS "unit;${T_LABELS}" TIMEOUT 300
                       ENVIRONMENT "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
endfunction()

file(GLOB _test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_dir ${_test_dirs})
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

# libFuzzer targets (configure with CC=clang -DARTSS_FUZZ=ON; the sanitizer build of `make test`
# does). One function registers a target twice: a bounded run in CTest (label "fuzz") and a long
# run under the `fuzz` build target (`make fuzz`), whose new coverage-increasing inputs are merged
# back into the target's corpus in the repository.
#
#   artss_fuzz_target(NAME SOURCES... CORPUS DIR [SECONDS N])
#
# The harness sources define LLVMFuzzerTestOneInput and link artss_fuzzcore: the whole of
# artss_core compiled again with coverage instrumentation, so that every parser a harness reaches
# is guided, whichever module it lives in. DIR holds the seeds (kept in git); CTest's run writes
# what it finds to the build tree only.
set(ARTSS_FUZZ_SECONDS 20 CACHE STRING "Seconds CTest runs each fuzz target")
set(ARTSS_FUZZ_LONG_SECONDS 600 CACHE STRING "Seconds `make fuzz` runs each fuzz target")

if(ARTSS_FUZZ AND NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ARTSS_FUZZ needs clang: configure with CC=clang")
endif()
if(ARTSS_FUZZ AND NOT TARGET fuzz)
  add_custom_target(fuzz COMMENT "Long libFuzzer runs (ARTSS_FUZZ_LONG_SECONDS each)")
endif()

# Called once at the end of the top-level CMakeLists.txt, when artss_core has all its sources.
function(artss_fuzz_core)
  if(NOT ARTSS_FUZZ)
    return()
  endif()
  get_target_property(_src artss_core SOURCES)
  get_target_property(_libs artss_core LINK_LIBRARIES)
  get_target_property(_defs artss_core INTERFACE_COMPILE_DEFINITIONS)
  get_target_property(_inc artss_core INTERFACE_INCLUDE_DIRECTORIES)
  # And what artss_core's own sources are compiled with (ARTSS_REL_SHARE, libfec's headers).
  get_target_property(_own_defs artss_core COMPILE_DEFINITIONS)
  get_target_property(_own_inc artss_core INCLUDE_DIRECTORIES)
  add_library(artss_fuzzcore STATIC ${_src})
  target_include_directories(artss_fuzzcore PUBLIC ${_inc} PRIVATE ${_own_inc})
  target_compile_definitions(artss_fuzzcore PUBLIC ${_defs} PRIVATE ${_own_defs})
  target_link_libraries(artss_fuzzcore PUBLIC ${_libs})
  target_compile_options(artss_fuzzcore PRIVATE -fsanitize=fuzzer-no-link)
endfunction()

function(artss_fuzz_target name)
  if(NOT ARTSS_FUZZ)
    return()
  endif()
  cmake_parse_arguments(F "" "CORPUS;SECONDS" "" ${ARGN})
  if(NOT F_CORPUS OR NOT IS_DIRECTORY ${F_CORPUS})
    message(FATAL_ERROR "artss_fuzz_target(${name}): CORPUS '${F_CORPUS}' is not a directory")
  endif()
  if(NOT F_SECONDS)
    set(F_SECONDS ${ARTSS_FUZZ_SECONDS})
  endif()
  add_executable(${name} ${F_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE artss_fuzzcore)
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${_work})
  # One input taking more than 10 s is a finding (a hang), not a slow machine.
  set(_common -rss_limit_mb=2048 -timeout=10 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}-)
  add_test(NAME ${name} COMMAND ${name} -max_total_time=${F_SECONDS} ${_common} ${_work} ${F_CORPUS})
  set_tests_properties(${name} PROPERTIES LABELS "fuzz" TIMEOUT 600
                       ENVIRONMENT "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
  add_custom_target(fuzz-${name}
    COMMAND ${CMAKE_COMMAND} -E env ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data
            $<TARGET_FILE:${name}> -max_total_time=${ARTSS_FUZZ_LONG_SECONDS} -print_final_stats=1
            ${_common} ${_work} ${F_CORPUS}
    # Only inputs that add coverage go back into the repository's corpus.
    COMMAND ${CMAKE_COMMAND} -E env ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data
            $<TARGET_FILE:${name}> -merge=1 ${_common} ${F_CORPUS} ${_work}
    DEPENDS ${name} USES_TERMINAL COMMENT "fuzzing ${name} for ${ARTSS_FUZZ_LONG_SECONDS} s")
  add_dependencies(fuzz fuzz-${name})
endfunction()

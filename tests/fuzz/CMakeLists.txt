# libFuzzer targets of the TM/TC code (configure with CC=clang -DARTSS_FUZZ=ON). Each target
# compiles the sources it exercises itself with -fsanitize=fuzzer, so coverage guidance sees
# them; CTest runs each for a bounded time.
if(ARTSS_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARTSS_FUZZ needs clang: configure with CC=clang")
  endif()
  set(ARTSS_FUZZ_SECONDS 20 CACHE STRING "How long CTest runs each fuzz target")
  set(_t ${CMAKE_SOURCE_DIR}/src/tmtc)
  set(_fuzz_src ${_t}/ccsds.c ${_t}/tc.c ${_t}/tc_exec.c ${_t}/tcdb_load.c ${CMAKE_SOURCE_DIR}/src/config/yamlload.c
      ${_t}/tm.c ${_t}/tm_calib.c ${_t}/tmdb_load.c ${_t}/tmdb_check.c ${_t}/xtce.c
      ${CMAKE_SOURCE_DIR}/src/config/yamlpos.c ${CMAKE_SOURCE_DIR}/src/kernel/pool.c)
  set(_seed_fuzz_tc_decode ${CMAKE_CURRENT_SOURCE_DIR}/seeds/tc)
  set(_seed_fuzz_db_load ${CMAKE_CURRENT_SOURCE_DIR}/seeds/db)
  set(_seed_fuzz_link_decode ${CMAKE_CURRENT_SOURCE_DIR}/seeds/link)
  set(_l ${CMAKE_SOURCE_DIR}/src/link)
  list(APPEND _fuzz_src ${_l}/lk_code.c ${_l}/lk_pn.c ${_l}/lk_tmframe.c ${_l}/lk_tcframe.c ${_l}/lk_cltu.c
       ${_l}/lk_farm.c ${_l}/lk_pktsync.c ${_l}/lk_profile.c ${_l}/lk_link.c ${_l}/lk_demux.c
       ${_l}/lk_pus.c)
  foreach(_f fuzz_tc_decode fuzz_db_load fuzz_link_decode)
    add_executable(${_f} ${_f}.c ${_fuzz_src})
    target_include_directories(${_f} PRIVATE ${CMAKE_SOURCE_DIR}/src)
    target_compile_definitions(${_f} PRIVATE ARTSS_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
                               ARTSS_VERSION="${PROJECT_VERSION}")
    target_compile_options(${_f} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${_f} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${_f} PRIVATE PkgConfig::CYAML PkgConfig::YAML ${MATH_LIB})
    # New inputs go to the build tree's corpus (the first directory); the seeds stay untouched.
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_${_f})
    add_test(NAME ${_f}
             COMMAND ${_f} -max_total_time=${ARTSS_FUZZ_SECONDS} -rss_limit_mb=2048
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/
                     ${CMAKE_CURRENT_BINARY_DIR}/corpus_${_f} ${_seed_${_f}})
    set_tests_properties(${_f} PROPERTIES LABELS "fuzz"
                         ENVIRONMENT "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
  endforeach()
endif()

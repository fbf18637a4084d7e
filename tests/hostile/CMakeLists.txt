# The standing hostile-input suite (issue 18): Python drives the real binaries over their sockets
# and files with malformed, fuzzed and abusive input, in both builds. Each module records its
# figures (inputs per interface, crashes, late ticks against a quiet baseline, data lost) in the
# build tree; hostile_report prints them and fails on any crash.
find_program(PYTHON3 python3 REQUIRED)
set(_fig ${CMAKE_BINARY_DIR}/hostile-figures)
set(_env "ARTSS_BUILD=${CMAKE_BINARY_DIR}" "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data"
    "ARTSS_SANITIZED=$<BOOL:${ARTSS_SANITIZE}>" "ARTSS_HOSTILE_FIGURES=${_fig}")
# A fresh set of figures each run.
add_test(NAME hostile_begin COMMAND ${CMAKE_COMMAND} -E rm -rf ${_fig})
set_tests_properties(hostile_begin PROPERTIES LABELS "hostile" FIXTURES_SETUP hostile)
set(_modules control snapshot console config link)
foreach(_m ${_modules})
  add_test(NAME hostile_${_m} COMMAND ${PYTHON3} -m unittest -v test_${_m}_hostile
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(hostile_${_m} PROPERTIES LABELS "hostile;system" ENVIRONMENT "${_env}"
                       TIMEOUT 300 FIXTURES_REQUIRED hostile)
  list(APPEND _deps hostile_${_m})
endforeach()
add_test(NAME hostile_report COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/report.py ${_fig})
set_tests_properties(hostile_report PROPERTIES LABELS "hostile" DEPENDS "${_deps}"
                     FIXTURES_REQUIRED hostile)
# Tests of their own, which record no figures: kill -9, SIGTERM and SIGINT during recording
# (issue 14), and the TTC link's connection limits, TC bursts and stream resynchronisation.
foreach(_t rec_kill ttc_link)
  add_test(NAME hostile_${_t} COMMAND ${PYTHON3} -m unittest -v test_${_t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(hostile_${_t} PROPERTIES LABELS "system;hostile" ENVIRONMENT "${_env}"
                       TIMEOUT 300)
endforeach()

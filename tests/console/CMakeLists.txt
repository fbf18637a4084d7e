# The console: cmocka tests of the server's pure parts, and the browser test (Debian's chromium,
# headless, through playwright-core from web/node_modules) against the real artss.
artss_unit_test(test_con_util test_con_util.c)
artss_unit_test(test_con_users test_con_users.c)

find_program(NODE_EXE node)
if(NODE_EXE)
  add_test(NAME console_geom COMMAND ${NODE_EXE} --test ${CMAKE_CURRENT_SOURCE_DIR}/geom.test.mjs)
  set_tests_properties(console_geom PROPERTIES LABELS "unit")
  add_test(NAME console_leoprules COMMAND ${NODE_EXE} --test ${CMAKE_CURRENT_SOURCE_DIR}/leoprules.test.mjs)
  set_tests_properties(console_leoprules PROPERTIES LABELS "unit")
  add_test(NAME console_browser
           COMMAND ${NODE_EXE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/console.test.mjs)
  set_tests_properties(console_browser PROPERTIES LABELS "browser;system" TIMEOUT 2400
                       RUN_SERIAL TRUE
                       ENVIRONMENT "ARTSS_SANITIZED=$<BOOL:${ARTSS_SANITIZE}>;ARTSS_BIN=$<TARGET_FILE:artss>;ARTSS_ARTEFACTS=${CMAKE_BINARY_DIR}/artefacts/console;ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
  # A fleet (data/scenarios/fleet.yaml), a fleet of 100 (generated) and the LEOP (data/scenarios/leop.yaml) in the console.
  foreach(t fleet fleetbig leop)
    add_test(NAME console_${t}
             COMMAND ${NODE_EXE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/${t}.test.mjs)
    set_tests_properties(console_${t} PROPERTIES LABELS "browser;system" TIMEOUT 1200 RUN_SERIAL TRUE
                         ENVIRONMENT "ARTSS_SANITIZED=$<BOOL:${ARTSS_SANITIZE}>;ARTSS_BIN=$<TARGET_FILE:artss>;ARTSS_ARTEFACTS=${CMAKE_BINARY_DIR}/artefacts/console-${t};ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
  endforeach()
endif()

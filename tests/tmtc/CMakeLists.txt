# TM/TC unit tests, the XTCE validation and the artss-tmdump end-to-end check.
artss_unit_test(test_tmdb test_tmdb.c LABELS tmtc)
artss_unit_test(test_tc test_tc.c LABELS tmtc)
artss_unit_test(test_tm test_tm.c LABELS tmtc)

add_executable(tm_mkstream tm_mkstream.c)
target_link_libraries(tm_mkstream PRIVATE artss_core)
add_test(NAME tmdump_stream
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tmdump_test.sh $<TARGET_FILE:tm_mkstream>
                 $<TARGET_FILE:artss-tmdump> ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/tmdump)
# It also writes the stream file tmtc_link_tools reads: a fixture, so `ctest -R tmtc_link_tools`
# runs it first too.
set_tests_properties(tmdump_stream PROPERTIES LABELS "tmtc" FIXTURES_SETUP tm_stream
                     ENVIRONMENT "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")

find_program(XMLLINT xmllint)
# The XTCE 1.2 schema, the W3C xml.xsd it imports and their catalog are in data/xtce/.
if(XMLLINT)
  add_test(NAME xtce_validate
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/xtce_test.sh $<TARGET_FILE:artss-tmdump>
                   ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/xtce)
  set_tests_properties(xtce_validate PROPERTIES LABELS "tmtc")
else()
  # A missing validator must fail the run, not hide the test.
  message(FATAL_ERROR "xmllint (libxml2-utils) missing: cannot validate the XTCE export")
endif()

find_program(PYTHON3 python3)
if(PYTHON3)
  add_test(NAME tmtc_link_tools
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/link_test.py $<TARGET_FILE:artss-tcsend>
                   $<TARGET_FILE:artss-tmdump> ${CMAKE_CURRENT_BINARY_DIR}/tmdump/clean.bin)
  set_tests_properties(tmtc_link_tools PROPERTIES LABELS "tmtc" FIXTURES_REQUIRED tm_stream
                       ENVIRONMENT "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
endif()

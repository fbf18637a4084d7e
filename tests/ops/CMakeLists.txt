# Operations features: unit tests with test models, system tests driving the real artss.
artss_unit_test(test_ops test_ops.c probe_model.c LABELS ops)
artss_unit_test(test_evf test_evf.c probe_model.c LABELS ops)
artss_unit_test(test_rec test_rec.c probe_model.c LABELS ops)

find_program(PYTHON3 python3 REQUIRED)
set(_env "ARTSS_BUILD=${CMAKE_BINARY_DIR}" "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
add_test(NAME system_ops COMMAND ${PYTHON3} -m unittest -v test_ops_system
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_ops PROPERTIES LABELS "system;ops" ENVIRONMENT "${_env}" TIMEOUT 300)
add_test(NAME system_rec COMMAND ${PYTHON3} -m unittest -v test_rec_system
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_rec PROPERTIES LABELS "system;ops" ENVIRONMENT "${_env}" TIMEOUT 300)
add_test(NAME system_rec_link COMMAND ${PYTHON3} -m unittest -v test_rec_link
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(system_rec_link PROPERTIES LABELS "system;ops" ENVIRONMENT "${_env}"
                     TIMEOUT 300)

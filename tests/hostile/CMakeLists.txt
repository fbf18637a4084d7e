# The hostile-input suite: the real programs driven over their sockets and files.
find_program(PYTHON3 python3 REQUIRED)
set(_env "ARTSS_BUILD=${CMAKE_BINARY_DIR}" "ARTSS_DATA_DIR=${CMAKE_SOURCE_DIR}/data")
add_test(NAME hostile_rec_kill COMMAND ${PYTHON3} -m unittest -v test_rec_kill
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(hostile_rec_kill PROPERTIES LABELS "system;hostile" ENVIRONMENT "${_env}"
                     TIMEOUT 300)

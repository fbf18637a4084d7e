# Control language: parser, grammar, completion, the control-port client, and artss-cli.
artss_unit_test(test_cl_parse test_cl_parse.c LABELS ctl)
artss_unit_test(test_ctl_client test_ctl_client.c fake_server.c LABELS ctl)
artss_unit_test(test_cl_grammar test_cl_grammar.c LABELS ctl)
target_compile_definitions(test_cl_grammar PRIVATE
                           DOCS_PATH="${CMAKE_SOURCE_DIR}/docs/control-language.md")
artss_unit_test(test_cli_opts test_cli_opts.c ${CMAKE_SOURCE_DIR}/src/app/cli/cli_opts.c
                LABELS ctl)
artss_unit_test(test_cli_run test_cli_run.c fake_server.c LABELS ctl)
target_compile_definitions(test_cli_run PRIVATE CLI_PATH="$<TARGET_FILE:artss-cli>")
add_dependencies(test_cli_run artss-cli)
add_test(NAME cli_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.sh $<TARGET_FILE:artss-cli>)
set_tests_properties(cli_smoke PROPERTIES LABELS "ctl")

# The control line as a client sends it (cmake/fuzz.cmake).
artss_fuzz_target(fuzz_cl_parse fuzz_cl_parse.c CORPUS ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/fuzz_cl_parse)

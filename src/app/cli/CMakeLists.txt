# artss-cli, the commander: a readline shell and one-shot client of the control port.
add_executable(artss-cli cli_main.c cli_shell.c cli_opts.c)
target_link_libraries(artss-cli PRIVATE artss_core ${READLINE_LIB})

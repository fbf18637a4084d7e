# artss-tcsend: builds a telecommand packet by mnemonic and sends it or prints it (docs/tmtc.md).
add_executable(artss-tcsend main.c)
target_link_libraries(artss-tcsend PRIVATE artss_core)

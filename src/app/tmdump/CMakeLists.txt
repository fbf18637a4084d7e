# artss-tmdump: telemetry stream checker and decoder (docs/tmtc.md).
add_executable(artss-tmdump main.c dump.c)
target_link_libraries(artss-tmdump PRIVATE artss_core)

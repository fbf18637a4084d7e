add_executable(artss-xpdsim main.c xpdsim_unit.c)
target_link_libraries(artss-xpdsim PRIVATE artss_core)

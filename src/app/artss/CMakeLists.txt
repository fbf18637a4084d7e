add_executable(artss main.c)
target_link_libraries(artss PRIVATE artss_core)

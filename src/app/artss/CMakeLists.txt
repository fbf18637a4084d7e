add_executable(artss main.c subcmd.c cmd_export.c cmd_recover.c cmd_replay.c cmd_run.c cmd_user.c)
target_link_libraries(artss PRIVATE artss_core)

target_sources(artss_core PRIVATE ctl_exec.c ctl_server.c)

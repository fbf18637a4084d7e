target_sources(artss_core PRIVATE cl.c cl_grammar.c cl_help.c cl_complete.c cl_value.c
               ctl_client.c ctl_exec.c ctl_server.c ctl_key.c)

target_sources(artss_core PRIVATE cl.c cl_value.c cl_grammar.c cl_help.c cl_complete.c ctl_client.c)

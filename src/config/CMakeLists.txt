target_sources(artss_core PRIVATE yamlpos.c cfg.c cfg_errors.c)

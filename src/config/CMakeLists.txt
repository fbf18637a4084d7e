target_sources(artss_core PRIVATE yamlpos.c yamlload.c cfg.c paths.c)

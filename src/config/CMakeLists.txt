target_sources(artss_core PRIVATE yamlpos.c)

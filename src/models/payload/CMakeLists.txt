target_sources(artss_core PRIVATE pld_model.c)

target_sources(artss_core PRIVATE tcrs_model.c)

target_sources(artss_core PRIVATE lnk_model.c)

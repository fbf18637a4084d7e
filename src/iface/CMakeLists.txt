target_sources(artss_core PRIVATE ttc.c)

target_sources(artss_core PRIVATE thm_model.c thm_params.c)

target_sources(artss_core PRIVATE eps_model.c eps_params.c eps_sun.c)

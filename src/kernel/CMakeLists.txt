target_sources(artss_core PRIVATE pool.c simtime.c evlog.c)

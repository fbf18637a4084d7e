target_sources(artss_core PRIVATE pool.c simtime.c evlog.c rthealth.c sim_bind.c sim_core.c
               sim_run.c sim_fleet.c sim_share.c)

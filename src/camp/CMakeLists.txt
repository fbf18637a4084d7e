# Campaigns (artss campaign): the campaign file, its expansion into runs, one run, the local
# worker pool and the reports. MPI distribution lives with the artss program (src/app/artss).
target_sources(artss_core PRIVATE camp_load.c camp_expand.c camp_rng.c camp_run.c camp_pool.c camp_result.c camp_report.c camp_html.c)

target_sources(artss_core PRIVATE esa.c rma.c ace.c ryt.c mwa.c cps.c)

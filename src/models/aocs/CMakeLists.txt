target_sources(artss_core PRIVATE esa.c rma.c ssa.c hsa.c ace.c toc.c ryt.c mwa.c cps.c akm.c)

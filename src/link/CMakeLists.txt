# The space link layer between the TM/TC services and the transports: TM transfer frames with the
# attached sync marker, randomiser and Reed-Solomon code, CLTUs with BCH, TC transfer frames, COP-1's FARM-1, the TC
# packet stream synchroniser of the packet profile, and the link profile loaded from spacecraft
# data (docs/link.md).
target_sources(artss_core PRIVATE lk_code.c lk_pn.c lk_tmframe.c lk_tcframe.c lk_cltu.c lk_farm.c
               lk_pktsync.c lk_profile.c lk_link.c lk_demux.c lk_pus.c lk_rs.c)

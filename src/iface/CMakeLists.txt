target_sources(artss_core PRIVATE ttc.c xpd.c xpd_proto.c xpd_serial.c)

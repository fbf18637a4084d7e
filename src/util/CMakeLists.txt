target_sources(artss_core PRIVATE strbuf.c ioloop.c conn.c fconf.c xmlesc.c)

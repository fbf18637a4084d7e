target_sources(artss_core PRIVATE con_util.c con_users.c con_server.c con_ws.c con_static.c con_dict.c con_hist.c con_store.c con_feed.c)
target_link_libraries(artss_core PUBLIC PkgConfig::LWS PkgConfig::SODIUM)

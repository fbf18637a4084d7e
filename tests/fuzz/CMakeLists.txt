# libFuzzer targets of the parsers that take outside input (cmake/fuzz.cmake registers each one
# in CTest for a bounded run and under `make fuzz` for a long one). Each corpus is in corpus/NAME.
set(_c ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
artss_fuzz_target(fuzz_tc_decode fuzz_tc_decode.c CORPUS ${_c}/fuzz_tc_decode)
artss_fuzz_target(fuzz_db_load fuzz_db_load.c CORPUS ${_c}/fuzz_db_load)
# Formats a client or a user hands the simulator: a snapshot file, an event file, the YAML
# configuration, the console's requests.
artss_fuzz_target(fuzz_snap_restore fuzz_snap_restore.c fuzz_sim.c CORPUS ${_c}/fuzz_snap_restore)
artss_fuzz_target(fuzz_evf_load fuzz_evf_load.c fuzz_sim.c CORPUS ${_c}/fuzz_evf_load)
artss_fuzz_target(fuzz_cfg_load fuzz_cfg_load.c CORPUS ${_c}/fuzz_cfg_load)
artss_fuzz_target(fuzz_con_request fuzz_con_request.c CORPUS ${_c}/fuzz_con_request)
# The space link's decoders (CLTU, TC frames and FARM-1, the TM deframer, the TC packet sync).
artss_fuzz_target(fuzz_link_decode fuzz_link_decode.c CORPUS ${_c}/fuzz_link_decode)

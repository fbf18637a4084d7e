# libFuzzer targets of the parsers that take outside input (cmake/fuzz.cmake registers each one
# in CTest for a bounded run and under `make fuzz` for a long one). Each corpus is in corpus/NAME.
set(_c ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
artss_fuzz_target(fuzz_tc_decode fuzz_tc_decode.c CORPUS ${_c}/fuzz_tc_decode)
artss_fuzz_target(fuzz_db_load fuzz_db_load.c CORPUS ${_c}/fuzz_db_load)

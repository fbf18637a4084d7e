# Benchmarks: built with the project, run by `make bench` (bench/run.sh), never by ctest.
add_executable(bench_tmtc bench_tmtc.c)
target_link_libraries(bench_tmtc PRIVATE artss_core)

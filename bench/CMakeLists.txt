# Benchmarks: built with the project, run by `make bench` (bench/run.sh), never by ctest.
add_executable(bench_kernel bench_kernel.c)
target_link_libraries(bench_kernel PRIVATE artss_core)
add_executable(bench_tmtc bench_tmtc.c)
target_link_libraries(bench_tmtc PRIVATE artss_core)
add_executable(bench_fdm bench_fdm.c)
target_link_libraries(bench_fdm PRIVATE fdm_harness)
add_executable(bench_eps bench_eps.c)
target_link_libraries(bench_eps PRIVATE artss_core)

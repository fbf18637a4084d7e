# Benchmarks: built with the project, run by `make bench` (bench/run.sh), never by ctest.

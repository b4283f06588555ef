# Benchmarks: build with the project, run with scripts/bench.sh (never part of ctest).
add_executable(bench_driver_noop driver_noop.cpp)
target_link_libraries(bench_driver_noop PRIVATE fmt::fmt)
add_dependencies(bench_driver_noop pneuma pneuma-selftest)
add_executable(bench_run_timed run_timed.cpp)
target_link_libraries(bench_run_timed PRIVATE fmt::fmt)

# Benchmarks: build with the project, run with scripts/bench.sh (never part of ctest).
add_executable(bench_driver_noop driver_noop.cpp)
target_link_libraries(bench_driver_noop PRIVATE fmt::fmt)
add_dependencies(bench_driver_noop pneuma pneuma-selftest)

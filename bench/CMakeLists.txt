# Benchmarks: build with the project, run with scripts/bench.sh (never part of ctest).
add_executable(bench_driver_noop driver_noop.cpp)
target_link_libraries(bench_driver_noop PRIVATE fmt::fmt)
add_dependencies(bench_driver_noop pneuma pneuma-selftest)
add_executable(bench_run_timed run_timed.cpp)
target_link_libraries(bench_run_timed PRIVATE fmt::fmt)
add_executable(bench_bare_make_mesh3 bare_make_mesh3.cpp ${PROJECT_SOURCE_DIR}/stages/mesh/mesh_setup.cpp)
target_include_directories(bench_bare_make_mesh3 PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/stages)
target_link_libraries(bench_bare_make_mesh3 PRIVATE pneuma_tissue_mesh pneuma_imaging pneuma_io pneuma_stage_catalog fmt::fmt)

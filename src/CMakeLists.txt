configure_file(core/version.h.in ${CMAKE_BINARY_DIR}/generated/core/version.h @ONLY)

add_library(pneuma_core STATIC
  core/atomic_output.cpp core/hash.cpp core/log.cpp core/paths.cpp core/progress.cpp core/stage_spec.cpp)
target_include_directories(pneuma_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(pneuma_core PUBLIC fmt::fmt OpenSSL::Crypto Threads::Threads)
pneuma_warnings(pneuma_core)

add_library(pneuma_io STATIC io/yaml_reader.cpp io/params.cpp io/stage_cli.cpp)
target_link_libraries(pneuma_io PUBLIC pneuma_core yaml-cpp nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11)
pneuma_warnings(pneuma_io)

add_library(pneuma_driver STATIC
  driver/pipeline.cpp driver/job_graph.cpp driver/state.cpp driver/staleness.cpp driver/executor.cpp driver/lock.cpp)
target_link_libraries(pneuma_driver PUBLIC pneuma_io pneuma_stage_catalog)
pneuma_warnings(pneuma_driver)

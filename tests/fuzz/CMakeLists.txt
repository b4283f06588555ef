# Fuzz targets for the readers of user-written text (issue 11): pipeline.yaml, the label map,
# landmark pairs (DIR-Lab, CSV) and landmarks.json. One source per reader, built two ways:
#  - every build links it with replay_main.cpp and replays its seeds and every input that once
#    crashed it (regressions/): ctest Fuzz.<target>.Replay, label unit, in CI;
#  - PNEUMA_FUZZ=ON (clang) links it with libFuzzer: ctest Fuzz.<target>, label fuzz, runs it for
#    PNEUMA_FUZZ_SECONDS (scripts/fuzz.sh).
set(PNEUMA_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test runs (PNEUMA_FUZZ=ON)")
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

function(pneuma_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS;EXTRA_SEEDS" ${ARGN})
  set(seeds ${fuzz_dir}/seeds/${name})
  set(regressions ${fuzz_dir}/regressions/${name})
  add_executable(replay_${name} ${name}_fuzz.cpp replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE ${ARG_LIBS})
  pneuma_warnings(replay_${name})
  add_test(NAME Fuzz.${name}.Replay COMMAND replay_${name} ${seeds} ${regressions} ${ARG_EXTRA_SEEDS})
  set_tests_properties(Fuzz.${name}.Replay PROPERTIES LABELS unit)
  if(PNEUMA_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(pneuma_fuzzers fuzz_${name})
    add_test(NAME Fuzz.${name}
             COMMAND ${fuzz_dir}/run_fuzz.sh $<TARGET_FILE:fuzz_${name}> ${seeds} ${regressions} ${fuzz_dir}/${name}.dict
                     ${CMAKE_BINARY_DIR}/fuzz/${name} ${PNEUMA_FUZZ_SECONDS} ${ARG_EXTRA_SEEDS})
    math(EXPR timeout "${PNEUMA_FUZZ_SECONDS} + 120")
    set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  endif()
endfunction()

if(PNEUMA_FUZZ)
  add_custom_target(pneuma_fuzzers)
endif()
pneuma_fuzz_target(pipeline_yaml LIBS pneuma_driver EXTRA_SEEDS ${PROJECT_SOURCE_DIR}/pipeline.yaml)
pneuma_fuzz_target(label_map LIBS pneuma_label_import)
pneuma_fuzz_target(landmark_pairs LIBS pneuma_measure)
pneuma_fuzz_target(landmarks_json LIBS pneuma_measure pneuma_anatomy)

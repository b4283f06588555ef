#pragma once
// The three inputs every consumer of a solve scenario reads (pneuma-solve, pneuma-export-febio,
// bench_factorisation): the scenario YAML, the fibres stage's model.vtu and landmarks.json, made
// into the mechanics model. Errors name the file.
#include <filesystem>

#include "simulation/model_builder.h"
#include "simulation/scenario.h"

namespace pneuma::simulation {

struct SolveCase {
  Scenario scenario;
  BuiltModel built;
};

SolveCase read_solve_case(const std::filesystem::path& model, const std::filesystem::path& landmarks, const std::filesystem::path& scenario);

}  // namespace pneuma::simulation

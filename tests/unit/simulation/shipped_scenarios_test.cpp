// Every scenario the project ships (config/scenarios/, which pipeline.yaml runs) reads without
// an error, so a typo in one fails here instead of half an hour into `pneuma run`.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/yaml_reader.h"
#include "simulation/scenario.h"

namespace fs = std::filesystem;
using namespace pneuma;

TEST(ShippedScenarios, EveryOneReads) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(PNEUMA_SOURCE_DIR) / "config" / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(simulation::read_scenario(YamlDocument::load_file(e.path())));
    ++n;
  }
  EXPECT_GT(n, 20);
}

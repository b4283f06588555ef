#include "driver/pipeline.h"

#include <gtest/gtest.h>

#include "test_support.h"

using namespace pneuma;
using namespace pneuma::driver;

namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_pipeline(yaml, "pipeline.yaml", "/tmp");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kGood = R"(pneuma: 1
output_root: results
cases:
  p1: {seg: a.txt}
steps:
  first:
    stage: selftest
    inputs: {source: "${case.seg}"}
    outputs: {result: first.txt}
    params: {message: "hi"}
  second:
    stage: selftest
    matrix: {mode: [x, y]}
    inputs: {source: "${first.result}"}
    outputs: {result: "second/${matrix.mode}.txt"}
targets:
  all: [second]
default: [all]
)";

}  // namespace

TEST(Pipeline, ParsesCasesStepsTargets) {
  const Pipeline p = parse_pipeline(kGood, "pipeline.yaml", "/work/proj");
  EXPECT_EQ(p.output_root, std::filesystem::path("/work/proj/results"));
  ASSERT_EQ(p.cases.size(), 1u);
  EXPECT_EQ(p.cases[0].inputs.at("seg"), "a.txt");
  ASSERT_EQ(p.steps.size(), 2u);
  EXPECT_EQ(p.steps[0].stage->name, "selftest");
  EXPECT_EQ(p.steps[1].matrix.at(0).second, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(p.default_targets, std::vector<std::string>{"all"});
}

TEST(Pipeline, SchemaErrorsHaveFileLineColumnKeyAndExpectation) {
  EXPECT_EQ(error_of("cases: {a: {}}\nsteps: {}\ncolour: red\n"),
            "pipeline.yaml:3:1: pipeline: unknown key 'colour' (expected one of: pneuma, output_root, cases, steps, targets, default)");
  EXPECT_EQ(error_of("cases: {a: {}}\nsteps:\n  s:\n    stage: shell\n"),
            "pipeline.yaml:4:12: step 's': unknown stage 'shell' (Pneuma's stages: labels, mesh, fibres, solve, export-febio, sweep, cpr-study, register, measure, report, phantom, selftest)");
  EXPECT_EQ(error_of("cases: {a: {}}\nsteps:\n  s:\n    outputs: {result: x}\n"),
            "pipeline.yaml:4:5: step 's': missing required key 'stage'");
  EXPECT_EQ(error_of("cases: {a: {}}\nsteps:\n  s:\n    stage: selftest\n    outputs: {result: x}\n    params: {sleep_ms: soon}\n"),
            "(no error)");  // parameters are checked when jobs are built (see JobGraph tests)
  EXPECT_EQ(error_of("cases: {a: {}}\nsteps:\n  s:\n    stage: selftest\n    outputs: {result: x, extra: y}\n"),
            "pipeline.yaml:5:26: step 's': stage 'selftest' has no output 'extra' (outputs: result)");
  EXPECT_EQ(error_of("cases: {a: {}}\nsteps:\n  s:\n    stage: selftest\n"),
            "pipeline.yaml:4:5: step 's': stage 'selftest' needs output 'result' (the output text file)");
  EXPECT_EQ(error_of("cases: [a, b]\nsteps: {}\n"),
            "pipeline.yaml:1:8: cases: expected a mapping (key: value), found a list");
  EXPECT_EQ(error_of("cases: {a: {}}\nsteps: {s: {stage: selftest, outputs: {result: x}}}\ndefault: [nope]\n"),
            "pipeline.yaml:3:10: default: unknown step or target 'nope'");
  EXPECT_EQ(error_of("cases: {'../x': {}}\nsteps: {}\n"),
            "pipeline.yaml:1:9: case name '../x': use only letters, digits, '_', '-' and '.'");
  EXPECT_NE(error_of("cases: {a: {}\n").find("pipeline.yaml:"), std::string::npos);
}

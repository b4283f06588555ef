#include "io/params.h"

#include <gtest/gtest.h>

using namespace pneuma;

namespace {

StageSpec demo_spec() {
  return StageSpec{
      .name = "demo",
      .version = "1",
      .summary = "demo",
      .inputs = {},
      .outputs = {},
      .params = {
          {.name = "spacing", .type = ParamSpec::Type::Number, .default_json = "2", .help = "mm", .min = 0.1, .max = 10},
          {.name = "mode", .type = ParamSpec::Type::String, .default_json = "\"fast\"", .help = "",
           .choices = {"fast", "exact"}},
          {.name = "count", .type = ParamSpec::Type::Integer, .default_json = "", .help = "required"},
      }};
}

std::string error_of(const StageSpec& spec, const std::string& yaml) {
  try {
    const YamlDocument doc = YamlDocument::load_string(yaml, "p.yaml");
    canonical_params(spec, doc, doc.root());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Params, DefaultsFilledAndCanonicalRegardlessOfSpelling) {
  const StageSpec spec = demo_spec();
  const YamlDocument a = YamlDocument::load_string("count: 3\n", "a");
  const YamlDocument b = YamlDocument::load_string("{mode: fast, spacing: 2.0, count: 3}", "b");
  const auto pa = canonical_params(spec, a, a.root());
  const auto pb = canonical_params(spec, b, b.root());
  EXPECT_EQ(canonical_text(pa), R"({"count":3,"mode":"fast","spacing":2.0})");
  EXPECT_EQ(params_hash(pa), params_hash(pb));
}

TEST(Params, ErrorsNameTheParameterAndPosition) {
  const StageSpec spec = demo_spec();
  EXPECT_EQ(error_of(spec, "count: 3\nspacin: 1\n"), "p.yaml:2:1: unknown parameter 'spacin' for stage 'demo' (known: spacing, mode, count)");
  EXPECT_EQ(error_of(spec, "count: 3\nspacing: 20\n"), "p.yaml:2:10: parameter 'spacing': 20 is above the maximum 10");
  EXPECT_EQ(error_of(spec, "count: 3\nspacing: nan\n"), "p.yaml:2:10: parameter 'spacing': expected a finite number, found 'nan'");
  EXPECT_EQ(error_of(spec, "count: 3\nmode: slow\n"), "p.yaml:2:7: parameter 'mode': 'slow' is not one of: fast, exact");
  EXPECT_NE(error_of(spec, "spacing: 1\n").find("needs parameter 'count'"), std::string::npos);
}

TEST(Params, CommandLineOverride) {
  const StageSpec spec = demo_spec();
  const YamlDocument doc = YamlDocument::load_string("count: 3", "a");
  auto p = canonical_params(spec, doc, doc.root());
  apply_param_override(spec, p, "spacing=1.5");
  EXPECT_EQ(p["spacing"], 1.5);
  EXPECT_THROW(apply_param_override(spec, p, "nothing=1"), UsageError);
  EXPECT_THROW(apply_param_override(spec, p, "spacing"), UsageError);
}

#include "io/yaml_reader.h"

#include <gtest/gtest.h>

using namespace pneuma;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(YamlReader, InvalidYamlReportsLineAndColumn) {
  const std::string msg = error_of([] { YamlDocument::load_string("a: 1\nb: [1, 2\n", "p.yaml"); });
  EXPECT_NE(msg.find("p.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
}

TEST(YamlReader, UnknownKeyPointsAtTheKey) {
  const YamlDocument doc = YamlDocument::load_string("alpha: 1\n  \nbeta: 2\n", "f.yaml");
  const std::string msg = error_of([&] { doc.allow_keys(doc.root(), {"alpha"}, "top"); });
  EXPECT_EQ(msg, "f.yaml:3:1: top: unknown key 'beta' (expected one of: alpha)");
}

TEST(YamlReader, TypeErrorsSayWhatWasExpected) {
  const YamlDocument doc = YamlDocument::load_string("n: abc\nb: maybe\nx: nan\nl: {a: 1}\ni: 1.5\n", "t.yaml");
  EXPECT_EQ(error_of([&] { doc.as_number(doc.root()["n"], "n"); }), "t.yaml:1:4: n: expected a number, found 'abc'");
  EXPECT_EQ(error_of([&] { doc.as_bool(doc.root()["b"], "b"); }), "t.yaml:2:4: b: expected true or false, found 'maybe'");
  EXPECT_EQ(error_of([&] { doc.as_number(doc.root()["x"], "x"); }), "t.yaml:3:4: x: expected a finite number, found 'nan'");
  EXPECT_EQ(error_of([&] { doc.as_string(doc.root()["l"], "l"); }), "t.yaml:4:4: l: expected a string, found a mapping");
  EXPECT_EQ(error_of([&] { doc.as_integer(doc.root()["i"], "i"); }), "t.yaml:5:4: i: expected an integer, found '1.5'");
}

TEST(YamlReader, MissingRequiredKey) {
  const YamlDocument doc = YamlDocument::load_string("x:\n  a: 1\n", "m.yaml");
  EXPECT_EQ(error_of([&] { doc.required(doc.root()["x"], "stage", "step 'x'"); }),
            "m.yaml:2:3: step 'x': missing required key 'stage'");
}

TEST(YamlReader, ToJsonKeepsQuotedStringsAsStrings) {
  const YamlDocument doc = YamlDocument::load_string("a: 1\nb: '1'\nc: 2.5\nd: true\ne: [x, 3]\n", "j.yaml");
  const auto j = doc.to_json(doc.root());
  EXPECT_EQ(j["a"], 1);
  EXPECT_EQ(j["b"], "1");
  EXPECT_EQ(j["c"], 2.5);
  EXPECT_EQ(j["d"], true);
  EXPECT_EQ(j["e"][0], "x");
  EXPECT_EQ(j["e"][1], 3);
}

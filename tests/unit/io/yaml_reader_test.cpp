#include "io/yaml_reader.h"

#include <gtest/gtest.h>

#include "core/utf8.h"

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

// Found by the pipeline.yaml fuzzer: a Latin-1 byte passed yaml-cpp and failed later, where
// parameters become JSON, as "[json.exception.type_error.316] invalid UTF-8 byte" naming no file.
TEST(YamlReader, TextThatIsNotUtf8IsNamedByLineAndColumn) {
  EXPECT_EQ(error_of([] { YamlDocument::load_string("a: 1\nname: M\xFCller\n", "p.yaml"); }),
            "p.yaml:2:8: not UTF-8 text (byte 0xFC): save the file as UTF-8");
  EXPECT_EQ(error_of([] { YamlDocument::load_string("\xFF", "p.yaml"); }), "p.yaml:1:1: not UTF-8 text (byte 0xFF): save the file as UTF-8");
  EXPECT_EQ(error_of([] { YamlDocument::load_string("name: M\xC3\xBCller \xE2\x82\xAC \xF0\x9F\x98\x80\n", "p.yaml"); }), "(no error)");
}

TEST(Utf8, RefusesOverlongSurrogateTruncatedAndOutOfRangeSequences) {
  EXPECT_FALSE(first_invalid_utf8("plain \xC3\xBC \xE2\x82\xAC \xF4\x8F\xBF\xBF"));
  EXPECT_EQ(first_invalid_utf8("a\xC0\xAF"), 1u);          // overlong '/'
  EXPECT_EQ(first_invalid_utf8("ab\xED\xA0\x80"), 2u);     // UTF-16 surrogate
  EXPECT_EQ(first_invalid_utf8("\xE2\x82"), 0u);            // truncated
  EXPECT_EQ(first_invalid_utf8("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(first_invalid_utf8("x\x80"), 1u);               // a lone continuation byte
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

// The stage contract, checked on pneuma-selftest: help, version, parameters, atomic outputs,
// provenance sidecars, exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/hash.h"
#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::read_text;
using pneuma::test::TempDir;
using pneuma::test::write_text;

namespace {
ProcessResult selftest(const TempDir& dir, std::vector<std::string> args) {
  return pneuma::test::run_bin("pneuma-selftest", std::move(args), dir.path());
}
}  // namespace

TEST(StageContract, HelpListsPortsAndEveryParameter) {
  TempDir dir;
  const ProcessResult r = selftest(dir, {"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"--source", "--result", "--params", "--set", "message", "sleep_ms", "fail", "crash", "rendezvous",
                           "Exit codes"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
  EXPECT_EQ(selftest(dir, {"--version"}).exit_code, 0);
}

TEST(StageContract, WritesOutputAndProvenanceSidecar) {
  TempDir dir;
  write_text(dir / "in.txt", "payload");
  write_text(dir / "p.yaml", "message: 'hello '\n");
  const ProcessResult r = selftest(dir, {"--source", "in.txt", "--result", "o/out.txt", "--params", "p.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(dir / "o/out.txt"), "hello payload");
  const auto meta = nlohmann::json::parse(read_text(dir / "o/out.txt.meta.json"));
  EXPECT_EQ(meta["stage"], "selftest");
  EXPECT_EQ(meta["stage_version"], "1");
  EXPECT_EQ(meta["params"]["message"], "hello ");
  EXPECT_EQ(meta["inputs"]["source"][0]["sha256"], pneuma::sha256_hex("payload"));
  EXPECT_EQ(meta["params_hash"].get<std::string>().size(), 64u);
}

TEST(StageContract, FailureLeavesTheGoodOutputUntouched) {
  TempDir dir;
  write_text(dir / "out.txt", "good");
  ProcessResult r = selftest(dir, {"--result", "out.txt", "--set", "fail=true"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("pneuma-selftest: error: failing as asked"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "out.txt"), "good");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(StageContract, BadUsageExits2WithAClearMessage) {
  TempDir dir;
  ProcessResult r = selftest(dir, {"--result", "o.txt", "--set", "sleep_ms=-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("sleep_ms"), std::string::npos) << r.output;
  r = selftest(dir, {"--result", "o.txt", "--source", "missing.txt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("input --source missing.txt: no such file"), std::string::npos) << r.output;
  write_text(dir / "p.yaml", "mesage: hi\n");
  r = selftest(dir, {"--result", "o.txt", "--params", "p.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("p.yaml:1:1: unknown parameter 'mesage'"), std::string::npos) << r.output;
  r = selftest(dir, {});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "o.txt"));
  write_text(dir / "same.txt", "x");
  r = selftest(dir, {"--source", "same.txt", "--result", "same.txt"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("would overwrite input"), std::string::npos) << r.output;
}

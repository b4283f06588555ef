// pneuma-phantom as a user runs it: every parameter documented, the same output bytes for the
// same parameters, bad parameters refused with nothing written.
#include <gtest/gtest.h>

#include <map>

#include "catalog.h"
#include "core/hash.h"
#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace {

ProcessResult phantom(const TempDir& dir, std::vector<std::string> args) {
  return pneuma::test::run_bin("pneuma-phantom", std::move(args), dir.path());
}

std::map<std::string, std::string> tree_hashes(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = pneuma::sha256_file(e.path());
  return out;
}

const std::vector<std::string> kSmall = {"--set", "spacing=6", "--set", "phases=2", "--set", "supersampling=1"};

}  // namespace

TEST(PhantomStage, HelpDocumentsEveryParameter) {
  TempDir dir;
  const ProcessResult r = phantom(dir, {"--help"});
  ASSERT_EQ(r.exit_code, 0);
  for (const auto& p : pneuma::phantom_stage_spec().params) EXPECT_NE(r.output.find(p.name), std::string::npos) << p.name;
  for (const char* port : {"--segmentation", "--ct", "--fourdct", "--report", "--pictures"})
    EXPECT_NE(r.output.find(port), std::string::npos) << port;
}

TEST(PhantomStage, SameParametersGiveIdenticalFiles) {
  TempDir dir;
  for (const char* run : {"a", "b"}) {
    std::vector<std::string> args = {"--segmentation", std::string(run) + "/seg.nii.gz", "--ct", std::string(run) + "/ct.nii.gz",
                                     "--fourdct", std::string(run) + "/4dct", "--report", std::string(run) + "/report.json", "-q"};
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    const ProcessResult r = phantom(dir, args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto a = tree_hashes(dir / "a"), b = tree_hashes(dir / "b");
  // segmentation, ct, report and their sidecars, the 4dct sidecar, and in 4dct: 2 phases x
  // (CT, labels, displacement) + ground_truth.json
  EXPECT_EQ(a.size(), 14u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.at("ct.nii.gz"), a.at("4dct/phase_00.nii.gz")) << "the reference CT is phase 0";
}

TEST(PhantomStage, BadParametersAreRefusedAndNothingIsWritten) {
  TempDir dir;
  ProcessResult r = phantom(dir, {"--segmentation", "s.nii.gz", "--ct", "c.nii.gz", "--set", "spacing=0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("spacing"), std::string::npos) << r.output;
  r = phantom(dir, {"--segmentation", "s.nii.gz", "--ct", "c.nii.gz", "--fourdct", "d", "--set", "phases=0", "--set", "spacing=8"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("phases"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir.path())) << "a refused run leaves nothing behind";
}

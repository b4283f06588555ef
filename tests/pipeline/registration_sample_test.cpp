// The registration goals of issue 10 on the sample's 10-phase 4D-CT, as the pipeline runs it
// (pipeline.yaml's register_fourdct, the stage's defaults: warm-started demons): against the
// phantom's ground truth, the mean error in the lungs and in the chest wall at most 1.5 mm in
// every phase, the rib angles within 0.5 deg, and D/D1 on L2 and L3 within 0.1 in every phase
// whose D1 is over 3 mm (D read off the phase images, docs/measure.md; below that a tenth of a
// voxel in D is a tenth of the ratio; L3 misses this coarser mesh's diaphragm, the truth's too). Slow (about 6 min on 2 cores): labelled slow.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace pneuma {
namespace {

nlohmann::json read_json(const fs::path& f) { return nlohmann::json::parse(test::read_text(f)); }

TEST(RegistrationSample, MeetsTheErrorAndRibAngleGoalsInEveryPhase) {
  TempDir d;
  auto run = [&](const std::string& bin, std::vector<std::string> args) {
    const ProcessResult r = test::run_bin(bin, std::move(args), d.path());
    ASSERT_EQ(r.exit_code, 0) << bin << ": " << r.output;
  };
  // the sample's phantom again (deterministic: the committed sample), with its ground-truth fields
  run("pneuma-phantom", {"--segmentation", "seg.nii.gz", "--ct", "ct.nii.gz", "--fourdct", "4dct", "-q"});
  run("pneuma-labels", {"--segmentation", "seg.nii.gz", "--ct", "ct.nii.gz", "--tissue", "tissue.nii.gz", "--labels", "labels.json", "-q"});
  run("pneuma-register", {"--fourdct", "4dct", "--tissue", "tissue.nii.gz", "--truth", "4dct", "--fields", "registered", "--report", "registration.json", "-q"});
  const auto report = read_json(d.path() / "registration.json");
  ASSERT_EQ(report["phases"].size(), 10u);
  double worst_lungs = 0, worst_wall = 0;
  for (const auto& ph : report["phases"]) {
    worst_lungs = std::max(worst_lungs, ph["error_lungs"]["mean_mm"].get<double>());
    worst_wall = std::max(worst_wall, ph["error_chest_wall"]["mean_mm"].get<double>());
  }
  std::cout << "largest mean error over the phases: lungs " << worst_lungs << " mm, chest wall " << worst_wall << " mm\n";
  EXPECT_LE(worst_lungs, 1.5);
  EXPECT_LE(worst_wall, 1.5);
  // rib angles through the registered fields against the ground truth's, ribs 2-9 both sides
  run("pneuma-mesh", {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", "mesh.vtu", "--surfaces", "s.vtp", "--set", "size_scale=2",
                      "--set", "enforce_gates=false", "-q"});
  run("pneuma-fibres", {"--mesh", "mesh.vtu", "--tissue", "tissue.nii.gz", "--model", "model.vtu", "--landmarks", "landmarks.json", "-q"});
  run("pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--fields", "4dct", "--tissue", "tissue.nii.gz", "--metrics", "4dct.json", "-q"});
  run("pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--fields", "registered", "--fourdct", "4dct", "--tissue", "tissue.nii.gz",
                         "--metrics", "registered.json", "-q"});
  const auto truth = read_json(d.path() / "4dct.json")["peak"], registered = read_json(d.path() / "registered.json")["peak"];
  double worst = 0;
  for (const auto& x : registered["ribs"])
    for (const auto& y : truth["ribs"])
      if (x["side"] == y["side"] && x["index"] == y["index"] && x["index"].get<int>() >= 2 && x["index"].get<int>() <= 9)
        worst = std::max({worst, std::abs(x["theta_deg"].get<double>() - y["theta_deg"].get<double>()), std::abs(x["omega_deg"].get<double>() - y["omega_deg"].get<double>())});
  std::cout << "rib angles at end-inspiration: largest difference " << worst << " deg; D/D1 on L2 " << registered["D_over_D1"]["L2"] << " (truth "
            << truth["D_over_D1"]["L2"] << "), on L3 " << registered["D_over_D1"]["L3"] << " (truth " << truth["D_over_D1"]["L3"] << ")\n";
  EXPECT_LT(worst, 0.5);
  const auto truth_frames = read_json(d.path() / "4dct.json")["frames"], frames = read_json(d.path() / "registered.json")["frames"];
  ASSERT_EQ(frames.size(), truth_frames.size());
  double worst_ratio = 0;
  int compared = 0;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (truth_frames[f]["D_mm"]["L1"].get<double>() <= 3) continue;
    for (const char* line : {"L2", "L3"}) {
      if (truth_frames[f]["D_over_D1"][line].is_null()) continue;  // this coarse mesh's L3 misses the diaphragm (truth null too)
      ++compared;
      const double error = std::abs(frames[f]["D_over_D1"][line].get<double>() - truth_frames[f]["D_over_D1"][line].get<double>());
      worst_ratio = std::max(worst_ratio, error);
      EXPECT_LE(error, 0.1) << frames[f]["name"] << " " << line;
    }
  }
  std::cout << "D/D1 on L2 and L3, " << compared << " values in the phases with D1 over 3 mm: largest difference " << worst_ratio << "\n";
  EXPECT_GE(compared, 5);
}

}  // namespace
}  // namespace pneuma

// The registration goals of issue 10 on the sample's 10-phase 4D-CT, as the pipeline runs it
// (pipeline.yaml's register_fourdct, the stage's defaults: warm-started demons): against the
// phantom's ground truth, the mean error in the lungs and in the chest wall at most 1.5 mm in
// every phase, and the rib angles within 0.5 deg. Slow (about 6 min on 2 cores): labelled slow.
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
  for (const char* which : {"4dct", "registered"})
    run("pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--fields", which, "--tissue", "tissue.nii.gz", "--metrics",
                           std::string(which) + ".json", "-q"});
  const auto truth = read_json(d.path() / "4dct.json")["peak"], registered = read_json(d.path() / "registered.json")["peak"];
  double worst = 0;
  for (const auto& x : registered["ribs"])
    for (const auto& y : truth["ribs"])
      if (x["side"] == y["side"] && x["index"] == y["index"] && x["index"].get<int>() >= 2 && x["index"].get<int>() <= 9)
        worst = std::max({worst, std::abs(x["theta_deg"].get<double>() - y["theta_deg"].get<double>()), std::abs(x["omega_deg"].get<double>() - y["omega_deg"].get<double>())});
  std::cout << "rib angles at end-inspiration: largest difference " << worst << " deg; D/D1 on L2 " << registered["D_over_D1"]["L2"] << " (truth "
            << truth["D_over_D1"]["L2"] << "), on L3 " << registered["D_over_D1"]["L3"] << " (truth " << truth["D_over_D1"]["L3"] << ")\n";
  EXPECT_LT(worst, 0.5);
  EXPECT_NEAR(registered["D_over_D1"]["L2"].get<double>(), truth["D_over_D1"]["L2"].get<double>(), 0.1);
}

}  // namespace
}  // namespace pneuma

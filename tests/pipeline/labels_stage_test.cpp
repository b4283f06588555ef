// pneuma-labels as a user runs it: outputs, bad inputs refused with nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "catalog.h"
#include "core/volume.h"
#include "imaging/image_io.h"
#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace {

ProcessResult labels(const TempDir& dir, std::vector<std::string> args) {
  return pneuma::test::run_bin("pneuma-labels", std::move(args), dir.path());
}

fs::path sample(const std::string& name) { return fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom" / name; }

void expect_refused(const TempDir& dir, const std::vector<std::string>& inputs, const std::string& message) {
  std::vector<std::string> args = inputs;
  for (const char* a : {"--tissue", "o/tissue.nii.gz", "--labels", "o/labels.json", "--report", "o/report.json"}) args.push_back(a);
  const ProcessResult r = labels(dir, args);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.signal, 0) << "crashed";
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected: " << message << "\n" << r.output;
  EXPECT_FALSE(fs::exists(dir / "o/tissue.nii.gz"));
  EXPECT_FALSE(fs::exists(dir / "o/labels.json"));
}

}  // namespace

TEST(LabelsStage, SamplePhantomGivesTissueLabelsJsonReportAndOverlays) {
  TempDir dir;
  const ProcessResult r = labels(dir, {"--segmentation", sample("segmentation.nii.gz").string(), "--ct", sample("ct.nii.gz").string(),
                                       "--tissue", "o/tissue.nii.gz", "--labels", "o/labels.json", "--report", "o/report.json",
                                       "--overlays", "o/overlays", "--set", "spacing=2", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto tissue = pneuma::imaging::read_labels(dir / "o/tissue.nii.gz");
  EXPECT_DOUBLE_EQ(tissue.grid.spacing.x(), 2.0);
  const auto lj = nlohmann::json::parse(pneuma::test::read_text(dir / "o/labels.json"));
  bool has_tendon = false;
  for (const auto& l : lj["labels"]) has_tendon |= l["tissue"] == "central_tendon";
  EXPECT_TRUE(has_tendon);
  const auto rep = nlohmann::json::parse(pneuma::test::read_text(dir / "o/report.json"));
  EXPECT_TRUE(rep["missing"].empty());
  EXPECT_EQ(rep["volumes"]["external_intercostal_left_5"]["origin"], "derived");
  EXPECT_EQ(rep["volumes"]["rib_left_5"]["origin"], "imported");
  for (const char* png : {"axial.png", "coronal.png", "sagittal_right.png"}) EXPECT_TRUE(fs::exists(dir / "o/overlays" / png)) << png;
}

TEST(LabelsStage, BadInputsAreRefusedClearlyAndNothingIsWritten) {
  TempDir dir;
  pneuma::Grid g;
  g.size = {8, 8, 8};
  pneuma::imaging::write_float(pneuma::Volume<float>(g, 2.0f), dir / "float.nii.gz");
  expect_refused(dir, {"--segmentation", "float.nii.gz"}, "float.nii.gz: voxels are float values; a label volume must hold integers");
  pneuma::imaging::write_labels(pneuma::LabelVolume(g, 0), dir / "empty.nii.gz");
  expect_refused(dir, {"--segmentation", "empty.nii.gz"}, "empty.nii.gz: the segmentation is empty");
  pneuma::LabelVolume odd(g, 0);
  odd.at(2, 2, 2) = 200;
  pneuma::imaging::write_labels(odd, dir / "odd.nii.gz");
  expect_refused(dir, {"--segmentation", "odd.nii.gz"}, "label ids unknown to the map (TotalSegmentator total): 200");
  pneuma::test::write_text(dir / "broken.nii.gz", "\x1f\x8b garbage");
  expect_refused(dir, {"--segmentation", "broken.nii.gz"}, "broken.nii.gz");
  expect_refused(dir, {"--segmentation", sample("segmentation.nii.gz").string(), "--ct", "float.nii.gz"},
                 "are on different grids");
  pneuma::test::write_text(dir / "map.yaml", "labels:\n  1: {tissue: lung}\n");
  expect_refused(dir, {"--segmentation", "odd.nii.gz", "--label_map", "map.yaml"}, "map.yaml:2:6: label 1: a lung needs side");
}

TEST(LabelsStage, HelpDocumentsEveryParameter) {
  TempDir dir;
  const ProcessResult r = labels(dir, {"--help"});
  ASSERT_EQ(r.exit_code, 0);
  for (const auto& p : pneuma::labels_stage_spec().params) EXPECT_NE(r.output.find(p.name), std::string::npos) << p.name;
}

// pneuma-mesh on the thorax phantom (through pneuma-labels, as the pipeline runs it) and on the
// completed real TotalSegmentator lower thorax: every quality gate, the anatomy's pieces, pictures.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "anatomy/label_schema.h"
#include "core/hash.h"
#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;
namespace schema = pneuma::schema;

namespace {

ProcessResult run(const TempDir& dir, const std::string& bin, std::vector<std::string> args) {
  return pneuma::test::run_bin(bin, std::move(args), dir.path());
}

nlohmann::json report(const TempDir& dir, const std::string& name) {
  return nlohmann::json::parse(pneuma::test::read_text(dir / name));
}

void expect_every_gate_passed(const nlohmann::json& rep) {
  ASSERT_EQ(rep["gates"].size(), 7u);
  for (const auto& g : rep["gates"]) EXPECT_TRUE(g["passed"].get<bool>()) << g["gate"] << ": " << g["detail"];
  EXPECT_TRUE(rep["gates_failed"].empty());
}

}  // namespace

TEST(MeshPhantom, EveryGatePassesOnTheSampleAndTheAnatomyIsWhole) {
  TempDir dir;
  const fs::path sample = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";
  ProcessResult r = run(dir, "pneuma-labels",
                        {"--segmentation", (sample / "segmentation.nii.gz").string(), "--ct", (sample / "ct.nii.gz").string(),
                         "--tissue", "tissue.nii.gz", "--labels", "labels.json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(dir, "pneuma-mesh",
          {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", "mesh.vtu", "--surfaces", "surfaces.vtp", "--report",
           "mesh_report.json", "--pictures", "pictures"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rep = report(dir, "mesh_report.json");
  expect_every_gate_passed(rep);
  // about the thesis's scale (424,304 tetrahedra, 92,841 nodes) at size_scale 1
  EXPECT_GT(rep["cells"].get<int>(), 300000);
  EXPECT_LT(rep["cells"].get<int>(), 800000);
  EXPECT_GE(rep["dihedral_deg"]["min"].get<double>(), 5.0);
  const auto& labels = rep["labels"];
  for (int side : {1, -1}) {
    for (int k = 1; k <= 12; ++k) EXPECT_EQ(labels[schema::label_name(schema::rib(side, k))]["components"], 1) << k;
    for (int k = 1; k <= 10; ++k) {
      EXPECT_EQ(labels[schema::label_name(schema::external_intercostal(side, k))]["components"], 1) << k;
      EXPECT_EQ(labels[schema::label_name(schema::internal_intercostal(side, k))]["components"], 1) << k;
    }
    EXPECT_EQ(labels[schema::label_name(schema::pleura(side))]["components"], 1);
    EXPECT_EQ(labels[schema::label_name(schema::lung(side))]["components"], 1);
  }
  // volumes of the structures at least three voxels thick, against their voxels
  for (const auto& [name, d] : rep["domains"].items()) {
    if (d["volume_gated"].get<bool>()) {
      EXPECT_NEAR(d["volume_ratio"].get<double>(), 1.0, 0.05) << name;
    }
  }
  for (const char* png : {"surfaces_front.png", "surfaces_left.png", "clipped_coronal.png", "clipped_sagittal.png"})
    EXPECT_GT(fs::file_size(dir / "pictures" / png), 50000u) << png;
}

TEST(MeshPhantom, CoarseMeshOfThePhantomRepeatsByteForByte) {
  TempDir dir;
  const fs::path sample = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";
  ProcessResult r = run(dir, "pneuma-labels",
                        {"--segmentation", (sample / "segmentation.nii.gz").string(), "--tissue", "tissue.nii.gz", "--labels",
                         "labels.json", "--set", "spacing=3", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* out : {"a", "b"}) {
    r = run(dir, "pneuma-mesh",
            {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", std::string(out) + "/mesh.vtu", "--surfaces",
             std::string(out) + "/surfaces.vtp", "--set", "size_scale=2", "--set", "enforce_gates=false", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_EQ(pneuma::sha256_file(dir / "a/mesh.vtu"), pneuma::sha256_file(dir / "b/mesh.vtu"));
  EXPECT_EQ(pneuma::sha256_file(dir / "a/surfaces.vtp"), pneuma::sha256_file(dir / "b/surfaces.vtp"));
}

TEST(MeshPhantom, RealTotalSegmentatorLowerThorax) {
  const fs::path data = fs::path(PNEUMA_SOURCE_DIR) / ".." / "shared" / "data" / "totalsegmentator";
  if (!fs::exists(data / "example_seg_fast_force_split.nii.gz")) GTEST_SKIP() << "../shared/data is absent: real-data meshing not tested";
  TempDir dir;
  ProcessResult r = run(dir, "pneuma-labels",
                        {"--segmentation", (data / "example_seg_fast_force_split.nii.gz").string(), "--ct",
                         (data / "example_ct.nii.gz").string(), "--tissue", "tissue.nii.gz", "--labels", "labels.json", "--set",
                         "allow_partial=true", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(dir, "pneuma-mesh",
          {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", "mesh.vtu", "--surfaces", "surfaces.vtp", "--report",
           "mesh_report.json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rep = report(dir, "mesh_report.json");
  expect_every_gate_passed(rep);
  // the lower thorax: lower ribs, their interspaces, the diaphragm and the lung bases
  const auto& labels = rep["labels"];
  for (int side : {1, -1}) {
    EXPECT_GT(labels[schema::label_name(schema::rib(side, 9))]["cells"].get<int>(), 100);
    EXPECT_GT(labels[schema::label_name(schema::external_intercostal(side, 9))]["cells"].get<int>(), 100);
    EXPECT_EQ(labels[schema::label_name(schema::pleura(side))]["components"], 1);
  }
  EXPECT_GT(labels["diaphragm_costal"]["cells"].get<int>(), 1000);
}

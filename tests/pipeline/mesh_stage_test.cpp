// pneuma-mesh as a user runs it, on a labelled sphere in a shell.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "anatomy/label_schema.h"
#include "catalog.h"
#include "core/atomic_output.h"
#include "core/hash.h"
#include "core/volume.h"
#include "imaging/image_io.h"
#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace {

ProcessResult mesh(const TempDir& dir, std::vector<std::string> args) {
  return pneuma::test::run_bin("pneuma-mesh", std::move(args), dir.path());
}

// A right lung (r 20 mm) in soft tissue (r 30 mm), 1.5 mm voxels, with its labels.json.
void write_case(const TempDir& dir) {
  pneuma::Grid g;
  const int n = 46;
  g.size = {n, n, n};
  g.spacing = Eigen::Vector3d::Constant(1.5);
  g.origin = Eigen::Vector3d(-30, 20, -200);
  pneuma::LabelVolume l(g, 0);
  const Eigen::Vector3d c = g.origin + Eigen::Vector3d::Constant(0.5 * (n - 1) * 1.5);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double r = (g.point(i, j, k) - c).norm();
        l.at(i, j, k) = r <= 20 ? pneuma::schema::kLungRight : (r <= 30 ? pneuma::schema::kSoftTissue : 0);
      }
  pneuma::imaging::write_labels(l, dir / "tissue.nii.gz");
  pneuma::write_file_atomic(dir / "labels.json",
                            pneuma::schema::labels_json({pneuma::schema::kSoftTissue, pneuma::schema::kLungRight}).dump(1));
}

const std::vector<std::string> kArgs = {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--set",
                                        "cell_size_by_group={lung: 4, soft_tissue: 4}", "--set", "facet_size=3", "--set",
                                        "facet_distance=0.5", "-q"};

}  // namespace

TEST(MeshStage, MeshesReportsAndRepeatsItselfByteForByte) {
  TempDir dir;
  write_case(dir);
  for (const char* run : {"a", "b"}) {
    std::vector<std::string> args = kArgs;
    if (std::string(run) == "b") args.insert(args.end(), {"--set", "seed=1"});  // another command line, same parameters
    for (const std::string& out : {std::string("--mesh"), std::string(run) + "/mesh.vtu", std::string("--surfaces"),
                                   std::string(run) + "/surfaces.vtp", std::string("--report"), std::string(run) + "/report.json"})
      args.push_back(out);
    const ProcessResult r = mesh(dir, args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  // two separate processes give identical files
  EXPECT_EQ(pneuma::sha256_file(dir / "a/mesh.vtu"), pneuma::sha256_file(dir / "b/mesh.vtu"));
  EXPECT_EQ(pneuma::sha256_file(dir / "a/surfaces.vtp"), pneuma::sha256_file(dir / "b/surfaces.vtp"));
  const auto rep = nlohmann::json::parse(pneuma::test::read_text(dir / "a/report.json"));
  const double lung = rep["labels"]["lung_right"]["volume_mm3"].get<double>();
  EXPECT_NEAR(lung, 4.0 / 3 * 3.14159265358979 * 8000, 0.02 * 4.0 / 3 * 3.14159265358979 * 8000);
  // the default path removes slivers deterministically (sliver_removal.h)
  EXPECT_GE(rep["dihedral_deg"]["min"].get<double>(), 5.0);
  EXPECT_LT(rep["sliver_removal"]["min_dihedral_before_deg"].get<double>(), rep["dihedral_deg"]["min"].get<double>());
  EXPECT_EQ(rep["labels"]["lung_right"]["components"], 1);
  EXPECT_TRUE(rep["gates_failed"].empty());
  for (const auto& g : rep["gates"]) EXPECT_TRUE(g["passed"].get<bool>()) << g["gate"] << ": " << g["detail"];
  for (const char* k : {"cgal", "sliver_removal", "volume_correction"}) EXPECT_GE(rep["time_s"][k].get<double>(), 0.0) << k;
  EXPECT_GT(rep["peak_memory_mib"].get<double>(), 1.0);
}

TEST(MeshStage, QualityGateRefusesSliversAndWritesNothing) {
  TempDir dir;
  write_case(dir);
  std::vector<std::string> args = kArgs;
  // without sliver removal the CGAL refinement's slivers stay, and the 5 degree gate refuses them
  args.insert(args.end(), {"--set", "sliver_target_deg=0", "--mesh", "m.vtu", "--surfaces", "s.vtp", "--report", "r.json"});
  ProcessResult r = mesh(dir, args);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("mesh quality gates not met (nothing written)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("smallest dihedral angle >= 5 deg"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m.vtu"));
  EXPECT_FALSE(fs::exists(dir / "r.json"));
  // enforce_gates=false writes the mesh and lists what failed
  args.insert(args.end(), {"--set", "enforce_gates=false"});
  r = mesh(dir, args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rep = nlohmann::json::parse(pneuma::test::read_text(dir / "r.json"));
  ASSERT_EQ(rep["gates_failed"].size(), 1u);
  EXPECT_NE(rep["gates_failed"][0].get<std::string>().find("smallest dihedral"), std::string::npos);
}

TEST(MeshStage, BadInputIsRefusedClearly) {
  TempDir dir;
  pneuma::Grid g;
  g.size = {8, 8, 8};
  pneuma::imaging::write_labels(pneuma::LabelVolume(g, 0), dir / "empty.nii.gz");
  pneuma::write_file_atomic(dir / "labels.json", pneuma::schema::labels_json({pneuma::schema::kSoftTissue}).dump(1));
  ProcessResult r = mesh(dir, {"--tissue", "empty.nii.gz", "--labels", "labels.json", "--mesh", "m.vtu", "--surfaces", "s.vtp"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("only background, nothing to mesh"), std::string::npos) << r.output;
  pneuma::LabelVolume one(g, 0);
  one.at(4, 4, 4) = pneuma::schema::kHeart;
  pneuma::imaging::write_labels(one, dir / "heart.nii.gz");
  r = mesh(dir, {"--tissue", "heart.nii.gz", "--labels", "labels.json", "--mesh", "m.vtu", "--surfaces", "s.vtp"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("label 3 is in the volume but not in labels.json"), std::string::npos) << r.output;
  pneuma::test::write_text(dir / "junk.json", "{not json");
  r = mesh(dir, {"--tissue", "heart.nii.gz", "--labels", "junk.json", "--mesh", "m.vtu", "--surfaces", "s.vtp"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("junk.json: not a Pneuma labels.json"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m.vtu"));
}

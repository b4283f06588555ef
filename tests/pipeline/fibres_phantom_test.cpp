// pneuma-fibres on the thorax phantom's mesh (labels -> mesh -> fibres, as the pipeline runs
// them): fibre directions, fragments, activation maps and landmarks against the anatomy rules
// and the phantom's ground truth; and on the real TotalSegmentator lower thorax.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "anatomy/fibres/activation_rules.h"
#include "anatomy/fibres/body_axis.h"
#include "anatomy/fibres/build_model.h"
#include "anatomy/label_schema.h"
#include "anatomy/landmarks_file.h"
#include "core/hash.h"
#include "imaging/image_io.h"
#include "io/vtk_mesh_io.h"
#include "mechanics/elements/laplace_p1.h"
#include "meshing/mesh_topology.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace pneuma;
using fibres::Muscle;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace {

constexpr double kDeg = 180 / 3.14159265358979323846;

ProcessResult run(const TempDir& dir, const std::string& bin, std::vector<std::string> args) {
  return test::run_bin(bin, std::move(args), dir.path());
}

class FibresPhantom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    const fs::path sample = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";
    ProcessResult r = run(*dir_, "pneuma-labels",
                          {"--segmentation", (sample / "segmentation.nii.gz").string(), "--ct", (sample / "ct.nii.gz").string(),
                           "--tissue", "tissue.nii.gz", "--labels", "labels.json", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run(*dir_, "pneuma-mesh", {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", "mesh.vtu", "--surfaces", "s.vtp", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    mesh_ = std::make_unique<meshing::TetMesh>(io::read_mesh_vtu(*dir_ / "mesh.vtu"));
    meshing::rebuild_interface_triangles(*mesh_, meshing::face_neighbours(*mesh_));
    const auto doc = YamlDocument::load_string(fibres::thesis_activation_yaml(), "thesis");
    const LabelVolume tissue = imaging::read_labels(*dir_ / "tissue.nii.gz");
    model_ = std::make_unique<fibres::FibreModel>(
        fibres::build_fibre_model(*mesh_, fibres::FibreParams{}, fibres::read_activation_rules(doc), &tissue));
  }
  static void TearDownTestSuite() {
    model_.reset();
    mesh_.reset();
    dir_.reset();
  }
  static Eigen::Vector3d centroid(std::size_t t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : mesh_->tets[t]) c += mesh_->points[static_cast<std::size_t>(v)] / 4;
    return c;
  }
  static bool intercostal(Muscle m) { return m == Muscle::External || m == Muscle::Internal || m == Muscle::Parasternal; }
  // Centre and normal (length: twice the area) of every triangle between a tissue `one` accepts and one `other` accepts.
  static std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> faces_between(const std::function<bool(schema::Tissue)>& one,
                                                                                 const std::function<bool(schema::Tissue)>& other) {
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
    for (std::size_t f = 0; f < mesh_->triangles.size(); ++f) {
      const auto [la, lb] = mesh_->triangle_labels[f];
      const auto da = schema::describe(static_cast<std::uint8_t>(la)), db = schema::describe(static_cast<std::uint8_t>(lb));
      if (!da || !db || !((one(da->tissue) && other(db->tissue)) || (one(db->tissue) && other(da->tissue)))) continue;
      const auto& tri = mesh_->triangles[f];
      const Eigen::Vector3d p0 = mesh_->points[static_cast<std::size_t>(tri[0])], p1 = mesh_->points[static_cast<std::size_t>(tri[1])],
                            p2 = mesh_->points[static_cast<std::size_t>(tri[2])];
      out.emplace_back((p0 + p1 + p2) / 3, (p1 - p0).cross(p2 - p0));
    }
    return out;
  }
  static inline std::unique_ptr<TempDir> dir_;
  static inline std::unique_ptr<meshing::TetMesh> mesh_;
  static inline std::unique_ptr<fibres::FibreModel> model_;
};

}  // namespace

TEST_F(FibresPhantom, EveryMuscleElementHasAUnitFibre) {
  const auto& m = *model_;
  std::size_t muscles = 0;
  for (std::size_t t = 0; t < m.muscle.size(); ++t) {
    if (m.muscle[t] == Muscle::None || m.muscle[t] == Muscle::Tendon) {
      ASSERT_EQ(m.fibre[t].norm(), 0.0) << "no fibre outside the muscles";
      continue;
    }
    ++muscles;
    ASSERT_NEAR(m.fibre[t].norm(), 1.0, 1e-9) << fibres::muscle_name(m.muscle[t]) << " element " << t << " interspace " << m.interspace[t];
  }
  EXPECT_GT(muscles, 50000u);
}

// The sheet's normal, independently of the stage: the area-weighted mean normal of the outer
// face (external layer | soft tissue, turned away from the body axis) within 10 mm, about one rib
// spacing: the chest wall's plane at the scale of an interspace, which is the plane a fibre
// running from rib to rib lies in. Smaller scales see the face dip between the ribs (6 mm:
// 0.19, 4 mm: 0.23); per-element yardsticks are noisier than the threshold (the gradient of a
// harmonic field through a sheet one or two elements thick differs from the 8 mm plane fit of
// the sheet's centroids by 30 deg on average, measured on this mesh).
TEST_F(FibresPhantom, FibresAreTangentToTheirSheet) {
  const auto& m = *model_;
  using T = schema::Tissue;
  const auto outer = faces_between([](T x) { return x == T::ExternalIntercostal; }, [](T x) { return x == T::SoftTissue; });
  ASSERT_GT(outer.size(), 1000u);
  const auto axis = fibres::body_axis(*mesh_);
  double sum = 0;
  int n = 0, sampled = 0;
  std::map<int, std::pair<double, int>> by_interspace;
  for (std::size_t t = 0; t < m.muscle.size(); t += 7) {
    if (!intercostal(m.muscle[t])) continue;
    ++sampled;
    const Eigen::Vector3d c = centroid(t);
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (const auto& [p, nrm] : outer)
      if ((p - c).squaredNorm() < 100) normal += nrm.dot(axis.outward(p)) > 0 ? nrm : Eigen::Vector3d(-nrm);
    if (!(normal.norm() > 1e-9)) continue;
    const double d = std::abs(m.fibre[t].dot(normal.normalized()));
    sum += d;
    ++n;
    by_interspace[m.interspace[t]].first += d;
    ++by_interspace[m.interspace[t]].second;
  }
  for (const auto& [k, s] : by_interspace) std::cout << "interspace " << k << ": mean |f . n| " << s.first / s.second << "\n";
  std::cout << "mean |f . n| over " << n << " of " << sampled << " sampled intercostal elements: " << sum / n << "\n";
  EXPECT_GT(n, 0.9 * sampled) << "an outer face within 10 mm of almost every element";
  EXPECT_LT(sum / n, 0.2);  // within about 11 deg of the chest wall on average
}

TEST_F(FibresPhantom, ExternalAndInternalCrossAtALargeAngle) {
  const auto& m = *model_;
  // the mean direction of each layer in each side, interspace and fragment
  std::map<std::array<int, 4>, Eigen::Vector3d> mean;
  for (std::size_t t = 0; t < m.muscle.size(); ++t) {
    if (m.muscle[t] != Muscle::External && m.muscle[t] != Muscle::Internal) continue;
    const std::array<int, 4> key{m.side[t], m.interspace[t], m.fragment[t], static_cast<int>(m.muscle[t])};
    mean.try_emplace(key, Eigen::Vector3d::Zero()).first->second += m.fibre[t];  // Eigen does not zero by default
  }
  double sum = 0;
  int n = 0;
  for (const auto& [key, e] : mean) {
    if (key[3] != static_cast<int>(Muscle::External)) continue;
    const auto it = mean.find({key[0], key[1], key[2], static_cast<int>(Muscle::Internal)});
    if (it == mean.end()) continue;
    const double angle = std::acos(std::min(1.0, std::abs(e.normalized().dot(it->second.normalized())))) * kDeg;
    sum += angle;
    ++n;
  }
  ASSERT_GT(n, 50);
  std::cout << "external/internal crossing angle, mean over " << n << " patches: " << sum / n << " deg\n";
  // The same at each place: every internal element against the nearest external element of its
  // side and interspace (centroids). The patch means above compare regions that differ (the
  // internal layer starts at the rib angles, the external at the tubercles, so a dorsal patch's
  // external mean includes the sheet's sharpest curvature, beside the spine).
  const auto centroid = [&](std::size_t t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : mesh_->tets[t]) c += mesh_->points[static_cast<std::size_t>(v)] / 4;
    return c;
  };
  double local_sum = 0;
  int local_n = 0;
  for (std::size_t t = 0; t < m.muscle.size(); ++t) {
    if (m.muscle[t] != Muscle::Internal) continue;
    const Eigen::Vector3d c = centroid(t);
    double best = 1e300;
    std::size_t nearest = t;
    for (std::size_t e = 0; e < m.muscle.size(); ++e)
      if (m.muscle[e] == Muscle::External && m.side[e] == m.side[t] && m.interspace[e] == m.interspace[t])
        if (const double d = (centroid(e) - c).squaredNorm(); d < best) best = d, nearest = e;
    if (nearest == t) continue;
    local_sum += std::acos(std::min(1.0, std::abs(m.fibre[t].dot(m.fibre[nearest])))) * kDeg;
    ++local_n;
  }
  ASSERT_GT(local_n, 1000);
  std::cout << "external/internal crossing angle, nearest pairs: " << local_sum / local_n << " deg over " << local_n << " internal elements\n";
  EXPECT_GT(sum / n, 60.0);
  EXPECT_GT(local_sum / local_n, 65.0);  // 70 by construction (55 deg each side of the across direction), less where the frames bend
}

// Radial: along the direction from the tendon's centroid, within the sheet. The sheet's normal
// comes from the mesh alone (the diaphragm | lung-or-pleura triangles near each element).
// 0.867 until the insertion counted the endothoracic lining (the lateral rim meets the chest wall
// through it: without it the fibres ran along the rim there) and the fibres were projected into
// the sheet (docs/fibres.md).
TEST_F(FibresPhantom, DiaphragmFibresRunFromTheCentralTendonInTheSheet) {
  const auto& m = *model_;
  Eigen::Vector3d tendon = Eigen::Vector3d::Zero();
  int nt = 0;
  for (std::size_t t = 0; t < m.muscle.size(); ++t)
    if (m.muscle[t] == Muscle::Tendon) tendon += centroid(t), ++nt;
  ASSERT_GT(nt, 100);
  tendon /= nt;
  using T = schema::Tissue;
  const auto upper = faces_between([](T x) { return x == T::DiaphragmCostal || x == T::DiaphragmCrural; }, [](T x) { return x == T::Pleura; });
  ASSERT_GT(upper.size(), 500u);
  double sum = 0, across = 0;
  int n = 0;
  for (std::size_t t = 0; t < m.muscle.size(); t += 3) {
    if (m.muscle[t] != Muscle::DiaphragmCostal) continue;
    const Eigen::Vector3d c = centroid(t);
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (const auto& [p, nrm] : upper)
      if ((p - c).norm() < 6) normal += nrm;
    if (normal.norm() < 1e-9) continue;
    normal.normalize();
    Eigen::Vector3d d = c - tendon;
    d -= d.dot(normal) * normal;
    sum += std::abs(m.fibre[t].dot(d.normalized()));
    across += std::abs(m.fibre[t].dot(normal));
    ++n;
  }
  ASSERT_GT(n, 500);
  std::cout << "costal diaphragm: mean |cos(fibre, from the tendon centroid in the sheet)| over " << n << " elements: " << sum / n
            << "; mean |f . n| " << across / n << "\n";
  EXPECT_GT(sum / n, 0.9);
  EXPECT_LT(across / n, 0.2) << "the fibres lie in the sheet (the intercostals' goal)";
}

TEST_F(FibresPhantom, FragmentsAreContiguousAndOrderedDorsalToVentral) {
  const auto& m = *model_;
  for (int layer : {1, 2})
    for (int side : {1, -1}) {
      std::map<int, std::pair<double, double>> range;  // fragment -> ventral position range
      for (std::size_t t = 0; t < m.muscle.size(); ++t) {
        const int l = m.muscle[t] == Muscle::External ? 1 : (m.muscle[t] == Muscle::Internal || m.muscle[t] == Muscle::Parasternal ? 2 : 0);
        if (l != layer || m.side[t] != side) continue;
        auto [it, fresh] = range.emplace(m.fragment[t], std::make_pair(m.ventral[t], m.ventral[t]));
        it->second.first = std::min(it->second.first, m.ventral[t]);
        it->second.second = std::max(it->second.second, m.ventral[t]);
      }
      ASSERT_EQ(range.size(), 8u) << "layer " << layer << " side " << side;
      for (int f = 1; f < 8; ++f) EXPECT_LE(range[f].second, range[f + 1].first + 1e-12) << "fragments " << f << " and " << f + 1;
    }
}

TEST_F(FibresPhantom, ActivationMapsFollowTheirRules) {
  const auto& m = *model_;
  // mean gamma per interspace and per fragment, for each layer
  auto means = [&](Muscle which, const std::vector<int>& key) {
    std::map<int, std::pair<double, int>> acc;
    const auto& g = m.gamma.at(fibres::muscle_name(which));
    for (std::size_t t = 0; t < m.muscle.size(); ++t)
      if (m.muscle[t] == which) {
        acc[key[t]].first += g[t];
        ++acc[key[t]].second;
      }
    std::vector<double> out;
    for (const auto& [k, a] : acc) out.push_back(a.first / a.second);
    return out;
  };
  // across interspaces (all fragments), and across fragments within each interspace
  const auto ext_k = means(Muscle::External, m.interspace), int_k = means(Muscle::Internal, m.interspace);
  for (std::size_t i = 1; i < ext_k.size(); ++i) EXPECT_LE(ext_k[i], ext_k[i - 1] + 1e-12) << "external falls caudally";
  for (std::size_t i = 1; i < int_k.size(); ++i) EXPECT_GE(int_k[i], int_k[i - 1] - 1e-12) << "internal rises caudally";
  for (int k = 1; k <= 10; ++k)
    for (int side : {1, -1}) {
      std::vector<int> key(m.muscle.size(), -1);
      for (std::size_t t = 0; t < m.muscle.size(); ++t)
        if (m.interspace[t] == k && m.side[t] == side) key[t] = m.fragment[t];
      for (Muscle which : {Muscle::External, Muscle::Internal}) {
        auto f = means(which, key);
        if (!f.empty() && key.end() != std::find(key.begin(), key.end(), -1)) f.erase(f.begin());  // the -1 bucket: elsewhere
        for (std::size_t i = 1; i < f.size(); ++i)
          EXPECT_LE(f[i], f[i - 1] + 1e-12) << fibres::muscle_name(which) << " falls ventrally in interspace " << k;
      }
    }
  // parasternal: 1 at the sternum falling to 0 towards the costochondral junction
  const auto& gp = m.gamma.at("parasternal_intercostal");
  double near = 0, far = 0;
  int nn = 0, nf = 0;
  for (std::size_t t = 0; t < m.muscle.size(); ++t) {
    if (m.muscle[t] != Muscle::Parasternal) continue;
    EXPECT_NEAR(gp[t], 1 - m.sternal_position[t], 1e-12);
    if (m.sternal_position[t] < 0.3) near += gp[t], ++nn;
    if (m.sternal_position[t] > 0.7) far += gp[t], ++nf;
  }
  ASSERT_GT(nn, 0);
  ASSERT_GT(nf, 0);
  EXPECT_GT(near / nn, far / nf);
  for (std::size_t t = 0; t < m.muscle.size(); ++t) {
    if (m.muscle[t] == Muscle::DiaphragmCostal) {
      ASSERT_EQ(m.gamma.at("diaphragm_costal")[t], 1.0);
    }
  }
}

TEST_F(FibresPhantom, EveryLandmarkIsFoundAndRibNeckAxesMatchThePhantom) {
  const auto& lm = model_->landmarks;
  EXPECT_TRUE(lm["missing"].empty()) << lm["missing"].dump();
  for (const char* key : {"point_a", "ribs", "diaphragm", "airway_opening_left", "airway_opening_right", "sternal_loading",
                          "fixed_vertebral", "lower_diaphragm_surface", "inner_thorax_surface", "contact", "scalene_insertion_left",
                          "scalene_insertion_right", "scalene_origin_left", "scalene_origin_right"})
    EXPECT_TRUE(lm.contains(key)) << key;
  ASSERT_EQ(lm["ribs"].size(), 24u);
  const auto truth = nlohmann::json::parse(
      test::read_text(fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom" / "4dct" / "ground_truth.json"))["anatomy"]["ribs"];
  double worst = 0;
  for (const auto& r : lm["ribs"]) {
    for (const auto& g : truth) {
      if (g["index"] != r["index"] || g["side"] != r["side"]) continue;
      const Eigen::Vector3d a(r["neck_axis"][0], r["neck_axis"][1], r["neck_axis"][2]), b(g["neck_axis"][0], g["neck_axis"][1], g["neck_axis"][2]);
      const double angle = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * kDeg;
      std::cout << r["rib"].get<std::string>() << ": neck axis " << angle << " deg from the phantom's\n";
      EXPECT_TRUE(r["head_at_vertebra"].get<bool>()) << r["rib"];
      // ribs 1-10 from their two joints, ribs 11-12 (no costotransverse joint) from the head joint
      // and a 16 mm neck
      worst = std::max(worst, angle);
      EXPECT_LT(angle, 5.0) << r["rib"];
    }
  }
  std::cout << "rib neck axes 1-12: largest angle to the phantom's " << worst << " deg\n";
  // point a, dome apexes, lines against the phantom
  const auto gt = nlohmann::json::parse(test::read_text(fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom" / "4dct" / "ground_truth.json"))["anatomy"];
  const Eigen::Vector3d a(lm["point_a"]["position"][0], lm["point_a"]["position"][1], lm["point_a"]["position"][2]);
  const Eigen::Vector3d a_true(gt["sternum"]["point_a"][0], gt["sternum"]["point_a"][1], gt["sternum"]["point_a"][2]);
  EXPECT_LT((a - a_true).norm(), 8.0);
  const auto& apex = lm["diaphragm"]["right_dome_apex"]["position"];
  const auto& apex_true = gt["diaphragm"]["right_dome_apex"];
  EXPECT_NEAR(apex[2].get<double>(), apex_true[2].get<double>(), 6.0);
}

// The scalenes (docs/breathing.md): each side's insertion is the first rib's lateral third, and
// their origin lies above T1, medial of the insertion: the pull on the first rib is cranial.
TEST_F(FibresPhantom, TheScalenesPullEachFirstRibsLateralThirdTowardTheNeck) {
  const auto& m = *mesh_;
  const auto& lm = model_->landmarks;
  double t1_top = -1e300;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (m.tet_label[t] == schema::vertebra(1))
      for (int v : m.tets[t]) t1_top = std::max(t1_top, m.points[static_cast<std::size_t>(v)].z());
  ASSERT_GT(t1_top, -1e300) << "the phantom has no T1";
  for (int side : {+1, -1}) {
    const std::string name = side > 0 ? "left" : "right";
    std::vector<char> on_rib(m.points.size(), 0);
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      if (m.tet_label[t] == schema::rib(side, 1))
        for (int v : m.tets[t]) on_rib[static_cast<std::size_t>(v)] = 1;
    const auto& insertion = lm["scalene_insertion_" + name];
    ASSERT_GT(insertion.size(), 5u) << name;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& v : insertion) {
      ASSERT_TRUE(on_rib[v.get<std::size_t>()]) << name << ": node " << v << " is not on the first rib";
      c += m.points[v.get<std::size_t>()] / static_cast<double>(insertion.size());
    }
    const auto& o = lm["scalene_origin_" + name];
    ASSERT_TRUE(o["outside_model"].get<bool>());
    const Eigen::Vector3d origin(o["position"][0], o["position"][1], o["position"][2]);
    EXPECT_GT(origin.z(), t1_top) << name;
    EXPECT_LT(side * origin.x(), side * c.x()) << name << ": the origin is medial of the insertion";
    const Eigen::Vector3d e = (origin - c).normalized();
    std::cout << "scalene " << name << ": " << insertion.size() << " insertion nodes, pull direction " << e.transpose() << "\n";
    EXPECT_GT(e.z(), 0.7) << name << ": the pull lifts the rib";
  }
}

// The CPR force acts on the sternum itself over its lower half (thesis §5.1.2), not on the skin
// over it: a solve that leaves the soft tissue out keeps every node of the set.
TEST_F(FibresPhantom, SternalLoadingIsTheFrontOfTheLowerSternum) {
  const auto& m = *mesh_;
  std::vector<char> sternal(m.points.size(), 0);
  double zlo = 1e300, zhi = -1e300;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    if (m.tet_label[t] != schema::kSternum) continue;
    for (int v : m.tets[t]) {
      sternal[static_cast<std::size_t>(v)] = 1;
      zlo = std::min(zlo, m.points[static_cast<std::size_t>(v)].z());
      zhi = std::max(zhi, m.points[static_cast<std::size_t>(v)].z());
    }
  }
  const auto& faces = model_->landmarks["sternal_loading"];
  ASSERT_GT(faces.size(), 20u);
  double flo = 1e300, fhi = -1e300;
  for (const auto& f : faces) {
    Eigen::Vector3d p[3];
    for (int a = 0; a < 3; ++a) {
      const auto v = f[static_cast<std::size_t>(a)].get<std::size_t>();
      ASSERT_TRUE(sternal[v]) << "node " << v << " of the loading surface is not on the sternum";
      p[a] = m.points[v];
    }
    const Eigen::Vector3d c = (p[0] + p[1] + p[2]) / 3;
    EXPECT_LT((p[1] - p[0]).cross(p[2] - p[0]).y(), 0) << "a face of the loading surface does not face forward";
    EXPECT_LE(c.z(), 0.5 * (zlo + zhi) + 1e-9);
    flo = std::min(flo, c.z());
    fhi = std::max(fhi, c.z());
  }
  // it covers the lower half, not only the tip: most of the way from the tip to mid-height
  std::cout << "sternum z " << zlo << " .. " << zhi << "; loading surface z " << flo << " .. " << fhi << "\n";
  EXPECT_GT(fhi - flo, 0.8 * 0.5 * (zhi - zlo));
}

TEST(FibresStage, WritesTheModelLandmarksAndPicturesAndRefusesBadRules) {
  // the stage on a small mesh of its own: a two-rib slab and the files it writes
  TempDir dir;
  const fs::path sample = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";
  ProcessResult r = run(dir, "pneuma-labels",
                        {"--segmentation", (sample / "segmentation.nii.gz").string(), "--tissue", "tissue.nii.gz", "--labels", "labels.json",
                         "--set", "spacing=3", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(dir, "pneuma-mesh", {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", "mesh.vtu", "--surfaces", "s.vtp", "--set",
                               "size_scale=2", "--set", "enforce_gates=false", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(dir, "pneuma-fibres", {"--mesh", "mesh.vtu", "--model", "model.vtu", "--landmarks", "landmarks.json", "--pictures", "pictures", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // the same inputs give the same bytes (an unzeroed sum once made them vary run to run)
  r = run(dir, "pneuma-fibres", {"--mesh", "mesh.vtu", "--model", "again.vtu", "--landmarks", "again.json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(sha256_file(dir / "model.vtu"), sha256_file(dir / "again.vtu"));
  EXPECT_EQ(sha256_file(dir / "landmarks.json"), sha256_file(dir / "again.json"));
  const std::string vtu = test::read_text(dir / "model.vtu");
  for (const char* array : {"\"fibre\"", "\"group\"", "\"interspace\"", "\"fragment\"", "\"gamma_external_intercostal\"", "\"gamma_diaphragm_costal\""})
    EXPECT_NE(vtu.find(array), std::string::npos) << array;
  // the file passes the schema its readers check (anatomy/landmarks_file.h)
  const auto lm = read_landmarks(dir / "landmarks.json", io::read_mesh_vtu(dir / "model.vtu").points.size());
  EXPECT_TRUE(lm.contains("ribs"));
  for (const char* png : {"external_intercostal_front.png", "internal_intercostal_left.png", "diaphragm_below.png"})
    EXPECT_GT(fs::file_size(dir / "pictures" / png), 20000u) << png;
  // bad activation rules: named by file, line and column; nothing written
  test::write_text(dir / "bad.yaml", "pneuma_activation: 1\ngroups:\n  external_intercostal:\n    ramps:\n      - {along: sideways, from: 0, to: 1, to_value: 0}\n");
  r = run(dir, "pneuma-fibres", {"--mesh", "mesh.vtu", "--activation", "bad.yaml", "--model", "m2.vtu", "--landmarks", "l2.json", "-q"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("along: expected interspace, ventral or sternal"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m2.vtu"));
}

TEST(FibresStage, RealTotalSegmentatorLowerThorax) {
  const fs::path data = fs::path(PNEUMA_SOURCE_DIR) / ".." / "shared" / "data" / "totalsegmentator";
  if (!fs::exists(data / "example_seg_fast_force_split.nii.gz")) GTEST_SKIP() << "../shared/data is absent: real-data fibres not tested";
  TempDir dir;
  ProcessResult r = run(dir, "pneuma-labels",
                        {"--segmentation", (data / "example_seg_fast_force_split.nii.gz").string(), "--ct", (data / "example_ct.nii.gz").string(),
                         "--tissue", "tissue.nii.gz", "--labels", "labels.json", "--set", "allow_partial=true", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(dir, "pneuma-mesh", {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", "mesh.vtu", "--surfaces", "s.vtp", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(dir, "pneuma-fibres", {"--mesh", "mesh.vtu", "--model", "model.vtu", "--landmarks", "landmarks.json"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto lm = read_landmarks(dir / "landmarks.json", io::read_mesh_vtu(dir / "model.vtu").points.size());
  // the lower thorax has no sternum and no upper ribs: those are listed as missing, with a reason
  std::set<std::string> missing;
  for (const auto& m : lm["missing"]) missing.insert(m["landmark"].get<std::string>());
  EXPECT_TRUE(missing.count("point_a"));
  EXPECT_TRUE(missing.count("rib_left_1"));
  EXPECT_FALSE(missing.count("rib_left_9"));
  EXPECT_TRUE(lm.contains("lower_diaphragm_surface"));
  EXPECT_NE(r.output.find("landmark point_a missing"), std::string::npos) << r.output;
}

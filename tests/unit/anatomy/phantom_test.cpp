// The thorax phantom: anatomy in range, structures whole, the 4D-CT motion invertible and
// equal to the prescribed rib rotations.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <iostream>
#include <map>
#include <set>

#include "anatomy/phantom/breathing_motion.h"
#include "anatomy/phantom/ground_truth.h"
#include "anatomy/phantom/phantom_checks.h"
#include "anatomy/phantom/phantom_render.h"
#include "anatomy/phantom/thorax_model.h"
#include "anatomy/totalsegmentator_ids.h"
#include "core/rigid_fit.h"
#include "phantom_fixture.h"

using namespace pneuma;
using namespace pneuma::phantom;
using namespace pneuma::phantom::testing;

namespace {

double volume_ml(const LabelVolume& l, int label) {
  std::size_t n = 0;
  for (auto v : l.data) n += v == label;
  return static_cast<double>(n) * l.grid.voxel_volume() / 1000;
}

// Voxels of `via` reachable (6-connected) from voxels of `from` reach a voxel touching `to`.
bool connects_through(const LabelVolume& l, int from, int via, int to) {
  const Grid& g = l.grid;
  const int face[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<char> seen(l.data.size(), 0);
  std::deque<std::array<int, 3>> q;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        if (l.at(i, j, k) != via) continue;
        for (const auto& d : face)
          if (g.contains(i + d[0], j + d[1], k + d[2]) && l.at(i + d[0], j + d[1], k + d[2]) == from) {
            seen[g.index(i, j, k)] = 1;
            q.push_back({i, j, k});
            break;
          }
      }
  while (!q.empty()) {
    const auto c = q.front();
    q.pop_front();
    for (const auto& d : face) {
      const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
      if (!g.contains(a, b, e)) continue;
      const int lab = l.at(a, b, e);
      if (lab == to) return true;
      if (lab == via && !seen[g.index(a, b, e)]) {
        seen[g.index(a, b, e)] = 1;
        q.push_back({a, b, e});
      }
    }
  }
  return false;
}

}  // namespace

TEST(Phantom, LabelSetIsComplete) {
  const auto counts = voxel_counts(shared().labels);
  std::set<int> want = {ts::kHeart, ts::kLiver, ts::kStomach, ts::kSternum, ts::kCostalCartilages,
                        ts::kLungUpperLeft, ts::kLungLowerLeft, ts::kLungUpperRight, ts::kLungMiddleRight, ts::kLungLowerRight};
  for (int k = 1; k <= 12; ++k) {
    want.insert(ts::rib(1, k));
    want.insert(ts::rib(-1, k));
    want.insert(ts::thoracic_vertebra(k));
  }
  for (int k = 1; k <= 3; ++k) want.insert(ts::lumbar_vertebra(k));
  for (int id : want) EXPECT_GT(counts.count(id) ? counts.at(id) : 0u, 0u) << ts::label_name(id);
}

TEST(Phantom, VolumesAndDimensionsAreAdultMale) {
  const auto& s = shared();
  const double lungs = lung_volume_ml(s.labels);
  EXPECT_GE(lungs, 2500);  // end-expiration, supine [ANATOMY: FRC 3.3 L seated, 25-30 % lower supine]
  EXPECT_LE(lungs, 3500);
  const double heart = volume_ml(s.labels, ts::kHeart);
  EXPECT_GE(heart, 500);
  EXPECT_LE(heart, 900);
  // rib cage 297 x 187 mm [NAKO], within 12 %
  double xmax = 0, ymin = 1e9, ymax = -1e9;
  for (const auto& r : s.model.ribs()) xmax = std::max(xmax, std::abs(r.lateral_extreme.x()) + 4);
  for (const auto& smp : s.model.tubes().samples()) {
    ymin = std::min(ymin, smp.p.y());
    ymax = std::max(ymax, smp.p.y());
  }
  EXPECT_NEAR(2 * xmax, 297, 0.12 * 297);
  EXPECT_NEAR(ymax - ymin, 187, 0.12 * 187);
  // right dome 1.5-3 cm above the left
  const double dz = s.model.right_dome_apex().z() - s.model.left_dome_apex().z();
  EXPECT_GE(dz, 15);
  EXPECT_LE(dz, 30);
  // manubrium 51 +- 6 and body 102 +- 13: together 154 +- 13 mm [GRAY] (xiphoid apart)
  EXPECT_NEAR(s.model.sternum_top_z() - s.model.manubrium_bottom_z(), 51, 12);
  EXPECT_NEAR(s.model.sternum_top_z() - s.model.xiphoid_top_z(), 154, 13);
  // rib arc lengths follow Holcombe et al. within 2 %
  const double arcs[12] = {113, 213, 266, 294, 309, 314, 312, 300, 280, 248, 195, 106};
  for (const auto& r : s.model.ribs()) EXPECT_NEAR(r.arc_length, arcs[r.index - 1], 0.02 * arcs[r.index - 1]) << r.index;
}

TEST(Phantom, EveryRibIsOneTwoVoxelThickPiece) {
  const auto& s = shared();
  for (int side : {-1, 1})
    for (int k = 1; k <= 12; ++k) {
      const int id = ts::rib(side, k);
      EXPECT_EQ(connected_components(s.labels, id), 1) << ts::label_name(id);
    }
  // every structure at least two voxels thick: it survives an opening by a 2x2x2 cube
  for (const auto& [label, n] : voxel_counts(s.labels))
    EXPECT_GE(fraction_two_voxels_thick(s.labels, label), 0.8) << ts::label_name(label) << " (" << n << " voxels)";
}

TEST(Phantom, CartilagesJoinRibsOneToSevenToTheSternum) {
  const auto& l = shared().labels;
  for (int side : {-1, 1})
    for (int k = 1; k <= 7; ++k)
      EXPECT_TRUE(connects_through(l, ts::rib(side, k), ts::kCostalCartilages, ts::kSternum)) << side << " " << k;
  // the floating ribs do not reach the sternum
  for (int side : {-1, 1})
    for (int k = 11; k <= 12; ++k)
      EXPECT_FALSE(connects_through(l, ts::rib(side, k), ts::kCostalCartilages, ts::kSternum)) << side << " " << k;
}

TEST(Phantom, NeckAxesWithinTheAnatomicalRange) {
  for (const auto& r : shared().model.ribs()) {
    const double a = neck_axis_angle_to_midsagittal_deg(r);
    EXPECT_GE(a, 20) << r.index;  // ~35 +- 15 deg to the midsagittal plane [W87]
    EXPECT_LE(a, 50) << r.index;
  }
}

TEST(Phantom, BreathingFieldIsInvertible) {
  const DisplacementField& f = inspiration().field;
  const Grid& g = f.grid;
  double min_j = 1e9, max_u = 0;
  std::array<int, 3> worst{0, 0, 0};
  for (int k = 1; k + 1 < g.size[2]; ++k)
    for (int j = 1; j + 1 < g.size[1]; ++j)
      for (int i = 1; i + 1 < g.size[0]; ++i) {
        Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
        for (int a = 0; a < 3; ++a) {
          int lo[3] = {i, j, k}, hi[3] = {i, j, k};
          lo[a] -= 1;
          hi[a] += 1;
          const Eigen::Vector3d du =
              (f.at(hi[0], hi[1], hi[2]) - f.at(lo[0], lo[1], lo[2])).cast<double>() / (2 * g.spacing[a]);
          F.col(a) += du;
        }
        if (F.determinant() < min_j) {
          min_j = F.determinant();
          worst = {i, j, k};
        }
        max_u = std::max(max_u, static_cast<double>(f.at(i, j, k).norm()));
      }
  const Eigen::Vector3d at = g.point(worst[0], worst[1], worst[2]);
  EXPECT_GT(min_j, 0.3) << "the motion folds at " << at.transpose() << " (label "
                        << int(shared().labels.at(worst[0], worst[1], worst[2])) << ", u "
                        << f.at(worst[0], worst[1], worst[2]).transpose() << ")";
  std::cout << "smallest Jacobian determinant of the end-inspiration field: " << min_j << "\n";
  EXPECT_LT(max_u, 30);
  EXPECT_GT(max_u, 10);
}

TEST(Phantom, FieldOnEachRibIsThePrescribedRotation) {
  const auto& s = shared();
  const Inspiration& in = inspiration();
  for (const auto& rr : in.motion.rib_rotations()) {
    const int id = ts::rib(rr.side, rr.index);
    std::vector<Eigen::Vector3d> a, b;
    for (int k = 0; k < s.grid.size[2]; ++k)
      for (int j = 0; j < s.grid.size[1]; ++j)
        for (int i = 0; i < s.grid.size[0]; ++i)
          if (s.labels.at(i, j, k) == id) {
            const Eigen::Vector3d x = s.grid.point(i, j, k);
            a.push_back(x);
            b.push_back(x + in.field.at(i, j, k).cast<double>());
          }
    ASSERT_GT(a.size(), 50u);
    const Eigen::Vector3d rv = fit_rigid(a, b).rotation_vector();
    // field stored as float: 1e-3 deg is far below what any measurement resolves
    EXPECT_LT((rv - rr.rotation_vector).norm() * 180 / 3.14159265358979, 1e-3) << ts::label_name(id);
    // quiet breathing: 1.5-3 deg per component, falling from upper to lower ribs
    EXPECT_GE(rr.theta_deg, 1.5) << ts::label_name(id);
    EXPECT_LE(rr.theta_deg, 3.0) << ts::label_name(id);
    EXPECT_GE(rr.omega_deg, 1.5) << ts::label_name(id);
    EXPECT_LE(rr.omega_deg, 3.0) << ts::label_name(id);
  }
  for (const auto& a : in.motion.rib_rotations())
    for (const auto& b : in.motion.rib_rotations())
      if (a.side == b.side && b.index == a.index + 1) {
        EXPECT_GE(a.theta_deg, b.theta_deg) << a.index;
        EXPECT_GE(a.omega_deg, b.omega_deg) << a.index;
      }
}

TEST(Phantom, InspirationMovesDiaphragmSternumAndLungs) {
  const auto& s = shared();
  const Inspiration& in = inspiration();
  const DiaphragmLines lines = diaphragm_lines(s.model, 30, 30);
  const auto gt = phase_ground_truth(s.model, in.motion, lines);
  EXPECT_NEAR(gt["mtddcd_mm"].get<double>(), 15.0, 1e-9);
  EXPECT_GT(gt["D_over_D1"]["L3"].get<double>(), 1.0) << "dorsal descends more";
  EXPECT_LT(gt["D_over_D1"]["L2"].get<double>(), 1.0) << "ventral descends less";
  const auto ua = gt["sternum_displacement_mm"];
  EXPECT_GT(ua[2].get<double>(), 0) << "sternum moves cranially";
  EXPECT_GT(gt["sternum_ventral_mm"].get<double>(), 0) << "and ventrally";
  const double tidal = lung_volume_ml(in.labels) - lung_volume_ml(s.labels);
  EXPECT_GT(tidal, 250);
  EXPECT_LT(tidal, 900);
  // The re-rendered 3 mm lungs against the exact change (the field's Jacobian, which the slow
  // test below checks against a 2x2x2 sub-sampled rendering): a 3 mm segmentation misplaces
  // about 1 % of a 2.7 L lung, i.e. up to ~15 % of a 0.4 L tidal volume.
  const double grow = lung_volume_change_ml(in.field, s.labels);
  std::cout << "tidal volume: re-rendered 3 mm labels " << tidal << " mL, exact " << grow << " mL\n";
  EXPECT_GT(grow, 300);
  EXPECT_LT(grow, 700);
  EXPECT_NEAR(tidal, grow, 0.15 * grow);
  // the moved dome apex: the lung base along L1 lies D lower
  const Eigen::Vector3d apex = s.model.right_dome_apex();
  const Eigen::Vector3d moved = apex + in.motion.displacement(apex);
  EXPECT_NEAR(moved.z() - apex.z(), -15.0, 1e-6);
  EXPECT_NEAR(moved.x(), apex.x(), 1e-9);
}

TEST(Phantom, SameParametersSameVoxels) {
  PhantomParams p;
  p.spacing = 6;
  const ThoraxModel a(p), b(p);
  const Grid g = phantom_grid(a, p.spacing);
  EXPECT_EQ(render_labels(a, g, nullptr).data, render_labels(b, g, nullptr).data);
  EXPECT_EQ(render_ct(a, g, nullptr, 3).data, render_ct(b, g, nullptr, 3).data);
  PhantomParams q = p;
  q.seed = 2;
  EXPECT_NE(render_ct(a, g, nullptr, 3).data, render_ct(ThoraxModel(q), g, nullptr, 3).data);
}

TEST(Phantom, InverseMotionIsAccurate) {
  const auto& s = shared();
  const BreathingMotion& m = inspiration().motion;
  const Grid& g = s.grid;
  std::size_t n = 0, bad = 0;
  double worst = 0;
  std::map<int, std::size_t> bad_by_label;
  for (std::size_t v = 0; v < g.voxel_count(); v += 7) {
    const int i = static_cast<int>(v % static_cast<std::size_t>(g.size[0]));
    const int j = static_cast<int>((v / static_cast<std::size_t>(g.size[0])) % static_cast<std::size_t>(g.size[1]));
    const int k = static_cast<int>(v / (static_cast<std::size_t>(g.size[0]) * static_cast<std::size_t>(g.size[1])));
    const Eigen::Vector3d x = g.point(i, j, k);
    const Eigen::Vector3d X = m.inverse(x);
    const double r = (X + m.displacement(X) - x).norm();
    ++n;
    worst = std::max(worst, r);
    if (r > 0.1) {
      ++bad;
      ++bad_by_label[s.model.label_at(X)];
    }
  }
  std::cout << "inverse motion: " << bad << " of " << n << " points off by more than 0.1 mm; worst " << worst << " mm\n";
  for (const auto& [l, c] : bad_by_label) std::cout << "  label " << l << ": " << c << "\n";
  EXPECT_LT(static_cast<double>(bad) / static_cast<double>(n), 0.002);
}


// The pieces that read a motion: element location and interpolation in a mesh, the top of the
// diaphragm along a line, volume change from a mesh and from a field, and the frame metrics on
// a prescribed dome descent.
#include <cmath>

#include <gtest/gtest.h>

#include "../../verification/structured_mesh.h"
#include "anatomy/label_schema.h"
#include "measure/diaphragm_line.h"
#include "measure/field_motion.h"
#include "measure/mesh_motion.h"
#include "measure/motion_metrics.h"
#include "measure/tet_locator.h"

namespace pneuma::measure {
namespace {

test::StructuredMesh box(double top = 40) {
  return test::structured_mesh(6, 5, 4, [&](const Eigen::Vector3d& u) { return Eigen::Vector3d(-50 + 100 * u.x(), -30 + 80 * u.y(), top * u.z()); });
}

Eigen::Vector3d linear_field(const Eigen::Vector3d& x) {
  Eigen::Matrix3d A;
  A << 0.01, 0.002, -0.003, 0.004, -0.02, 0.001, 0.0, 0.005, 0.03;
  return A * x + Eigen::Vector3d(0.5, -1, 2);
}

TEST(TetLocator, FindsTheElementAndInterpolatesALinearFieldExactly) {
  const auto m = box();
  TetLocator locator(m.points, m.tets);
  std::vector<Eigen::Vector3d> u;
  for (const auto& p : m.points) u.push_back(linear_field(p));
  for (int s = 0; s < 200; ++s) {
    const Eigen::Vector3d p(-49.5 + 99 * std::fmod(s * 0.6180339887, 1.0), -29.5 + 79 * std::fmod(s * 0.41421356, 1.0), 0.5 + 39 * std::fmod(s * 0.7320508, 1.0));
    const auto hit = locator.locate(p);
    ASSERT_TRUE(hit) << p.transpose();
    Eigen::Vector3d v = Eigen::Vector3d::Zero(), x = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) {
      const auto n = static_cast<std::size_t>(m.tets[static_cast<std::size_t>(hit->tet)][static_cast<std::size_t>(a)]);
      v += hit->weight[static_cast<std::size_t>(a)] * u[n];
      x += hit->weight[static_cast<std::size_t>(a)] * m.points[n];
    }
    EXPECT_LT((x - p).norm(), 1e-9);
    EXPECT_LT((v - linear_field(p)).norm(), 1e-9);
  }
  EXPECT_FALSE(locator.locate(Eigen::Vector3d(0, 0, 45)));   // 5 mm above the top
  EXPECT_TRUE(locator.locate(Eigen::Vector3d(0, 0, 40.0001)));  // on it, within the tolerance
}

TEST(DiaphragmLine, TheTopOfTheRegionAlongAVerticalLine) {
  // A dome-like sheet: z from 0 to 10 + 0.2 x (linear, so the mesh represents it exactly).
  auto m = test::structured_mesh(8, 8, 2, [](const Eigen::Vector3d& u) {
    const double x = -40 + 80 * u.x(), y = -40 + 80 * u.y();
    return Eigen::Vector3d(x, y, u.z() * (10 + 0.2 * x) + 100);
  });
  const std::vector<char> keep(m.tets.size(), 1);
  for (double x : {-31.3, 0.0, 12.7}) {
    const auto top = top_on_vertical_line(m.points, m.tets, keep, x, 5.5);
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->z(), 110 + 0.2 * x, 1e-9);
  }
  EXPECT_FALSE(top_on_vertical_line(m.points, m.tets, keep, 60, 0));  // misses it
  // Only the kept elements count: keep the lower half of the layers.
  std::vector<char> lower(m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    double zmax = -1e9;
    for (int v : m.tets[t]) zmax = std::max(zmax, m.unit[static_cast<std::size_t>(v)].z());
    lower[t] = zmax <= 0.5 + 1e-12;
  }
  EXPECT_NEAR(top_on_vertical_line(m.points, m.tets, lower, 0, 0)->z(), 105, 1e-9);
}

TEST(MeshMotion, ReadsPointsAnywhereAndTheLungVolumeChangeOfAUniformStretch) {
  const auto m = box();
  std::vector<int> label(m.tets.size(), schema::kLungRight);
  for (std::size_t t = 0; t < m.tets.size(); t += 2) label[t] = schema::kPleuraRight;  // counted too
  MeshMotion motion(m.points, m.tets, label);
  const std::vector<Eigen::Vector3d> query = {{1, 2, 3}, {-49, 49, 39}, {0, 0, 100}};
  motion.set_query_points(query);
  EXPECT_EQ(motion.located(), 2u);
  std::vector<Eigen::Vector3d> u;
  const double e = 0.05;
  for (const auto& p : m.points) u.push_back(e * p);
  const auto d = motion.displacement(u);
  EXPECT_LT((*d[0] - e * query[0]).norm(), 1e-12);
  EXPECT_FALSE(d[2]);
  const double volume_ml = 100.0 * 80 * 40 / 1000;
  EXPECT_NEAR(*motion.lung_volume_change_ml(u), (std::pow(1 + e, 3) - 1) * volume_ml, 1e-9);
}

TEST(FieldMotion, SamplesALinearFieldAndIntegratesItsJacobianOverTheLung) {
  Grid g;
  g.size = {20, 16, 12};
  g.spacing = {2, 2.5, 3};
  g.origin = {-20, -20, -15};
  DisplacementField field(g, Vec3f::Zero());
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) field.at(i, j, k) = linear_field(g.point(i, j, k)).cast<float>();
  const auto s = sample_field(field, {Eigen::Vector3d(1.3, -2.7, 4.4), Eigen::Vector3d(500, 0, 0)});
  ASSERT_TRUE(s[0]);
  EXPECT_LT((*s[0] - linear_field(Eigen::Vector3d(1.3, -2.7, 4.4))).norm(), 1e-5);
  EXPECT_FALSE(s[1]);
  // Tissue on a finer grid: a lung box of 8 x 8 x 6 field voxels; the rest soft tissue.
  Grid tg = g;
  tg.size = {40, 32, 24};
  tg.spacing = g.spacing / 2;
  tg.origin = g.origin - tg.spacing / 2;
  LabelVolume tissue(tg, schema::kSoftTissue);
  std::size_t lung_voxels = 0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        if (i < 4 || i >= 12 || j < 4 || j >= 12 || k < 3 || k >= 9) continue;
        ++lung_voxels;
        const Eigen::Vector3d c = tg.continuous_index(g.point(i, j, k));
        tissue.at(static_cast<int>(std::lround(c.x())), static_cast<int>(std::lround(c.y())), static_cast<int>(std::lround(c.z()))) = schema::kLungLeft;
      }
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d ea = Eigen::Vector3d::Zero();
    ea[a] = 1;
    F.col(a) += linear_field(ea) - linear_field(Eigen::Vector3d::Zero());
  }
  const double expected = (F.determinant() - 1) * static_cast<double>(lung_voxels) * g.voxel_volume() / 1000;
  EXPECT_NEAR(*field_lung_volume_change_ml(field, tissue), expected, 1e-6 * std::abs(expected));
}

TEST(MotionMetrics, APrescribedDomeDescentGivesDAndItsRatios) {
  MeasureReference ref;
  ref.line_top = {Eigen::Vector3d(-70, -30, -170), Eigen::Vector3d(-70, -60, -180), Eigen::Vector3d(-70, 0, -185)};
  ref.dome_apex = Eigen::Vector3d(-70, -30, -170);
  ref.sternum = Eigen::Vector3d(0, -110, -130);
  // The phantom's kind of descent: 15 mm at the apex, 35 % more per 30 mm dorsally.
  auto descent = [](const Eigen::Vector3d& p) { return 15.0 * (1 + 0.35 * (p.y() + 30) / 30); };
  std::vector<std::optional<Eigen::Vector3d>> u;
  for (const auto& p : ref.all_points()) u.emplace_back(Eigen::Vector3d(0.3, 0, -descent(p)));
  u.back() = Eigen::Vector3d(0, -2.2, 4.6);  // the sternum: ventral and cranial
  const FrameMetrics f = measure_frame(ref, u);
  EXPECT_NEAR(*f.D_mm[0], 15, 1e-12);
  EXPECT_NEAR(*f.D_mm[1], 15 * 0.65, 1e-12);
  EXPECT_NEAR(*f.D_mm[2], 15 * 1.35, 1e-12);
  EXPECT_NEAR(*f.mtddcd_mm, 15, 1e-12);
  EXPECT_NEAR(*f.sternum_ventral_mm, 2.2, 1e-12);
  const auto j = frames_json({f});
  EXPECT_NEAR(j[0]["D_over_D1"]["L2"].get<double>(), 0.65, 1e-6);
  EXPECT_NEAR(j[0]["D_over_D1"]["L3"].get<double>(), 1.35, 1e-6);
  EXPECT_NEAR(j[0]["mtddcd_over_sternum_ventral"].get<double>(), 15 / 2.2, 1e-5);
  // A point the motion does not reach is reported as missing, not as zero.
  u[1].reset();
  const FrameMetrics g = measure_frame(ref, u);
  EXPECT_FALSE(g.D_mm[1]);
  EXPECT_TRUE(frames_json({g})[0]["D_over_D1"]["L2"].is_null());
}

TEST(MotionMetrics, ARibIsMeasuredOnlyWhenMostOfItIsReached) {
  MeasureReference ref;
  MeasureReference::Rib rib{.side = -1, .index = 5, .points = {}};
  for (int i = 0; i < 10; ++i) rib.points.emplace_back(-100 + 3 * i, 10 * std::sin(i), i * i);
  ref.ribs.push_back(rib);
  std::vector<std::optional<Eigen::Vector3d>> u(10, Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(measure_frame(ref, u).ribs[0].rotation);
  for (int i = 0; i < 6; ++i) u[static_cast<std::size_t>(i)].reset();
  EXPECT_FALSE(measure_frame(ref, u).ribs[0].rotation);
  EXPECT_EQ(measure_frame(ref, u).ribs[0].points_used, 4u);
}

}  // namespace
}  // namespace pneuma::measure

namespace pneuma::measure {
namespace {

// A diaphragm sloping down dorsally, z = -180 - 0.5 (y - 0), 3 mm thick, around the line
// x = -70, y = 0, as the reference builds its patch.
MeasureReference sloped_dome_reference(double slope) {
  const auto slab = test::structured_mesh(8, 12, 1, [&](const Eigen::Vector3d& u) {
    const double x = -90 + 40 * u.x(), y = -30 + 60 * u.y();
    return Eigen::Vector3d(x, y, -180 - slope * y - 3 * (1 - u.z()));
  });
  MeasureReference ref;
  ref.line_top[0] = Eigen::Vector3d(-70, 0, -180);
  ref.line_patch[0] = MeasureReference::LinePatch{.x = -70, .y = 0, .points = slab.points, .tets = slab.tets};
  return ref;
}

std::vector<std::optional<Eigen::Vector3d>> moved_by(const MeasureReference& ref, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& u) {
  std::vector<std::optional<Eigen::Vector3d>> out;
  for (const auto& p : ref.all_points()) out.emplace_back(u(p));
  return out;
}

}  // namespace

// D is the surface's displacement along the line (diaphragm_line.h): a slide along the sloping
// surface, which an image registration cannot see, moves no surface and gives D = 0, where the
// material point on the line would have descended by slope x slide; a vertical descent gives
// itself; a dorsal shift of a surface that slopes down dorsally raises it on the line by
// slope x shift.
TEST(MotionMetrics, DIsWhereTheMovedSurfaceCrossesTheLine) {
  const double slope = 0.5;
  const MeasureReference ref = sloped_dome_reference(slope);
  const Eigen::Vector3d along = Eigen::Vector3d(0, 1, -slope).normalized();
  const FrameMetrics slide = measure_frame(ref, moved_by(ref, [&](const Eigen::Vector3d&) { return Eigen::Vector3d(6 * along); }));
  ASSERT_TRUE(slide.D_mm[0]);
  EXPECT_NEAR(*slide.D_mm[0], 0, 1e-9);
  const FrameMetrics descent = measure_frame(ref, moved_by(ref, [](const Eigen::Vector3d&) { return Eigen::Vector3d(0.4, 0, -12); }));
  EXPECT_NEAR(*descent.D_mm[0], 12, 1e-9);
  const FrameMetrics dorsal = measure_frame(ref, moved_by(ref, [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 5, 0); }));
  EXPECT_NEAR(*dorsal.D_mm[0], -5 * slope, 1e-9) << "a dorsal shift of a dorsally descending surface raises it on the line";
  // a motion that misses part of the patch falls back to the surface point's own displacement
  auto partial = moved_by(ref, [](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 5, 0); });
  partial.back().reset();
  EXPECT_NEAR(*measure_frame(ref, partial).D_mm[0], 0, 1e-12);
}

}  // namespace pneuma::measure

// Rib angles on pure rigid motions with known answers (DESIGN.md's definitions).
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "measure/rib_rotation.h"

namespace pneuma::measure {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

// A rib-like arc on one side (side -1 right: x < 0), from the spine round to the front.
std::vector<Eigen::Vector3d> rib_arc(int side) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 40; ++i) {
    const double a = i * 3.14159265358979323846 / 40;  // 0 dorsal ... pi ventral
    pts.emplace_back(side * 120 * std::sin(a), 90 * std::cos(a), -60 - 30 * a + 2 * std::sin(5.0 * i));
  }
  return pts;
}

std::vector<Eigen::Vector3d> displacement(const std::vector<Eigen::Vector3d>& pts, const Eigen::Matrix3d& R, const Eigen::Vector3d& centre,
                                          const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  std::vector<Eigen::Vector3d> u;
  for (const auto& p : pts) u.push_back(R * (p - centre) + centre + shift - p);
  return u;
}

TEST(RibRotation, PumpHandleIsTheTurnAboutTheLeftRightAxisThatLiftsTheVentralEnd) {
  for (int side : {-1, 1}) {
    const auto pts = rib_arc(side);
    const Eigen::Vector3d centre(side * 15.0, 20, -50);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-2.0 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const auto u = displacement(pts, R, centre);
    EXPECT_GT(u.back().z(), 0) << "the ventral end rises";
    const RibRotation r = rib_rotation(pts, u, side);
    EXPECT_NEAR(r.omega_deg, 2.0, 1e-9);
    EXPECT_NEAR(r.theta_deg, 0.0, 1e-9);
    EXPECT_NEAR(r.rotation_deg, 2.0, 1e-9);
    EXPECT_LT(r.fit_rms_mm, 1e-9);
  }
}

TEST(RibRotation, BucketHandleIsPositiveWhenTheLateralPartRisesOnEitherSide) {
  for (int side : {-1, 1}) {
    const auto pts = rib_arc(side);
    // Lift the lateral part: about the dorsal-ventral axis, the sense that raises x = side*120.
    const double sense = side > 0 ? -1 : 1;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(sense * 1.5 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const auto u = displacement(pts, R, Eigen::Vector3d::Zero());
    EXPECT_GT(u[20].z(), 0) << "the lateral point rises (side " << side << ")";
    const RibRotation r = rib_rotation(pts, u, side);
    EXPECT_NEAR(r.theta_deg, 1.5, 1e-9) << "side " << side;
    EXPECT_NEAR(r.omega_deg, 0.0, 1e-9);
  }
}

TEST(RibRotation, ATranslationHasNoAngle) {
  const auto pts = rib_arc(-1);
  const auto u = displacement(pts, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, -2.0, 3.5));
  const RibRotation r = rib_rotation(pts, u, -1);
  EXPECT_NEAR(r.rotation_deg, 0, 1e-9);
  EXPECT_NEAR(r.theta_deg, 0, 1e-9);
  EXPECT_NEAR(r.omega_deg, 0, 1e-9);
}

TEST(RibRotation, ATurnAboutTheNeckAxisSplitsIntoItsComponents) {
  // The phantom's kind of motion: a turn about an oblique neck axis through the joint, plus a shift.
  const auto pts = rib_arc(-1);
  const Eigen::Vector3d axis = Eigen::Vector3d(-0.64, 0.76, -0.08).normalized();
  const double angle = -3.5 * kDeg;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  const auto u = displacement(pts, R, Eigen::Vector3d(-13, 4, -4), Eigen::Vector3d(0.2, 0.1, -0.3));
  const RibRotation r = rib_rotation(pts, u, -1);
  EXPECT_NEAR(r.omega_deg, -angle * axis.x() / kDeg, 1e-9);
  EXPECT_NEAR(r.theta_deg, angle * axis.y() / kDeg, 1e-9);
  EXPECT_NEAR(r.rotation_deg, 3.5, 1e-9);
}

TEST(RibRotation, NoisyPointsGiveTheLeastSquaresTurnAndSayHowRigid) {
  const auto pts = rib_arc(1);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-2.0 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  auto u = displacement(pts, R, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < u.size(); ++i) u[i].z() += (i % 2 ? 0.1 : -0.1);  // zero-mean, alternating
  const RibRotation r = rib_rotation(pts, u, 1);
  EXPECT_NEAR(r.omega_deg, 2.0, 0.05);
  EXPECT_NEAR(r.fit_rms_mm, 0.1, 0.01);
}

TEST(RibRotation, TooFewPointsIsAnError) {
  EXPECT_ANY_THROW(rib_rotation({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}, 1));
}

}  // namespace
}  // namespace pneuma::measure

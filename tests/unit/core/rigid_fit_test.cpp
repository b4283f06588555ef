#include "core/rigid_fit.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace pneuma;

TEST(RigidFit, RecoversAKnownMotionExactly) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, 0.8, -0.2).normalized();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.05, axis).toRotationMatrix();
  const Eigen::Vector3d t(1.5, -2.0, 0.7);
  std::vector<Eigen::Vector3d> a, b;
  for (int i = 0; i < 20; ++i) {
    const Eigen::Vector3d p(10.0 * std::sin(i), 7.0 * std::cos(1.3 * i), 3.0 * i);
    a.push_back(p);
    b.push_back(R * p + t);
  }
  const RigidTransform m = fit_rigid(a, b);
  EXPECT_LT((m.R - R).norm(), 1e-12);
  EXPECT_LT((m.t - t).norm(), 1e-10);
  EXPECT_LT((m.rotation_vector() - 0.05 * axis).norm(), 1e-12);
  EXPECT_THROW(fit_rigid({a[0], a[1]}, {b[0], b[1]}), std::invalid_argument);
}

TEST(RigidFit, ReflectionIsNeverReturned) {
  // Points mirrored through a plane: the best proper rotation, not the reflection.
  std::vector<Eigen::Vector3d> a = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}, b;
  for (const auto& p : a) b.push_back(Eigen::Vector3d(-p.x(), p.y(), p.z()));
  EXPECT_NEAR(fit_rigid(a, b).R.determinant(), 1.0, 1e-12);
}

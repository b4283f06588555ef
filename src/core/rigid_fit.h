#pragma once
// Least-squares rigid motion between corresponding point sets (Kabsch / Horn): the R, t that
// minimise sum |R a_i + t - b_i|^2, with det R = +1. DESIGN.md measures rib rotations this way.
#include <vector>

#include <Eigen/Core>

namespace pneuma {

struct RigidTransform {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return R * x + t; }
  Eigen::Vector3d displacement(const Eigen::Vector3d& x) const { return R * x + t - x; }
  // Rotation vector (axis times angle, radians).
  Eigen::Vector3d rotation_vector() const;
};

// Needs at least three non-collinear points.
RigidTransform fit_rigid(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to);

}  // namespace pneuma

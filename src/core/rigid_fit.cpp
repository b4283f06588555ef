#include "core/rigid_fit.h"

#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace pneuma {

Eigen::Vector3d RigidTransform::rotation_vector() const {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

RigidTransform fit_rigid(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to) {
  if (from.size() != to.size() || from.size() < 3) throw std::invalid_argument("fit_rigid: needs >= 3 point pairs");
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    a += from[i];
    b += to[i];
  }
  a /= static_cast<double>(from.size());
  b /= static_cast<double>(to.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) H += (from[i] - a) * (to[i] - b).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  RigidTransform m;
  m.R = svd.matrixV() * D * svd.matrixU().transpose();
  m.t = b - m.R * a;
  return m;
}

}  // namespace pneuma

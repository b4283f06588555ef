#pragma once
// Finite-difference checks shared by the material and element tests: central differences
// with step h, compared to the analytic derivative relative to its largest entry.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mechanics/materials/voigt.h"

namespace pneuma::test {

// A deformation gradient with stretch, shear and rotation, det > 0.
inline Eigen::Matrix3d sample_deformation(double scale) {
  Eigen::Matrix3d F;
  F << 1.0 + 0.21 * scale, 0.13 * scale, -0.07 * scale, -0.05 * scale, 1.0 - 0.12 * scale, 0.09 * scale, 0.11 * scale, 0.04 * scale,
      1.0 + 0.06 * scale;
  return Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix() * F;
}

// Perturbation of C along Voigt component q: symmetric, unit in engineering measure.
inline Eigen::Matrix3d voigt_direction(int q) {
  Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
  const int i = mechanics::kVoigtI[q], j = mechanics::kVoigtJ[q];
  if (i == j) d(i, i) = 1;
  else d(i, j) = d(j, i) = 0.5;
  return d;
}

// The largest relative difference between S and 2 dW/dC, and between C and 2 dS/dC, by
// central differences on C.
template <class Law>
std::pair<double, double> material_fd_errors(const Law& law, const Eigen::Matrix3d& C, double h = 1e-6) {
  const auto at = law(C);
  mechanics::Vec6 s_fd;
  mechanics::Mat6 c_fd;
  for (int q = 0; q < 6; ++q) {
    const Eigen::Matrix3d d = voigt_direction(q);
    const auto plus = law(C + h * d), minus = law(C - h * d);
    s_fd(q) = 2 * (plus.energy - minus.energy) / (2 * h);
    c_fd.col(q) = 2 * (mechanics::to_voigt(plus.stress) - mechanics::to_voigt(minus.stress)) / (2 * h);
  }
  const mechanics::Vec6 s = mechanics::to_voigt(at.stress);
  // relative to the stress, or (at rest, where S = 0) to the stress of a 1e-3 strain
  const double es = (s - s_fd).cwiseAbs().maxCoeff() / std::max(s.cwiseAbs().maxCoeff(), 1e-3 * at.tangent.cwiseAbs().maxCoeff());
  const double ec = (at.tangent - c_fd).cwiseAbs().maxCoeff() / std::max(1e-12, at.tangent.cwiseAbs().maxCoeff());
  return {es, ec};
}

}  // namespace pneuma::test

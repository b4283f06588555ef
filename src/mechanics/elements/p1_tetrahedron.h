#pragma once
// The linear (P1) tetrahedron: volume and the constant gradients of its four barycentric shape
// functions. Shared by the scalar field solves (Laplace) and, later, the mechanics.
#include <array>

#include <Eigen/Core>

namespace pneuma::mechanics {

struct P1Tetrahedron {
  double volume = 0;                        // signed: > 0 for a positively oriented element
  std::array<Eigen::Vector3d, 4> gradient;  // grad N_i, constant over the element
};

P1Tetrahedron p1_tetrahedron(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, const Eigen::Vector3d& x2, const Eigen::Vector3d& x3);

}  // namespace pneuma::mechanics

#include "mechanics/elements/p1_tetrahedron.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace pneuma::mechanics {

P1Tetrahedron p1_tetrahedron(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, const Eigen::Vector3d& x2, const Eigen::Vector3d& x3) {
  // x = x0 + J xi with J = [x1-x0, x2-x0, x3-x0]; N1..N3 = xi, N0 = 1 - sum xi, so
  // grad N_i = J^-T e_i and grad N0 = -(grad N1 + grad N2 + grad N3).
  Eigen::Matrix3d j;
  j.col(0) = x1 - x0;
  j.col(1) = x2 - x0;
  j.col(2) = x3 - x0;
  P1Tetrahedron e;
  const double det = j.determinant();
  e.volume = det / 6;
  const Eigen::Matrix3d inv_t = j.inverse().transpose();
  e.gradient[1] = inv_t.col(0);
  e.gradient[2] = inv_t.col(1);
  e.gradient[3] = inv_t.col(2);
  e.gradient[0] = -(e.gradient[1] + e.gradient[2] + e.gradient[3]);
  return e;
}

}  // namespace pneuma::mechanics

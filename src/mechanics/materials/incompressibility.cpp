#include "mechanics/materials/incompressibility.h"

#include <cmath>

#include <Eigen/LU>

namespace pneuma::mechanics {

PressureResponse pressure_response(const Eigen::Matrix3d& C, double p) {
  const Eigen::Matrix3d Ci = C.inverse();
  const double J = std::sqrt(C.determinant());
  PressureResponse r;
  r.stress = -p * J * Ci;
  r.tangent = -p * J * (dyad(Ci, Ci) - 2 * symmetric_product(Ci));
  r.stress_by_p = -J * Ci;
  r.constraint = -(J - 1);
  return r;
}

}  // namespace pneuma::mechanics

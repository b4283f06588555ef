#include "mechanics/materials/neo_hookean.h"

#include <cmath>

#include <Eigen/LU>

#include "core/error.h"
#include "mechanics/materials/modified_invariant.h"

namespace pneuma::mechanics {

void check(const NeoHookeanParams& p, const std::string& where) {
  if (!std::isfinite(p.mu) || p.mu <= 0) throw Error(where + ": shear modulus mu must be a positive number of MPa, got " + std::to_string(p.mu));
  if (!std::isfinite(p.lambda) || p.lambda < 0) throw Error(where + ": Lamé parameter lambda must be >= 0 MPa, got " + std::to_string(p.lambda));
}

StressTangent neo_hookean(const NeoHookeanParams& p, const Eigen::Matrix3d& C) {
  const Eigen::Matrix3d Ci = C.inverse();
  const double J = std::sqrt(C.determinant());
  const double lnJ = std::log(J);
  StressTangent out;
  out.energy = 0.5 * p.mu * (C.trace() - 3) - p.mu * lnJ + 0.5 * p.lambda * lnJ * lnJ;
  out.stress = p.mu * (Eigen::Matrix3d::Identity() - Ci) + p.lambda * lnJ * Ci;
  out.tangent = p.lambda * dyad(Ci, Ci) + 2 * (p.mu - p.lambda * lnJ) * symmetric_product(Ci);
  return out;
}

StressTangent isochoric_neo_hookean(const NeoHookeanParams& p, const Eigen::Matrix3d& C) {
  const ModifiedInvariant i1 = modified_invariant(Eigen::Matrix3d::Identity(), C, C.inverse(), std::pow(C.determinant(), -1.0 / 3));
  StressTangent out;
  out.energy = 0.5 * p.mu * (i1.value - 3);
  out.stress = p.mu * i1.first;
  out.tangent = 2 * p.mu * i1.second;
  return out;
}

}  // namespace pneuma::mechanics

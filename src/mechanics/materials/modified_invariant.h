#pragma once
// The isochoric ("modified") invariants Ibar = J^-2/3 (A : C), with A = I for I1bar and
// A = N (x) N for I4bar, and their first and second derivatives with respect to C:
//   dIbar/dC = J^-2/3 (A - I/3 C^-1)
//   d2Ibar/dC dC = J^-2/3 [-(A (x) C^-1 + C^-1 (x) A)/3 + I/9 C^-1 (x) C^-1 + I/3 C^-1 (.) C^-1]
// Shared by the laws that split off the volume change (muscle, isochoric neo-Hookean).
#include "mechanics/materials/voigt.h"

namespace pneuma::mechanics {

struct ModifiedInvariant {
  double value;
  Eigen::Matrix3d first;
  Mat6 second;
};

// Ci = C^-1, J23 = J^-2/3
inline ModifiedInvariant modified_invariant(const Eigen::Matrix3d& A, const Eigen::Matrix3d& C, const Eigen::Matrix3d& Ci, double J23) {
  const double I = (A.array() * C.array()).sum();
  ModifiedInvariant m;
  m.value = J23 * I;
  m.first = J23 * (A - I / 3 * Ci);
  m.second = J23 * (-(dyad(A, Ci) + dyad(Ci, A)) / 3 + I / 9 * dyad(Ci, Ci) + I / 3 * symmetric_product(Ci));
  return m;
}

}  // namespace pneuma::mechanics

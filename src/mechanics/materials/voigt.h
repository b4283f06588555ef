#pragma once
// Symmetric second- and fourth-order tensors in Voigt form, order 11, 22, 33, 12, 23, 13.
// Stress-like tensors carry no factor on the shear terms; a fourth-order tangent C holds the
// components C_IJKL at (IJ, KL), so that dS = C : dE reads dS_v = C_v * dE_v with engineering
// shears (2 dE_12, ...) in dE_v.
#include <Eigen/Core>

namespace pneuma::mechanics {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

inline constexpr int kVoigtI[6] = {0, 1, 2, 0, 1, 0};
inline constexpr int kVoigtJ[6] = {0, 1, 2, 1, 2, 2};

inline Vec6 to_voigt(const Eigen::Matrix3d& s) {
  Vec6 v;
  for (int a = 0; a < 6; ++a) v(a) = s(kVoigtI[a], kVoigtJ[a]);
  return v;
}

inline Eigen::Matrix3d from_voigt(const Vec6& v) {
  Eigen::Matrix3d s;
  for (int a = 0; a < 6; ++a) s(kVoigtI[a], kVoigtJ[a]) = s(kVoigtJ[a], kVoigtI[a]) = v(a);
  return s;
}

// (A (x) B)_IJKL = A_IJ B_KL
inline Mat6 dyad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return to_voigt(a) * to_voigt(b).transpose(); }

// (A (.) A)_IJKL = (A_IK A_JL + A_IL A_JK) / 2; for A = C^-1 this is -dC^-1/dC.
inline Mat6 symmetric_product(const Eigen::Matrix3d& a) {
  Mat6 m;
  for (int p = 0; p < 6; ++p)
    for (int q = 0; q < 6; ++q) {
      const int i = kVoigtI[p], j = kVoigtJ[p], k = kVoigtI[q], l = kVoigtJ[q];
      m(p, q) = 0.5 * (a(i, k) * a(j, l) + a(i, l) * a(j, k));
    }
  return m;
}

// What every hyperelastic law returns at a material point: the strain energy per reference
// volume W (MPa), the second Piola-Kirchhoff stress S = 2 dW/dC (MPa) and the tangent
// C = 4 d2W/dC dC (MPa), Voigt.
struct StressTangent {
  double energy = 0;
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
  Mat6 tangent = Mat6::Zero();
};

}  // namespace pneuma::mechanics

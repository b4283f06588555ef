#include "mechanics/elements/solid_tetrahedron.h"

namespace pneuma::mechanics {

Eigen::Matrix3d deformation_gradient(const P1Tetrahedron& ref, const NodalDisplacements& u) {
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  for (int a = 0; a < 4; ++a) F += u[static_cast<std::size_t>(a)] * ref.gradient[static_cast<std::size_t>(a)].transpose();
  return F;
}

Eigen::Matrix<double, 6, 12> strain_displacement(const P1Tetrahedron& ref, const Eigen::Matrix3d& F) {
  Eigen::Matrix<double, 6, 12> B;
  for (int a = 0; a < 4; ++a) {
    const Eigen::Vector3d& g = ref.gradient[static_cast<std::size_t>(a)];
    for (int i = 0; i < 3; ++i) {
      const int c = 3 * a + i;
      B(0, c) = F(i, 0) * g(0);
      B(1, c) = F(i, 1) * g(1);
      B(2, c) = F(i, 2) * g(2);
      B(3, c) = F(i, 0) * g(1) + F(i, 1) * g(0);
      B(4, c) = F(i, 1) * g(2) + F(i, 2) * g(1);
      B(5, c) = F(i, 0) * g(2) + F(i, 2) * g(0);
    }
  }
  return B;
}

void add_internal_force(const P1Tetrahedron& ref, const Eigen::Matrix<double, 6, 12>& B, const Eigen::Matrix3d& S, Vec12& f) {
  f.noalias() += ref.volume * B.transpose() * to_voigt(S);
}

void add_stiffness(const P1Tetrahedron& ref, const Eigen::Matrix<double, 6, 12>& B, const Eigen::Matrix3d& S, const Mat6& C, Mat12& K) {
  K.noalias() += ref.volume * B.transpose() * C * B;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const double g = ref.volume * ref.gradient[static_cast<std::size_t>(a)].dot(S * ref.gradient[static_cast<std::size_t>(b)]);
      for (int i = 0; i < 3; ++i) K(3 * a + i, 3 * b + i) += g;
    }
}

}  // namespace pneuma::mechanics

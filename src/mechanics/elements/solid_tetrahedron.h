#pragma once
// The total Lagrangian linear tetrahedron at finite strain: deformation gradient, the nonlinear
// strain-displacement matrix B (dE = B du, Voigt with engineering shears) and, for a given
// second Piola-Kirchhoff stress S and tangent C, the nodal internal forces and the consistent
// stiffness (material B^T C B plus geometric g_a . S g_b), all integrated over the reference
// element (F is constant in a P1 tetrahedron, so one point is exact).
#include <array>

#include <Eigen/Core>

#include "mechanics/elements/p1_tetrahedron.h"
#include "mechanics/materials/voigt.h"

namespace pneuma::mechanics {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;
using NodalDisplacements = std::array<Eigen::Vector3d, 4>;

Eigen::Matrix3d deformation_gradient(const P1Tetrahedron& ref, const NodalDisplacements& u);

Eigen::Matrix<double, 6, 12> strain_displacement(const P1Tetrahedron& ref, const Eigen::Matrix3d& F);

// f = V B^T S;  K = V (B^T C B + G), G_(ai)(bj) = delta_ij g_a . S g_b
void add_internal_force(const P1Tetrahedron& ref, const Eigen::Matrix<double, 6, 12>& B, const Eigen::Matrix3d& S, Vec12& f);
void add_stiffness(const P1Tetrahedron& ref, const Eigen::Matrix<double, 6, 12>& B, const Eigen::Matrix3d& S, const Mat6& C, Mat12& K);

}  // namespace pneuma::mechanics

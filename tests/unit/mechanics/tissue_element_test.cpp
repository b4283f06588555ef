// The tetrahedron's forces are the derivatives of its energy and its tangent blocks the
// derivatives of its forces (finite differences), for each law and volumetric treatment.
#include <gtest/gtest.h>

#include <cmath>

#include "fd_support.h"
#include "mechanics/elements/tissue_element.h"

using namespace pneuma;
using namespace pneuma::mechanics;

namespace {

P1Tetrahedron reference_tet() {
  return p1_tetrahedron({0, 0, 0}, {2.1, 0.2, -0.1}, {0.3, 1.8, 0.2}, {-0.2, 0.4, 2.4});
}

ElementState deformed_state(double scale) {
  ElementState s;
  const Eigen::Matrix3d F = test::sample_deformation(scale);
  const P1Tetrahedron t = reference_tet();
  const std::array<Eigen::Vector3d, 4> X = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.1, 0.2, -0.1), Eigen::Vector3d(0.3, 1.8, 0.2),
                                            Eigen::Vector3d(-0.2, 0.4, 2.4)};
  for (int a = 0; a < 4; ++a) s.u[static_cast<std::size_t>(a)] = (F - Eigen::Matrix3d::Identity()) * X[static_cast<std::size_t>(a)] + Eigen::Vector3d(0.01 * a, -0.02 * a * a, 0.015);
  s.p << 0.02, -0.01, 0.035, 0.005;
  s.fibre = Eigen::Vector3d(0.3, 0.9, 0.1).normalized();
  s.activation = 0.6;
  (void)t;
  return s;
}

ElementState perturbed(ElementState s, int dof, double h) {
  if (dof < 12) s.u[static_cast<std::size_t>(dof / 3)](dof % 3) += h;
  else s.p(dof - 12) += h;
  return s;
}

// The largest relative errors of forces vs energy and of the tangent vs forces.
std::pair<double, double> element_fd_errors(const ElementLaw& law, const ElementState& s) {
  const P1Tetrahedron ref = reference_tet();
  const ElementResponse r = evaluate_element(law, ref, s, true);
  const int n = law.has_pressure() ? 16 : 12;
  Eigen::MatrixXd K(n, n);
  K.topLeftCorner(12, 12) = r.k_uu;
  if (n == 16) {
    K.topRightCorner(12, 4) = r.k_up;
    K.bottomLeftCorner(4, 12) = r.k_pu;
    K.bottomRightCorner(4, 4) = r.k_pp;
  }
  Eigen::VectorXd f(n);
  f.head(12) = r.force_u;
  if (n == 16) f.tail(4) = r.force_p;
  Eigen::VectorXd f_fd(n);
  Eigen::MatrixXd K_fd(n, n);
  const double h = 1e-6;
  for (int d = 0; d < n; ++d) {
    const ElementResponse plus = evaluate_element(law, ref, perturbed(s, d, h), false);
    const ElementResponse minus = evaluate_element(law, ref, perturbed(s, d, -h), false);
    f_fd(d) = (plus.energy - minus.energy) / (2 * h);
    Eigen::VectorXd fp(n), fm(n);
    fp.head(12) = plus.force_u;
    fm.head(12) = minus.force_u;
    if (n == 16) fp.tail(4) = plus.force_p, fm.tail(4) = minus.force_p;
    K_fd.col(d) = (fp - fm) / (2 * h);
  }
  // a porous element's pressure rows are a volume balance, not an energy's derivative: only its
  // displacement rows are checked against the energy
  const int n_energy = law.volumetric == Volumetric::Biphasic ? 12 : n;
  return {(f - f_fd).head(n_energy).cwiseAbs().maxCoeff() / f.head(n_energy).cwiseAbs().maxCoeff(),
          (K - K_fd).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff()};
}

constexpr double kFdTol = 1e-6;

}  // namespace

TEST(TissueElement, CompressibleNeoHookeanForcesAndTangent) {
  ElementLaw law;
  law.neo_hookean = {5.18, 10.05};  // tendon
  for (double scale : {0.3, 1.0}) {
    const auto [ef, ek] = element_fd_errors(law, deformed_state(scale));
    EXPECT_LT(ef, kFdTol);
    EXPECT_LT(ek, kFdTol);
  }
}

TEST(TissueElement, MixedMuscleForcesAndTangent) {
  ElementLaw law;
  law.kind = LawKind::Muscle;
  law.volumetric = Volumetric::Mixed;
  for (double kappa : {std::numeric_limits<double>::infinity(), 50.0})
    for (double scale : {0.25, 0.6}) {
      law.bulk_modulus = kappa;
      const auto [ef, ek] = element_fd_errors(law, deformed_state(scale));
      EXPECT_LT(ef, kFdTol) << "kappa " << kappa;
      EXPECT_LT(ek, kFdTol) << "kappa " << kappa;
    }
}

// The Brezzi-Pitkaranta block of a mixed element is -tau V L, L_ab = grad N_a . grad N_b, with
// tau = beta h^2 / modulus, h = (6 sqrt 2 V)^(1/3): the modulus is the matrix's 2bc, or with
// stabilisation_with_active_stress that plus T0 gamma alpha; the forces and tangent stay the
// energy's derivatives either way (tau does not depend on the displacement).
TEST(TissueElement, MixedMusclePressureStabilisationScalesWithTheActiveStress) {
  ElementLaw law;
  law.kind = LawKind::Muscle;
  law.volumetric = Volumetric::Mixed;
  law.muscle.c = 0.002058;
  law.muscle.b = 1.4939;
  law.muscle.T0 = 0.3;
  const P1Tetrahedron ref = reference_tet();
  const ElementState s = deformed_state(0.3);  // activation 0.6
  Eigen::Matrix4d L;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) L(a, b) = ref.gradient[static_cast<std::size_t>(a)].dot(ref.gradient[static_cast<std::size_t>(b)]);
  const double h = std::cbrt(6 * std::sqrt(2.0) * ref.volume);
  const double matrix = 2 * law.muscle.b * law.muscle.c;
  for (const bool with_active : {false, true}) {
    law.stabilisation_with_active_stress = with_active;
    const double modulus = matrix + (with_active ? law.muscle.T0 * s.activation : 0.0);
    const Eigen::Matrix4d expected = -law.stabilisation * h * h / modulus * ref.volume * L;
    const ElementResponse r = evaluate_element(law, ref, s, true);
    EXPECT_LT((r.k_pp - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff()) << "with the active stress " << with_active;
    const auto [ef, ek] = element_fd_errors(law, s);
    EXPECT_LT(ef, kFdTol);
    EXPECT_LT(ek, kFdTol);
  }
  // 0.18 MPa of isometric active stress against a 6.15 kPa matrix: tau 30 times smaller
  law.stabilisation_with_active_stress = false;
  const double plain = evaluate_element(law, ref, s, false).k_pp(0, 0);
  law.stabilisation_with_active_stress = true;
  EXPECT_NEAR(plain / evaluate_element(law, ref, s, false).k_pp(0, 0), (matrix + 0.18) / matrix, 1e-9);
}

TEST(TissueElement, PenaltyMuscleForcesAndTangent) {
  ElementLaw law;
  law.kind = LawKind::Muscle;
  law.volumetric = Volumetric::Penalty;
  law.bulk_modulus = 20;
  const auto [ef, ek] = element_fd_errors(law, deformed_state(0.4));
  EXPECT_LT(ef, kFdTol);
  EXPECT_LT(ek, kFdTol);
}

// The porous lung (thesis §4.1.1): both halves of the coupling (k_up, k_pu, which differ: the
// permeability follows the deformation) and the flow and stabilisation blocks, for a step with
// flow (dt > 0) from a different previous state. The permeability and time step are chosen so
// that the flow term is of the same size as the volume change (otherwise it would hide in round-off).
TEST(TissueElement, BiphasicLungForcesAndTangent) {
  ElementLaw law;
  law.neo_hookean = {0.3, 0.5};
  law.volumetric = Volumetric::Biphasic;
  law.permeability = 2.0;
  for (double scale : {0.2, 0.5}) {
    ElementState s = deformed_state(scale);
    s.dt = 0.7;
    s.J_previous = 0.93;
    s.p_previous << 0.01, 0.0, 0.02, -0.01;
    const auto [ef, ek] = element_fd_errors(law, s);
    EXPECT_LT(ef, kFdTol);
    EXPECT_LT(ek, kFdTol);
    const ElementResponse r = evaluate_element(law, reference_tet(), s, true);
    EXPECT_GT((r.k_pu - r.k_up.transpose()).norm(), 1e-3 * r.k_pu.norm()) << "deformation-dependent permeability: the coupling is not symmetric";
  }
}

// Without flow and with the pressure unchanged, the pressure rows are the volume change alone,
// and they sum to it: the stabilisation and the flow create no fluid volume.
TEST(TissueElement, BiphasicPressureRowsConserveVolume) {
  ElementLaw law;
  law.neo_hookean = {0.3, 0.5};
  law.volumetric = Volumetric::Biphasic;
  law.permeability = 2.0;
  ElementState s = deformed_state(0.4);
  s.dt = 0.5;
  s.J_previous = 0.97;
  s.p_previous << 0.03, -0.02, 0.0, 0.01;
  const P1Tetrahedron ref = reference_tet();
  const ElementResponse r = evaluate_element(law, ref, s, false);
  EXPECT_NEAR(r.force_p.sum(), -ref.volume * (r.J - s.J_previous), 1e-12 * ref.volume);
  s.dt = 0;
  const ElementResponse still = evaluate_element(law, ref, s, false);
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(still.force_p(a), -ref.volume / 4 * (still.J - s.J_previous), 1e-14);
}

TEST(TissueElement, RigidMotionGivesNoForce) {
  ElementLaw law;
  law.neo_hookean = {569.23, 853.85};
  ElementState s;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1, 0.5).normalized()).toRotationMatrix();
  const std::array<Eigen::Vector3d, 4> X = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2.1, 0.2, -0.1), Eigen::Vector3d(0.3, 1.8, 0.2),
                                            Eigen::Vector3d(-0.2, 0.4, 2.4)};
  for (int a = 0; a < 4; ++a) s.u[static_cast<std::size_t>(a)] = (R - Eigen::Matrix3d::Identity()) * X[static_cast<std::size_t>(a)] + Eigen::Vector3d(3, -1, 2);
  const ElementResponse r = evaluate_element(law, reference_tet(), s, false);
  EXPECT_LT(r.force_u.norm(), 1e-9);
  EXPECT_NEAR(r.J, 1, 1e-12);
}

TEST(TissueElement, InvertedElementReportsNaNEnergy) {
  ElementLaw law;
  law.neo_hookean = {1, 1};
  ElementState s;
  s.u[3] = Eigen::Vector3d(0.2, -0.4, -5);  // node 3 through the opposite face
  EXPECT_TRUE(std::isnan(evaluate_element(law, reference_tet(), s, true).energy));
}

// Cook's membrane, plane strain, incompressible (the muscle matrix, c [exp(b (I1bar - 3)) - 1]):
// the evidence for the mixed element. The stabilised P1-P1 (u, p) tetrahedron converges under
// refinement from coarse meshes; the displacement-only tetrahedron with a volumetric penalty
// (bulk modulus 1000 times the shear modulus, Poisson's ratio 0.4995) locks: far too stiff on
// the same meshes. Reference: the mixed element on a 32 x 32 mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/time_stepper.h"
#include "cooks_membrane_model.h"
#include "solve_helpers.h"

using namespace pneuma;
using namespace pneuma::mechanics;

namespace {

// vertical displacement of the top right corner (48, 60)
double cooks_tip_displacement(int n, Volumetric volumetric, double beta = ElementLaw{}.stabilisation) {
  auto c = test::cooks_membrane(n, volumetric, beta);
  MechanicsProblem pb(std::move(c.model));
  MechanicsState s = pb.initial_state();
  const SolveRun run = test::solve_in_steps(pb, s, 4, 1e-9);
  EXPECT_TRUE(run.completed) << run.failure;
  return s.u(3 * c.tip_node + 1);
}

}  // namespace

TEST(CooksMembrane, MixedElementConvergesAndPenaltyElementLocks) {
  const double reference = cooks_tip_displacement(64, Volumetric::Mixed);
  std::map<int, std::pair<double, double>> tip;
  for (int n : {4, 8, 16, 32}) tip[n] = {cooks_tip_displacement(n, Volumetric::Mixed), cooks_tip_displacement(n, Volumetric::Penalty)};
  std::cout << "Cook's membrane, tip displacement (mm); mixed 64 x 64: " << reference << "\n";
  for (const auto& [n, d] : tip) std::cout << "  " << n << " x " << n << ": mixed " << d.first << ", penalty " << d.second << "\n";
  EXPECT_GT(reference, 5) << "a large deformation";
  EXPECT_NEAR(tip[8].first, reference, 0.08 * reference) << "mixed, 8 x 8";
  EXPECT_NEAR(tip[16].first, reference, 0.03 * reference) << "mixed, 16 x 16";
  for (int n : {4, 8}) {
    const double e = std::abs(tip[n].first - reference), e2 = std::abs(tip[2 * n].first - reference);
    EXPECT_GT(e / e2, 1.8) << "mixed: the error at least nearly halves from " << n << " to " << 2 * n;
  }
  EXPECT_LT(tip[16].second, 0.5 * reference) << "penalty, 16 x 16: locked";
  EXPECT_LT(tip[32].second, 0.6 * reference) << "penalty, 32 x 32: still locked";
}

// The stabilisation parameter beta in tau = beta h^2 / mu: too small and the element is still
// stiff on coarse meshes, too large and it overshoots (an artificial compressibility). The
// default 0.3 was chosen from this sweep (docs/solve.md).
TEST(CooksMembrane, StabilisationSweep) {
  const double reference = cooks_tip_displacement(32, Volumetric::Mixed);
  for (double beta : {0.03, 0.1, 0.3, 1.0}) {
    std::cout << "beta " << beta << ":";
    for (int n : {4, 8, 16}) std::cout << " " << n << " x " << n << " " << cooks_tip_displacement(n, Volumetric::Mixed, beta);
    std::cout << "\n";
  }
  // with the default, 8 x 8 is closer to the fine mesh than with a tenth of it
  EXPECT_LT(std::abs(cooks_tip_displacement(8, Volumetric::Mixed) - reference),
            std::abs(cooks_tip_displacement(8, Volumetric::Mixed, 0.1 * ElementLaw{}.stabilisation) - reference));
}

// Linear-elastic bending against a closed form: a slender cantilever (48 x 4 x 1 mm, E = 1,
// nu = 1/3), clamped at one end, a shear force at the other; the tip deflection tends to
// Timoshenko's P L^3 / (3 E I) + P L / (kappa G A), kappa = 5/6. The compressible neo-Hookean
// law under a millionth of the load is linear elastic with the same E and nu. P1 tetrahedra are
// stiff in bending and converge from below at second order; the Richardson extrapolation of the
// two finer meshes is checked (the clamp also holds u_z, so slightly stiffer than the beam).
TEST(LinearElasticBending, SlenderCantileverTendsToTimoshenko) {
  const double L = 48, H = 4, t = 1, E = 1, nu = 1.0 / 3, load_scale = 1e-6;
  const double I = t * H * H * H / 12, G = E / (2 * (1 + nu));
  const double timoshenko = L * L * L / (3 * E * I) + L / (5.0 / 6 * G * H * t);
  std::map<int, double> tip;
  for (int n : {12, 24, 48}) {
    const int nx = 4 * n, ny = n / 4;
    const auto mesh = test::structured_mesh(nx, ny, 1, [&](const Eigen::Vector3d& u) { return Eigen::Vector3d(L * u.x(), H * u.y(), t * u.z()); });
    FeModel m = test::single_law_model(mesh.points, mesh.tets, test::linear_elastic_law(E, nu));
    m.supports.push_back({"clamped", mesh.nodes_on(0, 0), {true, true, true}});
    m.tractions.push_back({"shear", mesh.faces_on(0, 1), Eigen::Vector3d(0, load_scale / (H * t), 0), Curve::constant(1)});
    MechanicsProblem pb(std::move(m));
    MechanicsState s = pb.initial_state();
    ASSERT_TRUE(test::solve_in_steps(pb, s, 1, 1e-10).completed);
    double sum = 0;
    for (int j = 0; j <= ny; ++j)
      for (int k = 0; k <= 1; ++k) sum += s.u(3 * mesh.node(nx, j, k) + 1);
    tip[n] = sum / (2 * (ny + 1)) / load_scale;
    std::cout << "cantilever " << nx << " x " << ny << ": tip " << tip[n] << " (Timoshenko " << timoshenko << ")\n";
    EXPECT_LT(tip[n], timoshenko) << "a conforming displacement element is stiffer than the beam";
  }
  const double ratio = (tip[24] - tip[12]) / (tip[48] - tip[24]);
  EXPECT_GT(ratio, 2.5) << "second-order convergence (ratio 4 in the limit)";
  const double extrapolated = tip[48] + (tip[48] - tip[24]) / (ratio - 1);
  std::cout << "cantilever: extrapolated " << extrapolated << "\n";
  EXPECT_NEAR(extrapolated, timoshenko, 0.01 * timoshenko);
}

// Cook's membrane in linear elasticity (E = 1, nu = 1/3, a total shear force of 1, plane stress
// as a thin slab with free faces): the tip displacement converges monotonically from below.
// The converged value, about 25.1, is 4.7 % above the 23.96 usually quoted for this problem
// (Cook et al. 1989); an independent plane-stress CST code on the same geometry and load gives
// 24.79 (64 x 64) and 25.03 (128 x 128), so the gap is in the reference as quoted, not in the
// element (docs/solve.md). The assertion is the convergence.
TEST(CooksMembrane, LinearLimitConvergesMonotonically) {
  const double load_scale = 1e-3, thickness = 1;
  std::map<int, double> tip;
  for (int n : {8, 16, 32, 64}) {
    const auto mesh = test::cooks_membrane_mesh(n, thickness);
    FeModel m = test::single_law_model(mesh.points, mesh.tets, test::linear_elastic_law(1, 1.0 / 3));
    m.supports.push_back({"clamped", mesh.nodes_on(0, 0), {true, true, true}});
    m.tractions.push_back({"shear", mesh.faces_on(0, 1), Eigen::Vector3d(0, load_scale / (16 * thickness), 0), Curve::constant(1)});
    MechanicsProblem pb(std::move(m));
    MechanicsState s = pb.initial_state();
    ASSERT_TRUE(test::solve_in_steps(pb, s, 1, 1e-10).completed);
    tip[n] = 0.5 * (s.u(3 * mesh.node(n, n, 0) + 1) + s.u(3 * mesh.node(n, n, 1) + 1)) / load_scale;
    std::cout << "Cook's membrane, linear, plane stress, " << n << " x " << n << ": tip " << tip[n] << "\n";
  }
  for (int n : {8, 16}) {
    EXPECT_GT(tip[2 * n], tip[n]);
    EXPECT_GT((tip[2 * n] - tip[n]) / (tip[4 * n] - tip[2 * n]), 2.0) << "the increments shrink from " << n;
  }
  EXPECT_NEAR(tip[64], 24.79, 0.01 * 24.79) << "the independent CST value at 64 x 64 (different element, same limit)";
}

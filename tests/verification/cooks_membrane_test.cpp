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

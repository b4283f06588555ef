// The heart's (and the lungs') volume as the probes measure it (simulation/element_measures.h):
// the deformed volume of a ball meshed by tetrahedra, its points moved radially by
// u(X) = a (|X| / R)^2 X, against the closed form 4/3 pi R^3 (1 + a)^3 of the ball it becomes.
// The mesh is polyhedral, so the measure converges at second order in the cell size.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../verification/solve_helpers.h"
#include "../../verification/structured_mesh.h"
#include "simulation/element_measures.h"

using namespace pneuma;

namespace {

constexpr double kPi = 3.14159265358979323846;

// one octant of the ball of radius R, from the unit cube: each point pushed out radially so that
// the cube's outer faces lie on the sphere
double relative_error(int n, double R, double a) {
  const test::StructuredMesh mesh = test::box_mesh(n, Eigen::Vector3d(R, R, R));
  std::vector<Eigen::Vector3d> ball = mesh.points;
  for (auto& p : ball)
    if (p.norm() > 0) p *= p.cwiseAbs().maxCoeff() / p.norm();
  mechanics::ElementLaw law;
  law.neo_hookean = {1, 1};
  const mechanics::MechanicsProblem pb(test::single_law_model(ball, mesh.tets, law, "heart"));
  mechanics::MechanicsState s = pb.initial_state();
  for (std::size_t v = 0; v < ball.size(); ++v) s.u.segment<3>(3 * static_cast<Eigen::Index>(v)) = a * ball[v].squaredNorm() / (R * R) * ball[v];
  std::vector<int> all(mesh.tets.size());
  for (std::size_t e = 0; e < all.size(); ++e) all[e] = static_cast<int>(e);
  const double exact = 4.0 / 3 * kPi * std::pow(R * (1 + a), 3) / 8;
  return std::abs(simulation::deformed_volume(pb, all, s) - exact) / exact;
}

}  // namespace

TEST(CavityVolume, ADeformedBallsVolumeConvergesToTheClosedFormAtSecondOrder) {
  const double R = 40, a = -0.15;  // a heart-sized ball squeezed to 85 % of its radius
  const double e4 = relative_error(4, R, a), e8 = relative_error(8, R, a), e16 = relative_error(16, R, a);
  std::printf("deformed ball volume, relative error: n 4 %.2e, n 8 %.2e, n 16 %.2e (ratios %.2f, %.2f)\n", e4, e8, e16, e4 / e8, e8 / e16);
  EXPECT_GT(e4 / e8, 3.0);
  EXPECT_GT(e8 / e16, 3.0);
  EXPECT_LT(e16, 5e-3);
}

// A muscle pulling from an origin outside the model (mechanics::MusclePull: the scalenes on the
// first ribs) against closed forms:
//  - one node's pull: its force is F toward the origin, and it is the gradient of the potential
//    F |O - x| (central differences), so its tangent is that potential's Hessian;
//  - a block in uniaxial strain lifted by pulls that follow its top: each top node pulled toward
//    its own origin, offset (c, 0, D) from the node, with its share of P by its area (the
//    consistent load of a uniform traction), the top's nodes held across. The top rises by
//    w = H (s - 1), and the pulls' vertical part P (D - w) / sqrt(c^2 + (D - w)^2) falls as it
//    rises; the block carries it, A [mu (s - 1/s) + lambda ln(s) / s] (a scalar equation,
//    solved here by bisection). The lateral part, P c / sqrt(...), is the holds' across the top;
//  - the assembled tangent against central differences of the residual, the pull's nodes free.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/loads/muscle_pull.h"
#include "solve_helpers.h"
#include "structured_mesh.h"

using namespace pneuma;
using namespace pneuma::mechanics;

TEST(MusclePull, PullsTowardItsOriginAsTheGradientOfItsPotential) {
  const Eigen::Vector3d origin(3, -2, 40), x(1, 2, 5);
  const double F = 7;
  const PullOnNode p = pull_toward(x, origin, F);
  EXPECT_NEAR(p.force.norm(), F, 1e-12);
  EXPECT_GT(p.force.dot(origin - x), 0);  // toward the origin, not away from it
  auto potential = [&](const Eigen::Vector3d& y) { return F * (origin - y).norm(); };
  const double h = 1e-5;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(a);
    EXPECT_NEAR(p.force(a), -(potential(x + d) - potential(x - d)) / (2 * h), 1e-8 * F);
    const Eigen::Vector3d dk = -(pull_toward(x + d, origin, F).force - pull_toward(x - d, origin, F).force) / (2 * h);
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(p.stiffness(b, a), dk(b), 1e-7);
  }
  // along the line the pull does not stiffen; across it, by F / L
  const Eigen::Vector3d e = (origin - x).normalized();
  EXPECT_NEAR((p.stiffness * e).norm(), 0, 1e-12);
  const Eigen::Vector3d across = e.cross(Eigen::Vector3d::UnitX()).normalized();
  EXPECT_NEAR(across.dot(p.stiffness * across), F / (origin - x).norm(), 1e-12);
  EXPECT_THROW(pull_toward(origin, origin, F), Error);
}

namespace {

struct PulledBlock {
  test::StructuredMesh mesh;
  FeModel model;
  std::vector<int> top;
};

// the block [0, L]^2 x [0, H] on its bottom face (held in z), its sides on rollers; each top node
// pulled toward its own origin, offset (c, 0, D) from it, with its area's share of P
PulledBlock pulled_block(double L, double H, double mu, double lambda, double P, double c, double D, bool holds) {
  PulledBlock b{test::box_mesh(3, Eigen::Vector3d(L, L, H)), {}, {}};
  ElementLaw law;
  law.neo_hookean = {mu, lambda};
  b.model = test::single_law_model(b.mesh.points, b.mesh.tets, law);
  b.top = b.mesh.nodes_on(2, 1.0);
  if (holds) {
    test::add_side_rollers(b.model, b.mesh);
    FixedSupport bottom;
    bottom.name = "bottom";
    bottom.nodes = b.mesh.nodes_on(2, 0.0);
    bottom.components = {false, false, true};
    b.model.supports.push_back(bottom);
    FixedSupport across;
    across.name = "top";
    across.nodes = b.top;
    across.components = {true, true, false};
    b.model.supports.push_back(across);
  } else {
    b.model.supports.push_back(test::held("bottom", b.mesh.nodes_on(2, 0.0)));
  }
  std::vector<double> area(b.mesh.points.size(), 0.0);
  for (const auto& t : b.mesh.faces_on(2, 1.0)) {
    const auto& x0 = b.mesh.points[static_cast<std::size_t>(t[0])];
    const double a = 0.5 * (b.mesh.points[static_cast<std::size_t>(t[1])] - x0).cross(b.mesh.points[static_cast<std::size_t>(t[2])] - x0).norm();
    for (int v : t) area[static_cast<std::size_t>(v)] += a / 3;
  }
  for (int v : b.top)
    b.model.pulls.push_back({"pull", {v}, b.mesh.points[static_cast<std::size_t>(v)] + Eigen::Vector3d(c, 0, D), P * area[static_cast<std::size_t>(v)] / (L * L), Curve::ramp(0, 1, 0, 1)});
  return b;
}

}  // namespace

TEST(MusclePull, ABlockLiftedByPullsThatFollowItMatchesTheClosedForm) {
  const double L = 10, H = 10, A = L * L, mu = 1, lambda = 1, P = 64, c = 8, D = 6;
  PulledBlock b = pulled_block(L, H, mu, lambda, P, c, D, true);
  const MechanicsProblem pb(b.model);
  EXPECT_TRUE(pb.symmetric());
  MechanicsState s = pb.initial_state();
  const SolveRun run = test::solve_in_steps(pb, s, 4, 1e-11);
  ASSERT_TRUE(run.completed) << run.failure;
  auto lift = [&](double w) { return P * (D - w) / std::hypot(c, D - w); };
  auto f = [&](double st) { return A * (mu * (st - 1 / st) + lambda * std::log(st) / st) - lift(H * (st - 1)); };
  double lo = 1, hi = 2;
  for (int i = 0; i < 200; ++i) (f(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  const double stretch = 0.5 * (lo + hi), w = H * (stretch - 1);
  ASSERT_GT(stretch, 1.1);  // a finite strain, and the pulls' direction turns with it
  ASSERT_LT(lift(w), 0.9 * lift(0));
  for (int v : b.top) EXPECT_NEAR(s.u(3 * v + 2), w, 1e-8 * w);
  // the block's internal force on its top carries the pulls' vertical parts, and none across
  const Eigen::Vector3d carried = pb.support_reaction(s, 1, "top");
  EXPECT_NEAR(carried.z(), lift(w), 1e-6 * lift(w));
  EXPECT_NEAR(carried.x(), 0, 1e-6 * lift(w));
  // the pulls as the budget sees them: lifting by lift(w), and their lateral parts, which the
  // holds across the top take
  const auto loads = pb.external_loads(s, 1);
  ASSERT_EQ(loads.size(), b.top.size());
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& l : loads) {
    EXPECT_EQ(l.kind, "pull");
    for (int v : b.top) total += l.force.segment<3>(3 * v);
  }
  EXPECT_NEAR(total.z(), lift(w), 1e-8 * lift(w));
  EXPECT_NEAR(total.x(), P * c / std::hypot(c, D - w), 1e-8 * P);
  EXPECT_NEAR(total.y(), 0, 1e-12 * P);
}

TEST(MusclePull, AssembledTangentMatchesFiniteDifferences) {
  PulledBlock b = pulled_block(10, 6, 1, 2, 40, 5, 4, false);  // the top free in every direction
  b.model.pulls.push_back({"shared", b.mesh.nodes_on(0, 1.0), Eigen::Vector3d(30, 5, 3), 12, Curve::ramp(0, 1, 0, 1)});
  const MechanicsProblem pb(b.model);
  MechanicsState s = pb.initial_state();
  for (Eigen::Index i = 0; i < s.u.size(); ++i) s.u(i) = 0.3 * std::sin(0.37 * static_cast<double>(i));
  test::expect_tangent_matches_residual(pb, s, StepTime(0.5));
}

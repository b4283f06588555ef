// GMRES and the rules of KrylovReuseSolver (krylov_reuse_solver.h) on small sparse systems
// whose solutions a dense LU gives.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "mechanics/solver/krylov_reuse_solver.h"

using namespace pneuma::mechanics;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

namespace {

// A non-symmetric banded matrix like a tangent under follower loads: a diffusion stencil, a
// convective skew part of size `skew`, a diagonal shift.
Sparse banded(int n, double skew, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2 + shift + 0.1 * std::sin(i));
    if (i > 0) t.emplace_back(i, i - 1, -1 - skew);
    if (i + 1 < n) t.emplace_back(i, i + 1, -1 + skew);
    if (i + 7 < n) {  // a longer coupling, both ways: a pattern a band solver would not see
      t.emplace_back(i, i + 7, 0.2);
      t.emplace_back(i + 7, i, 0.2);
    }
  }
  Sparse K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

Eigen::VectorXd rhs(int n) {
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = std::cos(0.3 * i) + 0.5;
  return b;
}

Eigen::VectorXd dense_solve(const Sparse& K, const Eigen::VectorXd& b) { return Eigen::MatrixXd(K).partialPivLu().solve(b); }

double relative_residual(const Sparse& K, const Eigen::VectorXd& x, const Eigen::VectorXd& b) { return (b - K * x).norm() / b.norm(); }

}  // namespace

TEST(Gmres, WithTheExactInverseAsPreconditionerConvergesInOneIteration) {
  const Sparse K = banded(60, 0.3, 0.5);
  const Eigen::VectorXd b = rhs(60);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(K);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(dense);
  Eigen::VectorXd x;
  bool converged = false;
  const int its = gmres(K, b, [&](const Eigen::VectorXd& v) { return Eigen::VectorXd(lu.solve(v)); }, 1e-12, 20, x, converged);
  EXPECT_TRUE(converged);
  EXPECT_EQ(its, 1);
  EXPECT_LT(relative_residual(K, x, b), 1e-12);
}

TEST(Gmres, UnpreconditionedReachesTheSolutionWithinTheDimension) {
  // in exact arithmetic GMRES ends in at most n iterations; a well-conditioned n = 12 does so
  const int n = 12;
  const Sparse K = banded(n, 0.4, 1.0);
  const Eigen::VectorXd b = rhs(n);
  Eigen::VectorXd x;
  bool converged = false;
  const int its = gmres(K, b, [](const Eigen::VectorXd& v) { return v; }, 1e-12, n, x, converged);
  EXPECT_TRUE(converged);
  EXPECT_LE(its, n);
  EXPECT_LT((x - dense_solve(K, b)).norm() / x.norm(), 1e-10);
}

TEST(Gmres, ReportsFailureWhenItRunsOutOfIterations) {
  const Sparse K = banded(200, 0.0, 0.0);  // the 1D Laplacian's condition number ~ n^2: slow unpreconditioned
  Eigen::VectorXd x;
  bool converged = true;
  const int its = gmres(K, rhs(200), [](const Eigen::VectorXd& v) { return v; }, 1e-12, 5, x, converged);
  EXPECT_EQ(its, 5);
  EXPECT_FALSE(converged);
  EXPECT_TRUE(x.allFinite());
}

TEST(Gmres, ZeroRightHandSideGivesZero) {
  Eigen::VectorXd x;
  bool converged = false;
  EXPECT_EQ(gmres(banded(10, 0, 1), Eigen::VectorXd::Zero(10), [](const Eigen::VectorXd& v) { return v; }, 1e-12, 5, x, converged), 0);
  EXPECT_TRUE(converged);
  EXPECT_EQ(x.norm(), 0);
}

TEST(KrylovReuseSolver, SolvesALaterTangentOnTheFirstFactorsAndRefactorisesOnlyWhenItStopsPaying) {
  const int n = 300;
  KrylovSettings cfg;
  cfg.tolerance = 1e-11;
  cfg.max_iterations = 30;
  cfg.refactorise_above = 8;
  KrylovReuseSolver solver(make_linear_solver(LinearSolverKind::Umfpack, false), cfg);
  const Eigen::VectorXd b = rhs(n);

  // 1. the first tangent is factorised and solved directly
  const Sparse K1 = banded(n, 0.3, 0.5);
  ASSERT_TRUE(solver.factorise(K1));
  Eigen::VectorXd x = solver.solve(b);
  EXPECT_EQ(solver.last_iterations(), 0);
  EXPECT_EQ(solver.times().factorisations, 1);
  EXPECT_LT(relative_residual(K1, x, b), 1e-12);

  // 2. a tangent a few per cent away: GMRES on K1's factors, no new factorisation, K2's answer
  const Sparse K2 = banded(n, 0.33, 0.52);
  ASSERT_TRUE(solver.factorise(K2));
  x = solver.solve(b);
  EXPECT_EQ(solver.times().factorisations, 1);
  EXPECT_GT(solver.last_iterations(), 0);
  EXPECT_LE(solver.last_iterations(), cfg.refactorise_above);
  EXPECT_LT(relative_residual(K2, x, b), cfg.tolerance);
  EXPECT_LT((x - dense_solve(K2, b)).norm() / x.norm(), 1e-9);

  // 2b. a second solve with no new tangent (Newton's terminal reuse): K2 again
  const Eigen::VectorXd x_again = solver.solve(3 * b);
  EXPECT_GT(solver.last_iterations(), 0);
  EXPECT_EQ(solver.times().factorisations, 1);
  EXPECT_LT(relative_residual(K2, x_again, 3 * b), cfg.tolerance);

  // 3. a tangent far away: GMRES gives up within max_iterations, the tangent is factorised
  //    and solved directly
  const Sparse K3 = banded(n, 0.9, 0.01);
  ASSERT_TRUE(solver.factorise(K3));
  x = solver.solve(b);
  EXPECT_EQ(solver.times().factorisations, 2);
  EXPECT_EQ(solver.times().krylov_failures, 1);
  EXPECT_LT(relative_residual(K3, x, b), 1e-12);

  // 4. a solve on the (now matching) factors of K3 needs no Krylov iteration
  x = solver.solve(2 * b);
  EXPECT_EQ(solver.last_iterations(), 0);
  EXPECT_LT(relative_residual(K3, x, 2 * b), 1e-12);
}

TEST(KrylovReuseSolver, ASolveThatTookManyIterationsRefactorisesTheNextTangent) {
  const int n = 300;
  KrylovSettings cfg;
  cfg.tolerance = 1e-11;
  cfg.max_iterations = 60;
  cfg.refactorise_above = 2;  // any real Krylov solve takes more
  cfg.factorisation_cost = 0;  // the cap alone
  KrylovReuseSolver solver(make_linear_solver(LinearSolverKind::Umfpack, false), cfg);
  const Eigen::VectorXd b = rhs(n);
  ASSERT_TRUE(solver.factorise(banded(n, 0.3, 0.5)));
  solver.solve(b);
  ASSERT_TRUE(solver.factorise(banded(n, 0.36, 0.55)));
  solver.solve(b);
  ASSERT_GT(solver.last_iterations(), cfg.refactorise_above);
  EXPECT_EQ(solver.times().factorisations, 1) << "that solve itself converged on the old factors";
  const Sparse K = banded(n, 0.37, 0.56);
  ASSERT_TRUE(solver.factorise(K));
  EXPECT_EQ(solver.times().factorisations, 2) << "the next tangent is factorised";
  const Eigen::VectorXd x = solver.solve(b);
  EXPECT_EQ(solver.last_iterations(), 0);
  EXPECT_LT(relative_residual(K, x, b), 1e-12);
}

TEST(KrylovReuseSolver, RenewsTheFactorsWhenASolveCostsMoreThanTheMeanSinceTheLastFactorisation) {
  // tangents drifting a little further each time, so GMRES on old factors takes more and more
  // iterations; with a factorisation worth 12 iterations the factors must be renewed right
  // after the first solve whose count exceeds (12 + the counts since the factorisation) / solves
  const int n = 300;
  KrylovSettings cfg;
  cfg.tolerance = 1e-11;
  cfg.max_iterations = 200;  // no give-up: the rule alone decides
  cfg.factorisation_cost = 12;
  KrylovReuseSolver solver(make_linear_solver(LinearSolverKind::Umfpack, false), cfg);
  const Eigen::VectorXd b = rhs(n);
  int expected_factorisations = 0, solves = 0;
  double cost = 0;
  bool stale = true;  // the first tangent is factorised
  int renewals = 0;
  for (int s = 0; s < 24; ++s) {
    const Sparse K = banded(n, 0.3 + 0.03 * s, 0.5 + 0.02 * s);
    ASSERT_TRUE(solver.factorise(K));
    if (stale) {
      ++expected_factorisations;
      solves = 0;
      cost = 0;
      stale = false;
    }
    const Eigen::VectorXd x = solver.solve(b);
    ASSERT_EQ(solver.times().factorisations, expected_factorisations) << "tangent " << s;
    EXPECT_LT(relative_residual(K, x, b), cfg.tolerance) << "tangent " << s;
    const int its = solver.last_iterations();
    ++solves;
    cost += its == 0 ? 1 : its;
    if (its > 0 && its > (cfg.factorisation_cost + cost) / solves) {
      stale = true;
      ++renewals;
    }
  }
  EXPECT_EQ(solver.times().krylov_failures, 0);
  EXPECT_GE(renewals, 2) << "the drift is large enough for the rule to renew the factors more than once";
  EXPECT_LT(expected_factorisations, 24) << "and small enough that the factors are kept for several tangents";
}

TEST(KrylovReuseSolver, AnExpensiveFactorisationIsKeptUntilGmresGivesUp) {
  const int n = 300;
  KrylovSettings cfg;
  cfg.tolerance = 1e-11;
  cfg.max_iterations = 200;
  cfg.factorisation_cost = 1e4;
  KrylovReuseSolver solver(make_linear_solver(LinearSolverKind::Umfpack, false), cfg);
  for (int s = 0; s < 10; ++s) {
    ASSERT_TRUE(solver.factorise(banded(n, 0.3 + 0.03 * s, 0.5 + 0.02 * s)));
    solver.solve(rhs(n));
  }
  EXPECT_EQ(solver.times().factorisations, 1);
  EXPECT_GT(solver.times().krylov_iterations, 10);
}

TEST(KrylovReuseSolver, ASingularLaterTangentFailsWithTheDirectSolversReason) {
  const int n = 50;
  KrylovSettings cfg;
  cfg.max_iterations = 10;
  KrylovReuseSolver solver(make_linear_solver(LinearSolverKind::Umfpack, false), cfg);
  ASSERT_TRUE(solver.factorise(banded(n, 0.3, 0.5)));
  Sparse singular = banded(n, 0.3, 0.5);
  for (int k = singular.outerIndexPtr()[7]; k < singular.outerIndexPtr()[8]; ++k) singular.valuePtr()[k] = 0;  // column 7 zero, pattern kept
  ASSERT_TRUE(solver.factorise(singular)) << "deferred: the kept factors are tried first";
  const Eigen::VectorXd x = solver.solve(rhs(n));
  EXPECT_FALSE(x.allFinite());
  EXPECT_NE(solver.failure_reason().find("singular"), std::string::npos) << solver.failure_reason();
}

// The forcing term of an inexact Newton method (newton.h) loosens one solve, and only that one:
// GMRES stops at the looser relative residual, in fewer iterations, and the next solve is back
// at the solver's own tolerance; a forcing term tighter than the tolerance changes nothing.
TEST(KrylovReuseSolver, AForcingTermLoosensTheNextSolveOnly) {
  const int n = 300;
  KrylovSettings cfg;
  cfg.tolerance = 1e-10;
  cfg.max_iterations = 200;
  cfg.factorisation_cost = 1e4;  // keep the first factors throughout
  KrylovReuseSolver solver(make_linear_solver(LinearSolverKind::Umfpack, false), cfg);
  const Eigen::VectorXd b = rhs(n);
  ASSERT_TRUE(solver.factorise(banded(n, 0.3, 0.5)));
  solver.solve(b);
  const Sparse K = banded(n, 0.45, 0.6);  // a later tangent: solved by GMRES on the first factors
  ASSERT_TRUE(solver.factorise(K));
  const Eigen::VectorXd tight = solver.solve(b);
  const int tight_its = solver.last_iterations();
  EXPECT_LT(relative_residual(K, tight, b), 1e-10);
  solver.set_forcing(1e-3);
  const Eigen::VectorXd loose = solver.solve(b);
  const int loose_its = solver.last_iterations();
  EXPECT_LT(relative_residual(K, loose, b), 1e-3);
  EXPECT_GT(relative_residual(K, loose, b), 1e-10) << "it stopped early";
  EXPECT_LT(loose_its, tight_its);
  const Eigen::VectorXd again = solver.solve(b);  // the forcing term was for one solve
  EXPECT_EQ(solver.last_iterations(), tight_its);
  EXPECT_LT(relative_residual(K, again, b), 1e-10);
  solver.set_forcing(1e-14);  // tighter than the tolerance: the tolerance holds
  solver.solve(b);
  EXPECT_EQ(solver.last_iterations(), tight_its);
}

#pragma once
// A direct solver whose factors are kept across Newton iterations and time steps: each tangent
// is solved by GMRES, right-preconditioned by the LU (or Cholesky) factors of an earlier
// tangent, and refactorised only when that stops paying.
//
// Why: on a model with porous lungs the factorisation dominates (the lungs are a volume, not a
// sheet, so their LU factors fill in; about 120 triangular solves cost one factorisation on
// the sample's breathing model), and in a quasi-static breathing cycle the tangent changes
// little from one iteration or step to the next, so the factors of an earlier one precondition
// it well.
//
// Rules (deterministic: iteration counts, never timings, decide):
//   - the first tangent of a pattern is factorised;
//   - the factors are renewed when keeping them costs more than renewing: a solve whose GMRES
//     took more iterations than the mean cost per solve since the last factorisation (the
//     factorisation counted as `factorisation_cost` iterations, a solve on matching factors as
//     one) marks them stale, and the next tangent is factorised. That is the renewal rule that
//     minimises the long-run cost per solve when the iterations grow as the factors age;
//   - so does a solve that took more than `refactorise_above` iterations (0: no such cap);
//   - a GMRES that has not reached `tolerance` after `max_iterations` refactorises the
//     tangent at hand and solves directly.
// A solve with no factorise() before it (Newton's terminal tangent reuse, newton.h) solves
// with the last tangent given, the same way.
// Each solve is the last given tangent's answer to `tolerance` (relative residual
// |b - K x| / |b|); a solve on factors of its own tangent is direct.
#include <functional>
#include <memory>
#include <string>

#include "mechanics/solver/linear_solver.h"

namespace pneuma::mechanics {

struct KrylovSettings {
  // relative residual |b - K x| / |b| of each solve. Newton needs no more (an inexact Newton
  // method, Dembo, Eisenstat & Steihaug 1982): the error a solve leaves shrinks the next
  // residual by the same factor at worst, 1e-4 against the tenfold or better of each of Newton's
  // own iterations near convergence, and the convergence test is on the true nonlinear
  // residual, so the converged state meets the same tolerances. On the breathing cycle it
  // halves the GMRES iterations of 1e-10 with the same Newton iterations (docs/solve.md).
  double tolerance = 1e-4;
  int max_iterations = 40;     // GMRES iterations (no restart) before a refactorisation
  // what one factorisation costs, in GMRES iterations: on the sample's breathing model a
  // factorisation takes 13 s and a GMRES iteration (a triangular solve pair, a product with
  // the tangent, the orthogonalisation) 0.2 s (docs/solve.md)
  double factorisation_cost = 60;
  int refactorise_above = 0;  // a solve that took more refactorises the next tangent (0: off)
};

class KrylovReuseSolver : public LinearSolver {
 public:
  KrylovReuseSolver(std::unique_ptr<LinearSolver> direct, KrylovSettings settings);
  bool factorise(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K) override;
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) override;
  std::string name() const override;
  std::string failure_reason() const override { return failure_.empty() ? direct_->failure_reason() : failure_; }
  // iterations of the last solve (0: solved with the factors of this very tangent)
  int last_iterations() const override { return last_iterations_; }
  // the next solve stops at max(tolerance, eta)
  void set_forcing(double eta) override { forcing_ = eta; }

 private:
  bool refactorise(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K);
  void sum_times();

  std::unique_ptr<LinearSolver> direct_;
  KrylovSettings cfg_;
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> K_;  // the last tangent given, while the factors are an earlier one's
  bool factored_ = false;       // the direct solver holds factors of some tangent
  bool factors_match_ = false;  // ... of the last tangent given
  bool refactorise_next_ = false;
  int last_iterations_ = 0;
  double forcing_ = 0;  // the next solve's relative residual, if looser than cfg_.tolerance
  int solves_on_factors_ = 0;      // solves since the last factorisation
  double iterations_on_factors_ = 0;  // their cost in iterations (a direct solve counts one)
  Eigen::Index rows_ = 0, nnz_ = 0;  // the pattern the factors belong to
  std::string failure_;
};

// GMRES without restart on K x = b, right-preconditioned by `precondition` (x = M⁻¹ y), from
// x = 0. Returns the iterations taken; `converged` says whether |b - K x| <= tol |b|.
int gmres(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K, const Eigen::VectorXd& b,
          const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& precondition, double tol, int max_iterations,
          Eigen::VectorXd& x, bool& converged);

}  // namespace pneuma::mechanics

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
//   - a solve whose GMRES took more than `refactorise_above` iterations marks the factors as
//     stale: the next tangent is factorised;
//   - a GMRES that has not reached `tolerance` after `max_iterations` refactorises the
//     tangent at hand and solves directly.
// A solve with no factorise() before it (Newton's terminal tangent reuse, newton.h) solves
// with the last tangent given, the same way.
// Each solve is the last given tangent's answer to `tolerance` (relative residual
// |b - K x| / |b|).
#include <functional>
#include <memory>
#include <string>

#include "mechanics/solver/linear_solver.h"

namespace pneuma::mechanics {

struct KrylovSettings {
  double tolerance = 1e-10;    // relative residual of each solve
  int max_iterations = 40;     // GMRES iterations (no restart) before a refactorisation
  int refactorise_above = 12;  // a solve that took more refactorises the next tangent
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
  Eigen::Index rows_ = 0, nnz_ = 0;  // the pattern the factors belong to
  std::string failure_;
};

// GMRES without restart on K x = b, right-preconditioned by `precondition` (x = M⁻¹ y), from
// x = 0. Returns the iterations taken; `converged` says whether |b - K x| <= tol |b|.
int gmres(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K, const Eigen::VectorXd& b,
          const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& precondition, double tol, int max_iterations,
          Eigen::VectorXd& x, bool& converged);

}  // namespace pneuma::mechanics

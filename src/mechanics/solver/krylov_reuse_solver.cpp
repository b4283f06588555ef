#include "mechanics/solver/krylov_reuse_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace pneuma::mechanics {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

int gmres(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K, const Eigen::VectorXd& b,
          const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& precondition, double tol, int max_iterations,
          Eigen::VectorXd& x, bool& converged) {
  x = Eigen::VectorXd::Zero(b.size());
  converged = false;
  const double beta = b.norm();
  if (beta == 0) {
    converged = true;
    return 0;
  }
  const int m = std::max(1, max_iterations);
  std::vector<Eigen::VectorXd> V{b / beta}, Z;  // Arnoldi basis; its preconditioned images
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs = Eigen::VectorXd::Zero(m), sn = Eigen::VectorXd::Zero(m);
  g(0) = beta;
  int k = 0;  // columns of H built
  for (int j = 0; j < m; ++j) {
    Z.push_back(precondition(V[static_cast<std::size_t>(j)]));
    Eigen::VectorXd w = K * Z.back();
    for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
      H(i, j) = w.dot(V[static_cast<std::size_t>(i)]);
      w -= H(i, j) * V[static_cast<std::size_t>(i)];
    }
    H(j + 1, j) = w.norm();
    for (int i = 0; i < j; ++i) {  // the earlier Givens rotations on the new column
      const double t = cs(i) * H(i, j) + sn(i) * H(i + 1, j);
      H(i + 1, j) = -sn(i) * H(i, j) + cs(i) * H(i + 1, j);
      H(i, j) = t;
    }
    const double r = std::hypot(H(j, j), H(j + 1, j));
    const bool breakdown = H(j + 1, j) <= std::numeric_limits<double>::min() * beta;  // the Krylov space holds the solution
    if (!breakdown) V.push_back(w / H(j + 1, j));
    cs(j) = r == 0 ? 1 : H(j, j) / r;
    sn(j) = r == 0 ? 0 : H(j + 1, j) / r;
    H(j, j) = r;
    H(j + 1, j) = 0;
    g(j + 1) = -sn(j) * g(j);
    g(j) = cs(j) * g(j);
    k = j + 1;
    if (std::abs(g(j + 1)) <= tol * beta || breakdown) break;
  }
  const Eigen::VectorXd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  for (int i = 0; i < k; ++i) x += y(i) * Z[static_cast<std::size_t>(i)];
  // the true residual decides: the recurrence's estimate drifts once the basis loses orthogonality
  converged = x.allFinite() && (b - K * x).norm() <= tol * beta;
  return k;
}

KrylovReuseSolver::KrylovReuseSolver(std::unique_ptr<LinearSolver> direct, KrylovSettings settings)
    : direct_(std::move(direct)), cfg_(settings) {}

std::string KrylovReuseSolver::name() const { return direct_->name() + ", its factors reused through GMRES"; }

bool KrylovReuseSolver::factorise(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K) {
  failure_.clear();
  const bool same_pattern = factored_ && K.rows() == rows_ && K.nonZeros() == nnz_;
  rows_ = K.rows();
  nnz_ = K.nonZeros();
  if (same_pattern && !refactorise_next_) {
    K_ = K;  // kept for GMRES: only a tangent the factors do not belong to is copied
    factors_match_ = false;
    return true;
  }
  return refactorise(K);
}

bool KrylovReuseSolver::refactorise(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K) {
  refactorise_next_ = false;
  solves_on_factors_ = 0;
  iterations_on_factors_ = 0;
  factored_ = direct_->factorise(K);
  factors_match_ = factored_;
  sum_times();
  return factored_;
}

Eigen::VectorXd KrylovReuseSolver::solve(const Eigen::VectorXd& rhs) {
  last_iterations_ = 0;
  if (factors_match_) {
    forcing_ = 0;
    Eigen::VectorXd x = direct_->solve(rhs);
    sum_times();
    ++solves_on_factors_;
    iterations_on_factors_ += 1;
    return x;
  }
  const auto t0 = Clock::now();
  Eigen::VectorXd x;
  bool converged = false;
  const double tol = std::max(cfg_.tolerance, forcing_);
  forcing_ = 0;
  const int its = gmres(K_, rhs, [&](const Eigen::VectorXd& v) { return direct_->solve(v); }, tol, cfg_.max_iterations, x, converged);
  sum_times();
  times_.krylov_iterations += its;
  times_.krylov_s += since(t0);
  last_iterations_ = its;
  if (converged) {
    ++solves_on_factors_;
    iterations_on_factors_ += its;
    const double mean_cost = (cfg_.factorisation_cost + iterations_on_factors_) / solves_on_factors_;
    if ((cfg_.factorisation_cost > 0 && its > mean_cost) || (cfg_.refactorise_above > 0 && its > cfg_.refactorise_above)) refactorise_next_ = true;
    return x;
  }
  // the old factors no longer precondition this tangent: factorise it
  ++times_.krylov_failures;
  if (!refactorise(K_)) {
    failure_ = fmt::format("{} (factorising the tangent after GMRES did not converge in {} iterations)", direct_->failure_reason(), its);
    return Eigen::VectorXd::Constant(rhs.size(), std::numeric_limits<double>::quiet_NaN());
  }
  x = direct_->solve(rhs);
  sum_times();
  return x;
}

void KrylovReuseSolver::sum_times() {
  const LinearSolverTimes& d = direct_->times();
  times_.analyse_s = d.analyse_s;
  times_.factorise_s = d.factorise_s;
  times_.solve_s = d.solve_s;
  times_.factorisations = d.factorisations;
}

}  // namespace pneuma::mechanics

#include "mechanics/solver/linear_solver.h"

#include <chrono>
#include <type_traits>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include "core/error.h"
#include "mechanics/solver/suitesparse_allocator.h"

namespace pneuma::mechanics {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using SparseLong = Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long>;
template <class Factor>
constexpr bool is_umfpack = std::is_same_v<Factor, Eigen::UmfPackLU<Sparse>> || std::is_same_v<Factor, Eigen::UmfPackLU<SparseLong>>;

// One wrapper for both Eigen front ends: analyse once per pattern, factorise every time.
template <class Factor>
class SuiteSparseSolver : public LinearSolver {
 public:
  explicit SuiteSparseSolver(std::string name) : name_(std::move(name)) {
    if constexpr (is_umfpack<Factor>) set_stage_umfpack_control(factor_.umfpackControl().data());
  }
  bool factorise(const Sparse& K) override {
    if constexpr (std::is_same_v<typename Factor::MatrixType, Sparse>) return factorise_matrix(K);
    else {
      wide_ = K;  // the same matrix with 64-bit indices
      return factorise_matrix(wide_);
    }
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) override {
    const auto t0 = Clock::now();
    Eigen::VectorXd x = factor_.solve(rhs);
    times_.solve_s += since(t0);
    return x;
  }
  std::string name() const override { return name_; }
  std::string failure_reason() const override {
    switch (status_) {
      case 0: return "";
      case UMFPACK_WARNING_singular_matrix: return "UMFPACK: singular matrix: a mechanism (too few supports?) or an unstable material state";
      case UMFPACK_ERROR_out_of_memory:
        return "UMFPACK: out of memory: its LU factors do not fit in memory; coarsen the mesh (size_scale) or leave tissues out";
      default: return "UMFPACK status " + std::to_string(status_);
    }
  }
  bool out_of_memory() const { return status_ == UMFPACK_ERROR_out_of_memory; }

 private:
  template <class Matrix>
  bool factorise_matrix(const Matrix& K) {
    if (!analysed_ || K.nonZeros() != nnz_ || K.rows() != rows_) {
      const auto t0 = Clock::now();
      factor_.analyzePattern(K);
      times_.analyse_s += since(t0);
      analysed_ = true;
      nnz_ = K.nonZeros();
      rows_ = K.rows();
    }
    const auto t0 = Clock::now();
    factor_.factorize(K);
    times_.factorise_s += since(t0);
    ++times_.factorisations;
    status_ = 0;
    if constexpr (is_umfpack<Factor>) {
#ifdef NDEBUG  // the accessor asserts on a missing numeric object, which is just what a failure may leave
      if (factor_.info() != Eigen::Success) status_ = factor_.umfpackFactorizeReturncode();
#endif
    }
    return factor_.info() == Eigen::Success;
  }

  Factor factor_;
  typename Factor::MatrixType wide_;
  std::string name_;
  bool analysed_ = false;
  int status_ = 0;  // UMFPACK's return code of the last factorisation
  Eigen::Index nnz_ = 0, rows_ = 0;
};

// UMFPACK with 32-bit indices, and with 64-bit ones once a factorisation has run out of memory:
// the 32-bit version counts its workspace in an int, which a large model's LU factors overflow
// (the quiet-breathing model with its soft tissue, 295k unknowns) although the memory is there.
class UmfpackSolver : public LinearSolver {
 public:
  bool factorise(const Sparse& K) override {
    bool ok;
    if (!wide_) {
      ok = narrow_.factorise(K);
      if (!ok && narrow_.out_of_memory()) wide_ = std::make_unique<SuiteSparseSolver<Eigen::UmfPackLU<SparseLong>>>("umfpack (64-bit indices)");
    }
    if (wide_) ok = wide_->factorise(K);
    sum_times();
    return ok;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) override {
    Eigen::VectorXd x = wide_ ? wide_->solve(rhs) : narrow_.solve(rhs);
    sum_times();
    return x;
  }
  std::string name() const override { return wide_ ? wide_->name() : narrow_.name(); }
  std::string failure_reason() const override { return wide_ ? wide_->failure_reason() : narrow_.failure_reason(); }

 private:
  void sum_times() {
    times_ = narrow_.times();
    if (wide_) {
      const auto& w = wide_->times();
      times_.analyse_s += w.analyse_s;
      times_.factorise_s += w.factorise_s;
      times_.solve_s += w.solve_s;
      times_.factorisations += w.factorisations;
    }
  }
  SuiteSparseSolver<Eigen::UmfPackLU<Sparse>> narrow_{"umfpack"};
  std::unique_ptr<SuiteSparseSolver<Eigen::UmfPackLU<SparseLong>>> wide_;
};

}  // namespace

void set_stage_umfpack_control(double* control) {
  // The tangents are symmetric in pattern (and in value but for follower loads): the
  // symmetric strategy with a METIS nested-dissection ordering fills less than the default
  // (bench/factorisation.cpp: 3.19 s against 4.12 s on the chapter-2 model). No iterative
  // refinement: Newton's next iteration corrects a rounding-level error anyway.
  control[UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS;
  control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
  control[UMFPACK_IRSTEP] = 0;
}

std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind, bool spd) {
  install_suitesparse_allocator();
  if (kind == LinearSolverKind::Automatic) kind = spd ? LinearSolverKind::Cholmod : LinearSolverKind::Umfpack;
  if (kind == LinearSolverKind::Cholmod) return std::make_unique<SuiteSparseSolver<Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower>>>("cholmod");
  if (kind == LinearSolverKind::Umfpack64) return std::make_unique<SuiteSparseSolver<Eigen::UmfPackLU<SparseLong>>>("umfpack (64-bit indices)");
  return std::make_unique<UmfpackSolver>();
}

LinearSolverKind parse_linear_solver(const std::string& name, const std::string& where) {
  if (name == "auto") return LinearSolverKind::Automatic;
  if (name == "cholmod") return LinearSolverKind::Cholmod;
  if (name == "umfpack") return LinearSolverKind::Umfpack;
  if (name == "umfpack64") return LinearSolverKind::Umfpack64;
  throw UsageError(where + ": linear solver must be auto, cholmod, umfpack or umfpack64, not '" + name + "'");
}

}  // namespace pneuma::mechanics

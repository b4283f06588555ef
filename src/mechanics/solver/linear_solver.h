#pragma once
// The linear solver behind Newton's method, through one interface. SuiteSparse back ends:
//   cholmod  supernodal Cholesky (CHOLMOD) for symmetric positive definite tangents
//            (compressible solids under dead loads);
//   umfpack  multifrontal LU (UMFPACK) for the rest: the mixed (u, p) tangent is symmetric
//            but indefinite, and follower pressure makes it non-symmetric.
// The symbolic analysis (ordering, elimination tree) is done on the first factorisation and
// reused while the pattern stays the same, which it does for a whole solve.
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace pneuma::mechanics {

// Umfpack starts with 32-bit indices and moves to 64-bit ones when a factorisation runs out of
// memory; Umfpack64 uses 64-bit indices from the start.
enum class LinearSolverKind { Automatic, Cholmod, Umfpack, Umfpack64 };

struct LinearSolverTimes {
  double analyse_s = 0, factorise_s = 0, solve_s = 0;
  int factorisations = 0;
  // KrylovReuseSolver only: GMRES's wall time (its preconditioner solves, also in solve_s,
  // included), its iterations, and the solves it gave up on (then factorised and solved directly)
  double krylov_s = 0;
  int krylov_iterations = 0, krylov_failures = 0;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  // false if the matrix is singular or (cholmod) not positive definite
  virtual bool factorise(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& K) = 0;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& rhs) = 0;
  virtual std::string name() const = 0;
  // why the last factorise() returned false and what to do, as the back end reports it ("" when
  // it says nothing)
  virtual std::string failure_reason() const { return ""; }
  // Krylov iterations of the last solve (0 for a direct solve)
  virtual int last_iterations() const { return 0; }
  // An iterative solver may stop the next solve at this relative residual |b - K x| / |b| (an
  // inexact Newton method's forcing term, newton.h) instead of its own tighter tolerance; a
  // direct solver ignores it.
  virtual void set_forcing(double /*relative_residual*/) {}
  const LinearSolverTimes& times() const { return times_; }

 protected:
  LinearSolverTimes times_;
};

// Automatic: cholmod when `spd` holds, umfpack otherwise.
std::unique_ptr<LinearSolver> make_linear_solver(LinearSolverKind kind, bool spd);

// The UMFPACK settings the stage uses, on a control array (UMFPACK_CONTROL entries, defaults set).
void set_stage_umfpack_control(double* control);

LinearSolverKind parse_linear_solver(const std::string& name, const std::string& where);

}  // namespace pneuma::mechanics

// GMRES on a solve-stage tangent, right-preconditioned by block factors instead of the whole
// system's LU: CHOLMOD's supernodal Cholesky of the displacement block A and an LU of the
// approximate pressure Schur complement S = C - B_pu diag(A)^-1 B_up, applied block lower
// triangular (y_u = A^-1 r_u, y_p = S^-1 (r_p - B_pu y_u)) or block diagonal. Counts the
// iterations each takes to the relative residuals of the solve stage's GMRES (1e-4) and of a
// tight solve (1e-8), against the whole system's LU, and what an iteration costs: whether a
// block route could beat the LU that the CPR benchmark spends most of its time in
// (docs/cpr.md, "Speed").
//
// usage: bench_block_preconditioner --model model.vtu --landmarks landmarks.json --scenario S.yaml
//        [--time T] [--json out.json]
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/krylov_reuse_solver.h"
#include "mechanics/solver/linear_solver.h"
#include "simulation/solve_case.h"
#include "solve_case_args.h"
#include "sparse_block.h"

using namespace pneuma;
using namespace pneuma::mechanics;
using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Clock = std::chrono::steady_clock;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  const auto args = bench::parse_solve_case_args(argc, argv, {"--time"}, "bench_block_preconditioner --model M --landmarks L --scenario S [--time T] [--json F]");
  if (!args) return 2;
  const std::string json_out = args->json_out;
  const double at_time = args->extra.count("--time") ? std::stod(args->extra.at("--time")) : -1;
  try {
    auto input = simulation::read_solve_case(args->model, args->landmarks, args->scenario);
    const simulation::Scenario& sc = input.scenario;
    MechanicsProblem pb(std::move(input.built.fe));
    MechanicsState s = pb.initial_state();
    const MechanicsState rest = s;
    // the first step of the scenario (or one at --time) from the rest state: its loads in the
    // residual, the tangent at rest
    const double dt = std::min(sc.time.initial_step, sc.time.max_step);
    const StepTime when(at_time >= 0 ? at_time : dt, dt, &rest);
    pb.impose_supports(s, when.t);
    Eigen::VectorXd R(pb.unknowns());
    Sparse K;
    pb.assemble(s, when, R, &K);
    const int n = pb.unknowns();
    std::vector<int> u_index(static_cast<std::size_t>(n), -1), p_index(static_cast<std::size_t>(n), -1), u_of, p_of;
    for (int i = 0; i < n; ++i) {
      if (pb.is_displacement()[static_cast<std::size_t>(i)]) u_index[static_cast<std::size_t>(i)] = static_cast<int>(u_of.size()), u_of.push_back(i);
      else p_index[static_cast<std::size_t>(i)] = static_cast<int>(p_of.size()), p_of.push_back(i);
    }
    const int nu = static_cast<int>(u_of.size()), np = static_cast<int>(p_of.size());
    const Sparse A = bench::sparse_block(K, u_index, nu, u_index, nu), B_up = bench::sparse_block(K, u_index, nu, p_index, np),
                 B_pu = bench::sparse_block(K, p_index, np, u_index, nu), C = bench::sparse_block(K, p_index, np, p_index, np);
    Eigen::VectorXd d_inv = A.diagonal().cwiseInverse();
    const Sparse S = Sparse(C - B_pu * d_inv.asDiagonal() * B_up);
    std::cerr << fmt::format("{} unknowns: {} displacement, {} other; S has {} nonzeros\n", n, nu, np, S.nonZeros());
    nlohmann::json out = {{"unknowns", n}, {"displacement_unknowns", nu}, {"other_unknowns", np}, {"time_s", when.t}};

    auto t0 = Clock::now();
    Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower> chol_a;
    chol_a.compute(A);
    out["cholesky_a_s"] = since(t0);
    if (chol_a.info() != Eigen::Success) throw std::runtime_error("the displacement block is not positive definite here");
    t0 = Clock::now();
    Eigen::UmfPackLU<Sparse> lu_s;
    lu_s.compute(S);
    out["lu_schur_s"] = since(t0);
    if (lu_s.info() != Eigen::Success) throw std::runtime_error("the approximate Schur complement is singular");
    t0 = Clock::now();
    auto whole = make_linear_solver(sc.linear, false);
    whole->factorise(K);
    out["lu_whole_s"] = since(t0);

    const Eigen::VectorXd b = R.norm() > 0 ? Eigen::VectorXd(-R) : Eigen::VectorXd::Ones(n);
    {  // what one application of each factor costs
      const Eigen::VectorXd ones_u = Eigen::VectorXd::Ones(nu), ones_p = Eigen::VectorXd::Ones(np);
      t0 = Clock::now();
      for (int r = 0; r < 5; ++r) (void)Eigen::VectorXd(chol_a.solve(ones_u));
      out["cholesky_a_solve_s"] = since(t0) / 5;
      t0 = Clock::now();
      for (int r = 0; r < 5; ++r) (void)Eigen::VectorXd(lu_s.solve(ones_p));
      out["lu_schur_solve_s"] = since(t0) / 5;
      t0 = Clock::now();
      for (int r = 0; r < 5; ++r) (void)whole->solve(b);
      out["lu_whole_solve_s"] = since(t0) / 5;
      std::cerr << fmt::format("one solve: Cholesky of A {:.3f} s, LU of S {:.3f} s, LU of the whole {:.3f} s\n", out["cholesky_a_solve_s"].get<double>(),
                               out["lu_schur_solve_s"].get<double>(), out["lu_whole_solve_s"].get<double>());
    }
    auto split = [&](const Eigen::VectorXd& r, Eigen::VectorXd& ru, Eigen::VectorXd& rp) {
      ru.resize(nu), rp.resize(np);
      for (int i = 0; i < nu; ++i) ru(i) = r(u_of[static_cast<std::size_t>(i)]);
      for (int i = 0; i < np; ++i) rp(i) = r(p_of[static_cast<std::size_t>(i)]);
    };
    auto join = [&](const Eigen::VectorXd& yu, const Eigen::VectorXd& yp) {
      Eigen::VectorXd y(n);
      for (int i = 0; i < nu; ++i) y(u_of[static_cast<std::size_t>(i)]) = yu(i);
      for (int i = 0; i < np; ++i) y(p_of[static_cast<std::size_t>(i)]) = yp(i);
      return y;
    };
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)> triangular = [&](const Eigen::VectorXd& r) {
      Eigen::VectorXd ru, rp;
      split(r, ru, rp);
      const Eigen::VectorXd yu = chol_a.solve(ru);
      const Eigen::VectorXd yp = lu_s.solve(Eigen::VectorXd(rp - B_pu * yu));
      return join(yu, yp);
    };
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)> diagonal = [&](const Eigen::VectorXd& r) {
      Eigen::VectorXd ru, rp;
      split(r, ru, rp);
      return join(chol_a.solve(ru), lu_s.solve(rp));
    };
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)> lu = [&](const Eigen::VectorXd& r) { return whole->solve(r); };
    for (const auto& [name, pre] : {std::pair{"block_triangular", &triangular}, std::pair{"block_diagonal", &diagonal}, std::pair{"whole_lu", &lu}})
      for (const double tol : {1e-4, 1e-8}) {
        Eigen::VectorXd x;
        bool converged = false;
        t0 = Clock::now();
        const int its = gmres(K, b, *pre, tol, 300, x, converged);
        const double t = since(t0);
        const double rel = (b - K * x).norm() / b.norm();
        const std::string key = fmt::format("{}_{:.0e}", name, tol);
        out[key] = {{"iterations", its}, {"converged", converged}, {"time_s", t}, {"relative_residual", rel}};
        std::cerr << fmt::format("{:18s} to {:.0e}: {:3d} iterations{}, {:.2f} s ({:.3f} s each), |b - Kx|/|b| {:.2e}\n", name, tol, its,
                                 converged ? "" : " (not converged)", t, its ? t / its : 0.0, rel);
      }
    std::cerr << fmt::format("factorisations: Cholesky of A {:.2f} s, LU of S {:.2f} s, LU of the whole {:.2f} s\n", out["cholesky_a_s"].get<double>(),
                             out["lu_schur_s"].get<double>(), out["lu_whole_s"].get<double>());
    if (!json_out.empty()) std::ofstream(json_out) << out.dump(1) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "bench_block_preconditioner: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

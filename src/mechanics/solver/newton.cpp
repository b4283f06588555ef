#include "mechanics/solver/newton.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>

#include <Eigen/Geometry>
#include <fmt/format.h>

namespace pneuma::mechanics {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double displacement_norm(const MechanicsProblem& pb, const Eigen::VectorXd& x) {
  double s = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (pb.is_displacement()[static_cast<std::size_t>(i)]) s += x(i) * x(i);
  return std::sqrt(s);
}
// the node whose displacement x moves furthest, and by how much
std::pair<int, double> largest_move(const MechanicsProblem& pb, const Eigen::VectorXd& x) {
  std::pair<int, double> best{-1, 0.0};
  const int nodes = static_cast<int>(pb.model().points.size());
  for (int n = 0; n < nodes; ++n) {
    double s = 0;
    for (int c = 0; c < 3; ++c)
      if (const int i = pb.displacement_unknown(n, c); i >= 0) s += x(i) * x(i);
    if (s > best.second) best = {n, s};
  }
  best.second = std::sqrt(best.second);
  return best;
}
}  // namespace

double forcing_term(const NewtonSettings& cfg, int it, double residual_u, double residual_p, double previous_residual, double previous_eta,
                    double u_target, double p_target) {
  double eta = cfg.forcing_max;
  if (it > 1 && previous_residual > 0) {
    const double ratio = residual_u / previous_residual;
    eta = cfg.forcing_gamma * ratio * ratio;
    const double kept = cfg.forcing_gamma * previous_eta * previous_eta;
    if (kept > 0.1) eta = std::max(eta, kept);
  }
  // what is left to reach the convergence test: no need to solve beyond half of it
  double still_to_go = residual_u > 0 ? u_target / residual_u : 1;
  if (residual_p > 0 && p_target > 0) still_to_go = std::min(still_to_go, p_target / residual_p);
  eta = std::max(eta, 0.5 * still_to_go);
  return std::min(eta, cfg.forcing_max);
}

NewtonResult newton_solve(const MechanicsProblem& pb, MechanicsState& s, const StepTime& when, LinearSolver& solver, const NewtonSettings& cfg,
                          NewtonTimes& times, const std::function<void(const NewtonIteration&)>& on_iteration) {
  NewtonResult result;
  const int n = pb.unknowns();
  Eigen::VectorXd R(n), R_trial(n);
  SparseMatrix K;
  const double p_tol = pb.has_pressure() ? cfg.volume_tol * pb.mixed_volume() / std::sqrt(static_cast<double>(pb.pressure_nodes())) : 0;
  pb.impose_supports(s, when.t);  // the prescribed displacements of this time; the free unknowns follow
  const MechanicsState start = s;
  double r0 = 0, e0 = 0;
  double previous_residual = 0, eta = 0;  // |R_u| at the start of the last iteration; its forcing term
  bool reuse = false;  // solve this iteration with the factorised tangent of the last
  AssemblyReport trial;  // the residual at the line search's last (accepted) point
  for (int it = 1; it <= cfg.max_iterations; ++it) {
    auto t0 = Clock::now();
    AssemblyReport rep;
    if (reuse) {  // no tangent wanted, and the residual here is the one the line search ended on
      R.swap(R_trial);
      rep = trial;
    } else {
      rep = pb.assemble(s, when, R, &K);
      times.assembly_s += since(t0);
    }
    if (!rep.valid) {
      result.failure = fmt::format("element {} inverted or gave a non-finite value", rep.first_bad_element);
      result.bad_element = rep.first_bad_element;
      return result;
    }
    if (it == 1) result.first_residual = r0 = rep.residual_u_norm;
    if (!reuse && !solver.factorise(K)) {
      const std::string why = solver.failure_reason();
      result.failure = fmt::format("the tangent matrix could not be factorised ({}): {}", solver.name(),
                                   why.empty() ? "a mechanism (too few supports?) or an unstable material state" : why);
      return result;
    }
    if (cfg.forcing_max > 0) {
      eta = forcing_term(cfg, it, rep.residual_u_norm, rep.residual_p_norm, previous_residual, eta, std::max(cfg.residual_tol * r0, cfg.force_floor), p_tol);
      solver.set_forcing(eta);
    }
    previous_residual = rep.residual_u_norm;
    Eigen::VectorXd dx = solver.solve(-R);
    const int linear_iterations = solver.last_iterations();
    if (!dx.allFinite()) {
      const std::string why = solver.failure_reason();
      result.failure = why.empty() ? "the linear solve gave non-finite values" : "the linear solve failed: " + why;
      return result;
    }
    const double g0 = dx.dot(R);  // < 0 for a descent direction
    if (it == 1) e0 = std::max(std::abs(g0), 1e-300);
    // line search
    double step = 1;
    for (int ls = 0;; ++ls) {
      MechanicsState x = s;
      pb.apply(x, dx, step);
      t0 = Clock::now();
      trial = pb.assemble(x, when, R_trial, nullptr);
      times.assembly_s += since(t0);
      if (!trial.valid) {
        if (step <= cfg.min_step) break;
        step = std::max(cfg.min_step, step / 2);
        continue;
      }
      const double g = dx.dot(R_trial);
      // accept: no search wanted, enough tries, the directional residual fell enough, or the
      // full step already lowers the residual (near convergence g is round-off and says nothing)
      const bool full_step_helps = ls == 0 && trial.residual_u_norm < rep.residual_u_norm && trial.residual_p_norm <= std::max(rep.residual_p_norm, p_tol);
      if (!cfg.line_search || ls >= cfg.line_search_max || std::abs(g) <= cfg.line_search_ratio * std::abs(g0) || full_step_helps || step <= cfg.min_step) break;
      // secant on g(s) = dx . R(s): zero of the line through (0, g0) and (step, g)
      const double next = g0 * step / (g0 - g);
      step = std::clamp(std::isfinite(next) && next > 0 ? next : step / 2, cfg.min_step, 1.0);
    }
    if (!trial.valid) {
      result.failure = fmt::format("element {} inverts along the Newton direction, even at step {}", trial.first_bad_element, cfg.min_step);
      result.bad_element = trial.first_bad_element;
      return result;
    }
    pb.apply(s, dx, step);
    NewtonIteration rec;
    rec.iteration = it;
    rec.residual_u = trial.residual_u_norm;
    rec.residual_p = trial.residual_p_norm;
    rec.increment = step * displacement_norm(pb, dx);
    rec.energy = std::abs(step * dx.dot(R_trial));
    rec.step = step;
    rec.fresh_tangent = !reuse;
    rec.linear_iterations = linear_iterations;
    std::tie(rec.largest_move_node, rec.largest_move) = largest_move(pb, dx);
    rec.largest_move *= step;
    result.iterations.push_back(rec);
    if (on_iteration) on_iteration(rec);
    const double u_step = (s.u - start.u).norm();
    const bool residual_ok = rec.residual_u <= std::max(cfg.residual_tol * r0, cfg.force_floor) && rec.residual_p <= std::max(p_tol, 1e-300);
    const bool increment_ok = rec.increment <= std::max(cfg.increment_tol * u_step, cfg.displacement_floor);
    const bool energy_ok = rec.energy <= cfg.energy_tol * e0;
    if (residual_ok && (increment_ok || energy_ok)) {
      result.converged = true;
      return result;
    }
    if (!std::isfinite(rec.residual_u) || rec.residual_u > 1e12 * std::max(r0, cfg.force_floor)) {
      result.failure = "the residual diverged";
      return result;
    }
    const bool p_contracts = rec.residual_p <= std::max(0.25 * rep.residual_p_norm, p_tol);
    if (reuse)
      reuse = step == 1 && rec.residual_u <= 0.25 * rep.residual_u_norm && p_contracts;
    else
      reuse = cfg.reuse_tangent_below > 0 && step == 1 && rec.residual_u <= cfg.reuse_tangent_below * r0 &&
              rec.residual_u <= 0.1 * rep.residual_u_norm && p_contracts;
    // a step that is going nowhere is cut back early rather than after max_iterations: each
    // iteration is a factorisation
    const int back = cfg.stagnation_window;
    if (back > 0 && it > back + 2 && rec.residual_u > 0.5 * result.iterations[result.iterations.size() - 1 - static_cast<std::size_t>(back)].residual_u) {
      result.failure = fmt::format("the residual stagnates ({:.3g} N after {} iterations, {:.3g} N {} iterations before)", rec.residual_u, it,
                                   result.iterations[result.iterations.size() - 1 - static_cast<std::size_t>(back)].residual_u, back);
      return result;
    }
  }
  result.failure = fmt::format("no convergence in {} iterations (last force residual {:.3g} N, first {:.3g} N)", cfg.max_iterations,
                               result.iterations.empty() ? 0.0 : result.iterations.back().residual_u, r0);
  return result;
}

}  // namespace pneuma::mechanics

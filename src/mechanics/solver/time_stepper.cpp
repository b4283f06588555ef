#include "mechanics/solver/time_stepper.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace pneuma::mechanics {

namespace {

// The force residual (displacement rows) at state s, the supports moved to time t: what the
// loads, activation and prescribed displacements ask of a step of length h from s, with the
// flow the step brings.
Eigen::VectorXd step_drive(const MechanicsProblem& pb, const MechanicsState& s, double t, double h) {
  MechanicsState x = s;
  pb.impose_supports(x, t);
  Eigen::VectorXd R(pb.unknowns());
  pb.assemble(x, StepTime(t, h, &s), R, nullptr);
  for (Eigen::Index i = 0; i < R.size(); ++i)
    if (!pb.is_displacement()[static_cast<std::size_t>(i)]) R(i) = 0;
  return R;
}

}  // namespace

double predictor_ratio(const Eigen::VectorXd& drive, const Eigen::VectorXd& previous, double time_ratio, double scale) {
  const double floor = 1e-3 * scale;
  if (previous.size() != drive.size() || !(previous.norm() > floor) || !(drive.norm() > floor)) return time_ratio;
  const double k = drive.dot(previous) / previous.squaredNorm();
  return std::isfinite(k) ? std::clamp(k, -2.0, 2.0) : time_ratio;
}

SolveRun run_time_steps(const MechanicsProblem& pb, MechanicsState& state, LinearSolver& solver, const TimeSettings& cfg,
                        const NewtonSettings& newton, const StepCallbacks& cb) {
  SolveRun run;
  std::vector<double> stops = cfg.output_times;
  stops.push_back(cfg.end_time);
  std::sort(stops.begin(), stops.end());
  stops.erase(std::remove_if(stops.begin(), stops.end(), [&](double x) { return !(x > 0) || x > cfg.end_time; }), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
  double t = 0, dt = std::min(cfg.initial_step, cfg.max_step);
  std::size_t next_stop = 0;
  int step = 0, cutbacks = 0;
  const double eps = 1e-12 * std::max(1.0, cfg.end_time);
  // the last two converged states, for the predictor
  MechanicsState previous;
  double previous_h = 0;
  Eigen::VectorXd drive, previous_drive;  // this step's and the last converged step's drive (step_drive)
  double drive_scale = 0;          // the largest drive so far, N
  double force_scale = 0;  // the largest first force residual of a step so far, N
  bool plain_retry = false;
  while (next_stop < stops.size()) {
    const double target = stops[next_stop];
    const double h = std::min(dt, target - t);
    const bool hits_stop = h >= target - t - eps;
    MechanicsState trial = state;
    // Predictor: the path extrapolated linearly from the last step (quasi-static ramps are
    // smooth), so Newton starts near the answer; if that start fails, the same step is tried
    // again from the converged state before any cut-back.
    const bool extrapolated = cfg.extrapolate && previous_h > 0 && !plain_retry;
    // what drives this step: the force residual the step's new time brings at the converged
    // state (loads, activation, prescribed motion, flow), against the last step's; a plain
    // retry is the same step from the same state, so it keeps the drive of its first try
    if (cfg.extrapolate && !plain_retry) drive = step_drive(pb, state, t + h, h);
    if (extrapolated) {
      const double k = predictor_ratio(drive, previous_drive, h / previous_h, drive_scale);
      trial.u += k * (state.u - previous.u);
      trial.p += k * (state.p - previous.p);
      if (trial.circuit.size() == previous.circuit.size()) trial.circuit += k * (state.circuit - previous.circuit);
    }
    // A step over which (almost) nothing changes starts at a residual near rounding, which its
    // own relative tolerance cannot get under: the force floor is at least the rounding level of
    // the forces this run has carried (their largest first residual), not a fixed 1e-10 N.
    NewtonSettings step_newton = newton;
    step_newton.force_floor = std::max(newton.force_floor, newton.rounding_floor * force_scale);
    const NewtonResult nr = newton_solve(pb, trial, StepTime(t + h, h, &state), solver, step_newton, run.newton_times, [&](const NewtonIteration& it) {
      if (cb.iteration) cb.iteration(t + h, h, it);
    });
    if (std::isfinite(nr.first_residual)) force_scale = std::max(force_scale, nr.first_residual);
    if (!nr.converged && extrapolated) {
      plain_retry = true;
      continue;
    }
    plain_retry = false;
    if (!nr.converged) {
      ++cutbacks;
      if (cb.cutback) cb.cutback(t + h, h, nr.failure);
      if (cutbacks > cfg.max_cutbacks || h / 2 < cfg.min_step) {
        run.failure = fmt::format("gave up at t = {:.6g} s (step {:.3g} s) after {} cut-backs in a row: {}", t + h, h, cutbacks - 1, nr.failure);
        run.bad_element = nr.bad_element;
        run.failed_iterate = std::move(trial);
        run.last_converged_time = t;
        return run;
      }
      dt = h / 2;
      continue;
    }
    previous = std::move(state);
    previous_h = h;
    if (cfg.extrapolate) {
      drive_scale = std::max(drive_scale, drive.norm());
      previous_drive.swap(drive);
    }
    state = std::move(trial);
    t = hits_stop ? target : t + h;
    StepRecord rec{++step, t, h, static_cast<int>(nr.iterations.size()), cutbacks, nr.iterations};
    run.steps.push_back(rec);
    run.last_converged_time = t;
    if (hits_stop) ++next_stop;
    if (cb.converged) cb.converged(rec, state, hits_stop);
    cutbacks = 0;
    // easy: judged by the factorisations, not by the cheap iterations on a reused tangent
    const auto factorised = std::count_if(nr.iterations.begin(), nr.iterations.end(), [](const NewtonIteration& i) { return i.fresh_tangent; });
    if (factorised <= cfg.easy_iterations) dt = std::min(cfg.max_step, std::max(dt, h) * cfg.growth);
    else dt = std::max(dt, h);
  }
  run.completed = true;
  return run;
}

}  // namespace pneuma::mechanics

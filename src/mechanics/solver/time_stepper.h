#pragma once
// Quasi-static load/time stepping: from t = 0 to end_time in steps that hit every output time
// exactly; a step that fails (no convergence, an inverted element, a singular tangent) is
// retried from the last converged state with half the step, up to max_cutbacks times in a
// row; after easy steps (few iterations) the step grows again. Giving up leaves the state at
// the last converged step and says where and why.
#include <functional>
#include <string>
#include <vector>

#include "mechanics/solver/newton.h"

namespace pneuma::mechanics {

struct TimeSettings {
  double end_time = 1;
  double initial_step = 0.1;
  double min_step = 1e-5;
  double max_step = 1;
  int max_cutbacks = 8;
  double growth = 1.5;
  int easy_iterations = 6;     // grow the step after a step that took at most this many factorisations
  // start each step from the path extrapolated from the last step, by predictor_ratio of its
  // increment
  bool extrapolate = true;
  std::vector<double> output_times;  // besides end_time; sorted
};

struct StepRecord {
  int step = 0;
  double time = 0, dt = 0;
  int iterations = 0, cutbacks = 0;
  std::vector<NewtonIteration> newton;
};

struct SolveRun {
  bool completed = false;
  double last_converged_time = 0;
  std::string failure;  // where and why, when not completed
  int bad_element = -1; // the element that inverted or went non-finite, if that was why
  MechanicsState failed_iterate;  // the last Newton iterate of the step that failed: where it went wrong
  std::vector<StepRecord> steps;
  NewtonTimes newton_times;
};

struct StepCallbacks {
  std::function<void(const StepRecord&, const MechanicsState&, bool output_time)> converged;  // after each converged step
  std::function<void(double time, double dt, const NewtonIteration&)> iteration;
  std::function<void(double time, double dt, const std::string& why)> cutback;
};

// The predictor's ratio: how far along the last step's increment a step starts. Its drive is
// the force residual (displacement rows) its new time brings at the converged state, the
// supports moved (what loads, activation, prescribed motion and flow ask of it); the ratio is
// its projection on the last step's drive: +1 on a steady ramp, -1 where the load turns back
// (the last step undone: for an elastic body the answer itself), 0 where it stops, clamped to
// [-2, 2]. Where either drive is below 1e-3 of `scale` (the largest drive of the run so far:
// a held load, the flow relaxing) it is time_ratio, the ratio of the step lengths, as when
// the time drives the path. Before the drive the ratio was always time_ratio, which at the
// turn of the CPR compression started Newton on further compression (17 iterations where
// it now takes 8; docs/solve.md).
double predictor_ratio(const Eigen::VectorXd& drive, const Eigen::VectorXd& previous, double time_ratio, double scale);

SolveRun run_time_steps(const MechanicsProblem& problem, MechanicsState& state, LinearSolver& solver, const TimeSettings& time,
                        const NewtonSettings& newton, const StepCallbacks& callbacks);

}  // namespace pneuma::mechanics

#pragma once
// What the verification tests share around a solve: symmetry supports on the coordinate
// planes and a run in equal steps of the load curve's time [0, 1].
#include <cmath>
#include <string>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/time_stepper.h"

namespace pneuma::test {

// Each node on the plane x_axis = 0 held in that component only.
inline void add_symmetry_supports(mechanics::FeModel& m) {
  for (int axis = 0; axis < 3; ++axis) {
    mechanics::FixedSupport s;
    s.name = "symmetry_" + std::to_string(axis);
    for (std::size_t v = 0; v < m.points.size(); ++v)
      if (std::abs(m.points[v](axis)) < 1e-9) s.nodes.push_back(static_cast<int>(v));
    s.components = {axis == 0, axis == 1, axis == 2};
    m.supports.push_back(s);
  }
}

inline mechanics::SolveRun solve_in_steps(const mechanics::MechanicsProblem& pb, mechanics::MechanicsState& s, int steps, double residual_tol) {
  using namespace mechanics;
  auto solver = make_linear_solver(LinearSolverKind::Automatic, pb.symmetric() && !pb.has_pressure());
  TimeSettings time;
  time.end_time = 1;
  time.initial_step = 1.0 / steps;
  time.max_step = 1.0 / steps;
  NewtonSettings newton;
  newton.residual_tol = residual_tol;
  return run_time_steps(pb, s, *solver, time, newton, {});
}

}  // namespace pneuma::test

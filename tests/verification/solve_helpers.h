#pragma once
// What the verification tests share around a solve: symmetry supports on the coordinate
// planes and a run in equal steps of the load curve's time [0, 1].
#include <cmath>
#include <array>
#include <string>
#include <vector>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/time_stepper.h"

namespace pneuma::test {

// One law everywhere on a mesh, no supports or loads yet.
inline mechanics::FeModel single_law_model(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 4>>& tets,
                                           const mechanics::ElementLaw& law, const std::string& name = "body") {
  mechanics::FeModel m;
  m.points = points;
  m.tets = tets;
  m.laws = {law};
  m.law_names = {name};
  m.law_of.assign(tets.size(), 0);
  return m;
}

// The compressible neo-Hookean law with the small-strain moduli of (E, nu): linear elastic
// under a small enough load.
inline mechanics::ElementLaw linear_elastic_law(double E, double nu) {
  mechanics::ElementLaw law;
  law.neo_hookean = {E / (2 * (1 + nu)), E * nu / ((1 + nu) * (1 - 2 * nu))};
  return law;
}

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

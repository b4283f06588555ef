#pragma once
// Newton-Raphson with line search for one load/time step of a MechanicsProblem.
// Converged when all three hold (Bathe's three norms, as FEBio uses them):
//   residual:  |R_u| <= max(residual_tol * |R_u| at the first iteration, force_floor)
//              and |R_p| <= volume_tol * (volume of the mixed elements) / sqrt(pressure nodes)
//   increment: |du| <= increment_tol * |u step so far|  (or below displacement_floor)
//   energy:    |dx . R| <= energy_tol * |dx . R| at the first iteration
// Line search (Bonet & Wood): along dx, the step s in [min_step, 1] where dx . R(s) has fallen
// to line_search_ratio of dx . R(0), by secant updates; also halves the step while an element
// inverts.
// Terminal tangent reuse: once a full Newton step has brought |R_u| below reuse_tangent_below
// of the first residual while contracting it at least tenfold, the iterate is in Newton's
// quadratic zone, where the tangent hardly changes any more; the next iterations solve with
// the factorised tangent (a residual assembly and two triangular solves instead of a tangent
// assembly and a factorisation) for as long as each one still cuts the residual fourfold.
// The convergence test is the same, so the answer is the same to the tolerances.
#include <functional>
#include <string>
#include <vector>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/linear_solver.h"

namespace pneuma::mechanics {

struct NewtonSettings {
  int max_iterations = 25;
  double residual_tol = 1e-6;
  double force_floor = 1e-10;       // N: a step with (almost) no load change still converges
  // the time stepper raises force_floor to this fraction of the largest first residual of the
  // run so far: the rounding level of the forces the model carries (time_stepper.cpp)
  double rounding_floor = 1e-9;
  double volume_tol = 1e-8;         // relative to the mixed volume
  double increment_tol = 1e-6;
  double displacement_floor = 1e-9; // mm
  double energy_tol = 1e-10;
  bool line_search = true;
  int line_search_max = 5;
  double line_search_ratio = 0.8;
  double min_step = 0.1;
  // give up on the step when |R_u| has not halved over this many iterations (0: never)
  int stagnation_window = 4;
  double reuse_tangent_below = 1e-3;  // of the first |R_u| (0: a fresh tangent every iteration)
  // Inexact Newton (Eisenstat & Walker 1996, their choice 2, with Kelley's safeguard against
  // over-solving): an iterative linear solver may stop each solve at the forcing term
  //   eta_1 = forcing_max,  eta_k = forcing_gamma (|R_k| / |R_k-1|)^2,
  // no smaller than forcing_gamma eta_k-1^2 while that exceeds 0.1 (a sudden drop of the ratio
  // is not trusted at once), no smaller than half the residual still to go, 0.5 target / |R_k|
  // (the last iteration needs no more), and at most forcing_max. Far from the answer a rough
  // direction does as well as an exact one; near it eta falls with the residual, so Newton stays
  // superlinear. The convergence test is unchanged. 0: every solve to the solver's tolerance.
  double forcing_max = 0.1;
  double forcing_gamma = 0.9;
};

struct NewtonIteration {
  int iteration = 0;
  double residual_u = 0, residual_p = 0, increment = 0, energy = 0, step = 1;
  bool fresh_tangent = true;  // false: solved with the last iteration's factorised tangent
  int linear_iterations = 0;  // GMRES iterations of its linear solve (0: a direct solve)
  int largest_move_node = -1;  // the node the iteration moved furthest (where a stalled step's soft mode lives)
  double largest_move = 0;     // mm
};

struct NewtonTimes {
  double assembly_s = 0;
};

struct NewtonResult {
  bool converged = false;
  std::string failure;  // why not, when not
  int bad_element = -1;
  double first_residual = 0;  // |R_u| at the start of the step, N
  std::vector<NewtonIteration> iterations;
};

// The forcing term of iteration `it` (1 first) whose start has force residual |R_u| =
// residual_u and pressure residual |R_p| = residual_p, the last iteration having started at
// previous_residual with forcing term previous_eta; u_target and p_target are the
// convergence test's residuals (NewtonSettings::forcing_max says the rules).
double forcing_term(const NewtonSettings& settings, int it, double residual_u, double residual_p, double previous_residual, double previous_eta,
                    double u_target, double p_target);

NewtonResult newton_solve(const MechanicsProblem& problem, MechanicsState& state, const StepTime& when, LinearSolver& solver,
                          const NewtonSettings& settings, NewtonTimes& times,
                          const std::function<void(const NewtonIteration&)>& on_iteration = {});

}  // namespace pneuma::mechanics

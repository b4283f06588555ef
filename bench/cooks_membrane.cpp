// Cook's membrane (tests/verification/cooks_membrane_model.h), mixed P1-P1, on a fixed mesh:
// the wall time of the whole solve, repeated; and the same model as an FEBio deck, to run side
// by side (`febio4 -i cooks_membrane.feb`; FEBio's muscle matrix differs, docs/solve.md).
//
// usage: bench_cooks_membrane [--n 32] [--repeats 3] [--json out.json] [--febio deck.feb]
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cooks_membrane_model.h"
#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/time_stepper.h"
#include "simulation/febio_export.h"

using namespace pneuma;
using namespace pneuma::mechanics;

int main(int argc, char** argv) {
  int n = 32, repeats = 3;
  std::string json_out, febio_out;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--n") n = std::stoi(v);
    else if (k == "--repeats") repeats = std::stoi(v);
    else if (k == "--json") json_out = v;
    else if (k == "--febio") febio_out = v;
    else {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  TimeSettings time;
  time.initial_step = 0.25;
  time.max_step = 0.25;
  NewtonSettings newton;
  std::vector<double> wall;
  double tip = 0;
  int unknowns = 0, iterations = 0;
  for (int r = 0; r < repeats; ++r) {
    auto c = test::cooks_membrane(n, Volumetric::Mixed);
    const auto t0 = std::chrono::steady_clock::now();
    MechanicsProblem pb(std::move(c.model));
    MechanicsState s = pb.initial_state();
    auto solver = make_linear_solver(LinearSolverKind::Automatic, !pb.has_pressure());
    const SolveRun run = run_time_steps(pb, s, *solver, time, newton, {});
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!run.completed) {
      std::cerr << "bench_cooks_membrane: the solve failed: " << run.failure << "\n";
      return 1;
    }
    tip = s.u(3 * c.tip_node + 1);
    unknowns = pb.unknowns();
    iterations = 0;
    for (const auto& st : run.steps) iterations += st.iterations;
  }
  std::sort(wall.begin(), wall.end());
  const double median = wall[wall.size() / 2];
  std::cout << fmt::format("Cook's membrane {0} x {0} (mixed P1-P1): {1} unknowns, {2} Newton iterations, tip {3:.4f} mm, median {4:.3f} s of {5}\n", n,
                           unknowns, iterations, tip, median, repeats);
  if (!febio_out.empty()) {
    const auto deck = simulation::export_febio(test::cooks_membrane(n, Volumetric::Mixed).model, time, newton, fmt::format("Cook's membrane {0} x {0}", n));
    std::ofstream(febio_out) << deck.xml;
  }
  if (!json_out.empty())
    std::ofstream(json_out) << nlohmann::json{{"name", "cooks_membrane"}, {"n", n}, {"unknowns", unknowns}, {"iterations", iterations}, {"tip_mm", tip},
                                              {"median_s", median}, {"runs_s", wall}}
                                   .dump(1)
                            << "\n";
  return 0;
}

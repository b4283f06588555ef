// pneuma-export-febio: see stages/export_febio/spec.cpp and docs/solve.md.
#include "catalog.h"
#include "core/atomic_output.h"
#include "core/log.h"
#include "io/stage_cli.h"
#include "simulation/febio_export.h"
#include "simulation/solve_case.h"

using namespace pneuma;

namespace {

void run(StageContext& ctx) {
  const simulation::SolveCase input = simulation::read_solve_case(ctx.input("model"), ctx.input("landmarks"), ctx.input("scenario"));
  const simulation::Scenario& sc = input.scenario;
  const simulation::BuiltModel& built = input.built;
  for (const auto& n : built.notes) log::info("{}", n);
  const simulation::FebioDeck deck = simulation::export_febio(built.fe, sc.time, sc.newton, sc.name.empty() ? "Pneuma scenario" : sc.name);
  for (const auto& a : deck.approximations) log::warn("FEBio differs: {}", a);
  write_file_atomic(ctx.output("febio"), deck.xml);
  log::info("{} nodes, {} elements, {} materials", built.fe.points.size(), built.fe.tets.size(), deck.materials);
}

}  // namespace

int main(int argc, char** argv) { return run_stage(export_febio_stage_spec(), argc, argv, run); }

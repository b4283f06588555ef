// pneuma-export-febio: see stages/export_febio/spec.cpp and docs/solve.md.
#include <nlohmann/json.hpp>

#include "catalog.h"
#include "core/atomic_output.h"
#include "core/log.h"
#include "io/json_file.h"
#include "io/stage_cli.h"
#include "io/vtk_mesh_io.h"
#include "io/yaml_reader.h"
#include "simulation/febio_export.h"
#include "simulation/model_builder.h"
#include "simulation/scenario.h"

using namespace pneuma;

namespace {

void run(StageContext& ctx) {
  const YamlDocument doc = YamlDocument::load_file(ctx.input("scenario"));
  const simulation::Scenario sc = simulation::read_scenario(doc);
  io::CellFields fields;
  const meshing::TetMesh mesh = io::read_mesh_vtu(ctx.input("model"), &fields);
  const nlohmann::json landmarks = io::read_json_file(ctx.input("landmarks"));
  const simulation::BuiltModel built = simulation::build_model(mesh, fields, landmarks, sc, ctx.input("landmarks").string());
  for (const auto& n : built.notes) log::info("{}", n);
  const simulation::FebioDeck deck = simulation::export_febio(built.fe, sc.time, sc.newton, sc.name.empty() ? "Pneuma scenario" : sc.name);
  for (const auto& a : deck.approximations) log::warn("FEBio differs: {}", a);
  write_file_atomic(ctx.output("febio"), deck.xml);
  log::info("{} nodes, {} elements, {} materials", built.fe.points.size(), built.fe.tets.size(), deck.materials);
}

}  // namespace

int main(int argc, char** argv) { return run_stage(export_febio_stage_spec(), argc, argv, run); }

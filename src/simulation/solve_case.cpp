#include "simulation/solve_case.h"

#include "anatomy/landmarks_file.h"
#include "io/vtk_mesh_io.h"
#include "io/yaml_reader.h"

namespace pneuma::simulation {

SolveCase read_solve_case(const std::filesystem::path& model, const std::filesystem::path& landmarks, const std::filesystem::path& scenario) {
  SolveCase c;
  c.scenario = read_scenario(YamlDocument::load_file(scenario));
  io::CellFields fields;
  const meshing::TetMesh mesh = io::read_mesh_vtu(model, &fields);
  c.built = build_model(mesh, fields, read_landmarks(landmarks, mesh.points.size()), c.scenario, landmarks.string());
  return c;
}

}  // namespace pneuma::simulation

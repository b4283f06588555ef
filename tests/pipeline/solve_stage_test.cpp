// pneuma-solve as users run it, on a small model written here (a rib-like bone bar under a
// block of external intercostal muscle): outputs, determinism, and the errors a scenario or a
// model can produce. The thorax runs are in solve_phantom_test.cpp (label slow).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "anatomy/label_schema.h"
#include "io/vtk_mesh_io.h"
#include "test_support.h"
#include "../verification/structured_mesh.h"

namespace fs = std::filesystem;
using namespace pneuma;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace {

// 4 x 2 x 2 cells over 20 x 10 x 10 mm: the lower half bone (rib 5 left), the upper half the
// external intercostal of interspace 5 with fibres along x; landmarks: the x = 0 face (support),
// point_a at the far top corner.
void write_model(const fs::path& dir) {
  const auto grid = test::structured_mesh(4, 2, 2, [](const Eigen::Vector3d& u) { return Eigen::Vector3d(20 * u.x(), 10 * u.y(), 10 * u.z()); });
  meshing::TetMesh m;
  m.points = grid.points;
  m.tets = grid.tets;
  io::CellFields f;
  std::vector<int> group, side, interspace, fragment;
  std::vector<Eigen::Vector3d> fibre;
  std::vector<double> gamma;
  for (const auto& t : grid.tets) {
    double z = 0;
    for (int v : t) z += grid.unit[static_cast<std::size_t>(v)].z() / 4;
    const bool muscle = z > 0.5;
    m.tet_label.push_back(muscle ? schema::external_intercostal(1, 5) : schema::rib(1, 5));
    group.push_back(muscle ? 1 : 0);
    side.push_back(muscle ? 1 : 0);
    interspace.push_back(muscle ? 5 : 0);
    fragment.push_back(muscle ? 4 : 0);
    fibre.push_back(muscle ? Eigen::Vector3d(1, 0, 0) : Eigen::Vector3d(0, 0, 0));
    gamma.push_back(muscle ? 0.8 : 0.0);
  }
  f.ints = {{"group", group}, {"side", side}, {"interspace", interspace}, {"fragment", fragment}};
  f.vectors = {{"fibre", fibre}};
  f.scalars = {{"gamma_external_intercostal", gamma}};
  io::write_mesh_vtu(m, dir / "model.vtu", f);
  nlohmann::json lm;
  lm["fixed_end"] = grid.nodes_on(0, 0);
  lm["point_a"] = {{"node", grid.node(4, 2, 2)}, {"position", {20, 10, 10}}};
  lm["missing"] = nlohmann::json::array({{{"landmark", "sternal_loading"}, {"why", "no sternum in this model"}}});
  test::write_text(dir / "landmarks.json", lm.dump());
}

const char* kScenario = R"(pneuma_scenario: 1
name: bar and muscle
materials:
  bone: {law: neo_hookean, mu: 5.18, lambda: 10.05}
  intercostal_muscle: {law: hill_muscle}
supports:
  - {set: fixed_end}
muscles:
  - {name: external, groups: [external_intercostal], gamma: map, alpha: [[0, 0], [1, 1]]}
time: {end: 1, step: 0.25}
outputs: {times: [0.5], probes: [point_a]}
)";

ProcessResult solve(const TempDir& dir, const std::string& scenario_text, const std::string& out = "out") {
  test::write_text(dir / "scenario.yaml", scenario_text);
  return test::run_bin("pneuma-solve", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--scenario", "scenario.yaml", "--results", out + "/results",
                                        "--probes", out + "/probes.csv", "--log", out + "/solver_log.json"},
                       dir.path());
}

ProcessResult solve_with_pictures(const TempDir& dir, const std::string& scenario_text) {
  test::write_text(dir / "scenario.yaml", scenario_text);
  return test::run_bin("pneuma-solve", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--scenario", "scenario.yaml", "--results", "out/results",
                                        "--probes", "out/probes.csv", "--log", "out/solver_log.json", "--pictures", "out/pictures"},
                       dir.path());
}

// the .vtu of the last time in a results.pvd
fs::path last_step(const fs::path& results) {
  const std::string pvd = test::read_text(results / "results.pvd");
  const auto at = pvd.rfind("file=\"");
  EXPECT_NE(at, std::string::npos) << pvd;
  return results / pvd.substr(at + 6, pvd.find('"', at + 6) - at - 6);
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(SolveStage, RunsAScenarioAndWritesItsOutputs) {
  TempDir dir;
  write_model(dir.path());
  const ProcessResult r = solve(dir, kScenario);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("iteration"), std::string::npos) << "progress per iteration";
  const fs::path out = dir / "out";
  const std::string pvd = test::read_text(out / "results" / "results.pvd");
  EXPECT_NE(pvd.find("timestep=\"0.5\""), std::string::npos);
  EXPECT_NE(pvd.find("timestep=\"1\""), std::string::npos);
  // probes: a header, t = 0 and every converged step; the muscle shortens along x, bending the bar
  std::ifstream csv(out / "probes.csv");
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,step,point_a_ux_mm,point_a_uy_mm,point_a_uz_mm");
  int rows = 0;
  while (std::getline(csv, line)) last = line, ++rows;
  EXPECT_GE(rows, 4);
  const double ux = std::stod(last.substr(last.find(',', last.find(',') + 1) + 1));
  EXPECT_LT(ux, -0.01) << "the contracting fibres pull the free end towards the support: " << last;
  const auto log = nlohmann::json::parse(test::read_text(out / "solver_log.json"));
  EXPECT_TRUE(log["completed"].get<bool>());
  EXPECT_GT(log["time_split_s"]["factorisation"].get<double>(), 0);
  EXPECT_EQ(log["linear_solver"], "umfpack");
  // each step's wall time: increasing, and within the run's total
  double wall = 0;
  for (const auto& step : log["steps"]) {
    EXPECT_GE(step["wall_s"].get<double>(), wall) << step.dump();
    wall = step["wall_s"].get<double>();
  }
  EXPECT_GT(wall, 0);
  EXPECT_LE(wall, log["time_split_s"]["total"].get<double>());
  const auto vtu = io::read_mesh_vtu(last_step(out / "results"));
  EXPECT_EQ(vtu.tets.size(), 16u * 6u);
  EXPECT_EQ(test::read_text(out / "probes.csv").find("nan"), std::string::npos);
}

TEST(SolveStage, SameInputsGiveTheSameBytes) {
  TempDir dir;
  write_model(dir.path());
  ASSERT_EQ(solve(dir, kScenario, "a").exit_code, 0);
  ASSERT_EQ(solve(dir, kScenario, "b").exit_code, 0);
  EXPECT_EQ(test::read_text(dir / "a" / "probes.csv"), test::read_text(dir / "b" / "probes.csv"));
  const std::string a = test::read_text(last_step(dir / "a" / "results"));
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, test::read_text(last_step(dir / "b" / "results")));
}

TEST(SolveStage, ScenarioErrorsNameTheLine) {
  TempDir dir;
  write_model(dir.path());
  ProcessResult r = solve(dir, replaced(kScenario, "time: {end: 1, step: 0.25}", "time: {end: 1, stepp: 0.25}"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scenario.yaml:10:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stepp"), std::string::npos) << r.output;
  r = solve(dir, replaced(kScenario, "mu: 5.18", "mu: -5.18"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("materials.bone.mu"), std::string::npos) << r.output;
  r = solve(dir, replaced(kScenario, "mu: 5.18", "mu: .nan"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = solve(dir, replaced(kScenario, "gamma: map", "gamma: 1.5"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("gamma must be in 0..1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "probes.csv")) << "nothing written";
}

TEST(SolveStage, ModelErrorsNameTheSet) {
  TempDir dir;
  write_model(dir.path());
  ProcessResult r = solve(dir, replaced(kScenario, "{set: fixed_end}", "{set: fixed_vertebral}"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no landmark set 'fixed_vertebral'"), std::string::npos) << r.output;
  r = solve(dir, replaced(kScenario, "{set: fixed_end}", "{set: sternal_loading}"));
  EXPECT_NE(r.output.find("missing from this model: no sternum"), std::string::npos) << r.output;
  r = solve(dir, replaced(kScenario, "probes: [point_a]", "probes: [rib_left_5_lateral]"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("rib_left_5_lateral"), std::string::npos) << r.output;
  // without its support the model floats: named, not a singular-matrix failure
  r = solve(dir, replaced(kScenario, "supports:\n  - {set: fixed_end}\n", ""));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("attached to no support"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rib_left_5"), std::string::npos) << r.output;
}

// An activation far beyond physiological (T0 = 300 MPa) cannot be followed: the stage stops
// with the cut-back report, keeps the last converged state, writes no NaN, exits non-zero and
// says what to change.
TEST(SolveStage, NonConvergenceKeepsTheLastConvergedState) {
  TempDir dir;
  write_model(dir.path());
  std::string sc = replaced(kScenario, "intercostal_muscle: {law: hill_muscle}", "intercostal_muscle: {law: hill_muscle, T0: 300}");
  sc = replaced(sc, "time: {end: 1, step: 0.25}", "time: {end: 1, step: 0.25, max_cutbacks: 3}");
  const ProcessResult r = solve(dir, sc);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cut-backs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("last converged state"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("time.step"), std::string::npos) << "says what to change: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "probes.csv")) << "a failed solve commits no output";
  const fs::path failed = dir / "out" / "results.failed";
  ASSERT_TRUE(fs::exists(failed / "results.pvd")) << r.output;
  const std::string probes = test::read_text(failed / "probes.csv");
  EXPECT_EQ(probes.find("nan"), std::string::npos) << probes;
  EXPECT_FALSE(nlohmann::json::parse(test::read_text(failed / "solver_log.json"))["completed"].get<bool>());
}

namespace {

// 4 x 2 x 2 cells over 20 x 10 x 10 mm: the lower half bone, the upper half the left lung;
// landmarks: the x = 0 face (support), the top faces (a load), and the lung's nodes on the
// x = 20 face as its airway opening.
void write_lung_model(const fs::path& dir) {
  const auto grid = test::structured_mesh(4, 2, 2, [](const Eigen::Vector3d& u) { return Eigen::Vector3d(20 * u.x(), 10 * u.y(), 10 * u.z()); });
  meshing::TetMesh m;
  m.points = grid.points;
  m.tets = grid.tets;
  for (const auto& t : grid.tets) {
    double z = 0;
    for (int v : t) z += grid.unit[static_cast<std::size_t>(v)].z() / 4;
    m.tet_label.push_back(z > 0.5 ? schema::kLungLeft : schema::rib(1, 5));
  }
  io::write_mesh_vtu(m, dir / "model.vtu");
  nlohmann::json lm;
  lm["fixed_end"] = grid.nodes_on(0, 0);
  lm["top"] = grid.faces_on(2, 1);
  std::vector<int> opening;
  for (int v : grid.nodes_on(0, 1))
    if (grid.unit[static_cast<std::size_t>(v)].z() >= 0.5) opening.push_back(v);
  lm["airway_opening_left"] = {{"nodes", opening}};
  std::vector<int> bone_end;
  for (int v : grid.nodes_on(0, 1))
    if (grid.unit[static_cast<std::size_t>(v)].z() < 0.5) bone_end.push_back(v);
  lm["bone_end"] = bone_end;
  lm["missing"] = nlohmann::json::array();
  test::write_text(dir / "landmarks.json", lm.dump());
}

const char* kLungScenario = R"(pneuma_scenario: 1
name: lung block
materials:
  bone: {law: neo_hookean, mu: 5.18, lambda: 10.05}
  lung: {law: porous_neo_hookean, mu: 0.01, lambda: 0.01, permeability: 100}
supports:
  - {set: fixed_end}
loads:
  - {type: pressure, set: top, kpa: 1, curve: [[0, 0], [0.5, 1], [1, 1]]}
airways:
  - {set: airway_opening_left, schedule: [[0, open]]}
time: {end: 1, step: 0.125, max_step: 0.125}
)";

}  // namespace

// A porous lung block squeezed from above breathes out through its airway opening: the
// breathing columns of probes.csv, air-mass conservation (the lung's volume change is the air
// that went through the opening), and the lung's own pressure field in the results.
TEST(SolveStage, PorousLungBreathesOutThroughItsAirway) {
  TempDir dir;
  write_lung_model(dir.path());
  const ProcessResult r = solve_with_pictures(dir, kLungScenario);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(dir / "out" / "probes.csv");
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,step,lung_volume_change_mL,air_in_mL,alveolar_pressure_cmH2O,pleural_pressure_cmH2O,pleural_volume_change_percent");
  while (std::getline(csv, line)) last = line;
  std::vector<double> v;
  std::stringstream row(last);
  for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 7u) << last;
  EXPECT_LT(v[2], -1e-3) << "the squeezed lung lost volume: " << last;
  EXPECT_NEAR(v[3], v[2], 1e-6 * std::abs(v[2]) + 1e-9) << "the air out is the volume lost: " << last;
  io::CellFields cells;
  const auto vtu = io::read_mesh_vtu(last_step(dir / "out" / "results"), &cells);
  EXPECT_EQ(vtu.tets.size(), 16u * 6u);
  EXPECT_NE(test::read_text(last_step(dir / "out" / "results")).find("pressure_lung"), std::string::npos);
  for (const char* png : {"breathing_volumes.png", "breathing_pressures.png"}) EXPECT_GT(fs::file_size(dir / "out" / "pictures" / png), 1000u) << png;
}

TEST(SolveStage, AirwayErrorsNameTheLineOrTheSet) {
  TempDir dir;
  write_lung_model(dir.path());
  ProcessResult r = solve(dir, replaced(kLungScenario, "[[0, open]]", "[[0, shut]]"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scenario.yaml:11:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("open or occluded"), std::string::npos) << r.output;
  r = solve(dir, replaced(kLungScenario, "[[0, open]]", "[[1, open], [0.5, occluded]]"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("times must increase"), std::string::npos) << r.output;
  r = solve(dir, replaced(kLungScenario, "{set: airway_opening_left,", "{set: bone_end,"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("airway 'bone_end'"), std::string::npos) << r.output;
  r = solve(dir, replaced(kLungScenario, "permeability: 100", "permeability: -1"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("materials.lung.permeability"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "probes.csv")) << "nothing written";
}

namespace {

// The lung block's model with the upper half the heart instead, its nodes on the x = 20 face
// the heart's outlet.
void write_heart_model(const fs::path& dir) {
  write_lung_model(dir);
  meshing::TetMesh m = io::read_mesh_vtu(dir / "model.vtu");
  for (auto& l : m.tet_label)
    if (l == schema::kLungLeft) l = schema::kHeart;
  io::write_mesh_vtu(m, dir / "model.vtu");
  nlohmann::json lm = nlohmann::json::parse(test::read_text(dir / "landmarks.json"));
  lm["heart_outlet"] = lm["airway_opening_left"];
  lm.erase("airway_opening_left");
  test::write_text(dir / "landmarks.json", lm.dump());
}

const char* kHeartScenario = R"(pneuma_scenario: 1
name: heart block
materials:
  bone: {law: neo_hookean, mu: 5.18, lambda: 10.05}
  heart: {law: porous_neo_hookean, mu: 0.21, lambda: 0.32, permeability: 1.0e9}
supports:
  - {set: fixed_end}
loads:
  - {type: pressure, set: top, kpa: 2, curve: [[0, 0], [0.3, 1], [0.6, 0]]}
circulation:
  - {name: afterload, set: heart_outlet, R1: 10, R2: 160, C: 0.016}
  - {name: preload, set: heart_outlet, R1: 3.466, R2: 12, C: 0.016}
time: {end: 1, step: 0.05, max_step: 0.05}
)";

}  // namespace

// A porous heart block squeezed from above and released pumps blood into its two Windkessels
// and takes it back: the circulation columns of probes.csv, coupled conservation (the heart's
// volume change is minus the volume that went into the circuits) at every step, and the charts.
TEST(SolveStage, SqueezedHeartPumpsIntoItsCircuitsAndConservesTheBlood) {
  TempDir dir;
  write_heart_model(dir.path());
  const ProcessResult r = solve_with_pictures(dir, kHeartScenario);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(dir / "out" / "probes.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "time_s,step,heart_volume_change_mL,heart_pressure_mmHg,afterload_flow_mL_s,afterload_volume_mL,afterload_compliance_pressure_mmHg,"
            "preload_flow_mL_s,preload_volume_mL,preload_compliance_pressure_mmHg");
  double least = 0, worst = 0, peak_pressure = 0;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 10u) << line;
    ++rows;
    least = std::min(least, v[2]);
    peak_pressure = std::max(peak_pressure, v[3]);
    worst = std::max(worst, std::abs(v[2] + v[5] + v[8]));
  }
  EXPECT_EQ(rows, 21);
  EXPECT_LT(least, -1e-3) << "the squeezed heart lost blood";
  EXPECT_GT(peak_pressure, 0) << "and its pressure rose";
  EXPECT_LT(worst, 1e-6 * std::abs(least)) << "the blood that left is in the circuits";
  for (const char* png : {"circulation_volumes.png", "circulation_pressures.png"}) EXPECT_GT(fs::file_size(dir / "out" / "pictures" / png), 1000u) << png;
  // The deformed pictures show the squeeze at its peak (the load's at 0.3 s, the porous heart
  // lagging a little), not the released end state.
  int deformed = 0;
  for (const auto& e : fs::directory_iterator(dir / "out" / "pictures")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("deformed_t", 0) != 0) continue;
    ++deformed;
    const double t = std::stod(name.substr(10, name.find('s', 10) - 10));
    EXPECT_GE(t, 0.3) << name;
    EXPECT_LE(t, 0.4) << name;
  }
  EXPECT_EQ(deformed, 2) << "front and left";
}

TEST(SolveStage, CirculationErrorsNameTheCircuit) {
  TempDir dir;
  write_heart_model(dir.path());
  ProcessResult r = solve(dir, replaced(kHeartScenario, "law: porous_neo_hookean, mu: 0.21, lambda: 0.32, permeability: 1.0e9", "law: neo_hookean, mu: 0.21, lambda: 0.32"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("circulation 'afterload': tissue 'heart' is not porous"), std::string::npos) << r.output;
  r = solve(dir, replaced(kHeartScenario, "set: heart_outlet, R1: 10", "set: bone_end, R1: 10"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("circulation 'afterload': none of the nodes of 'bone_end' is on the heart"), std::string::npos) << r.output;
  r = solve(dir, replaced(kHeartScenario, "R2: 160", "R2: -160"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scenario.yaml:11:54: circulation[0].R2 (Pa s/ml) must be > 0"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "probes.csv")) << "nothing written";
}

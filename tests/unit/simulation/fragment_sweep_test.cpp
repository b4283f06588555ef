// The fragment sweep's table: runs read from the solve stage's probes.csv by their folder
// name, the last converged row taken, cranial (z) displacements normalised by the layer's
// largest sternum displacement; bad inputs named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "simulation/fragment_sweep.h"
#include "test_support.h"

using namespace pneuma;
namespace fs = std::filesystem;

namespace {

fs::path write_run(const fs::path& root, const std::string& folder, double sternum_z, double rib_z) {
  fs::create_directories(root / folder);
  const fs::path f = root / folder / "probes.csv";
  std::ofstream(f) << "time_s,step,point_a_ux_mm,point_a_uy_mm,point_a_uz_mm,rib_left_5_lateral_ux_mm,rib_left_5_lateral_uy_mm,rib_left_5_lateral_uz_mm\n"
                   << "0,0,0,0,0,0,0,0\n"
                   << "1,3,0.1,0.2," << sternum_z << ",0,0," << rib_z << "\n";
  return f;
}

}  // namespace

TEST(FragmentSweep, NormalisesByTheLargestSternumDisplacementOfEachLayer) {
  const test::TempDir tmp;
  std::vector<simulation::SweepRun> runs;
  runs.push_back(simulation::read_sweep_run(write_run(tmp.path(), "external_f1", 0.1, 0.3)));
  runs.push_back(simulation::read_sweep_run(write_run(tmp.path(), "external_f2", -0.4, 0.2)));
  runs.push_back(simulation::read_sweep_run(write_run(tmp.path(), "internal_f1", -0.2, -0.1)));
  EXPECT_EQ(runs[1].layer, "external");
  EXPECT_EQ(runs[1].fragment, 2);
  EXPECT_DOUBLE_EQ(runs[1].cranial_mm.at("point_a"), -0.4) << "the last row, the z column";
  const auto rows = simulation::sweep_table(runs, "point_a");
  ASSERT_EQ(rows.size(), 6u);
  auto find = [&](const std::string& layer, int f, const std::string& probe) {
    for (const auto& r : rows)
      if (r.layer == layer && r.fragment == f && r.probe == probe) return r.normalised;
    ADD_FAILURE() << layer << " " << f << " " << probe;
    return 0.0;
  };
  EXPECT_DOUBLE_EQ(find("external", 1, "point_a"), 0.25);
  EXPECT_DOUBLE_EQ(find("external", 2, "point_a"), -1.0);
  EXPECT_DOUBLE_EQ(find("external", 1, "rib_left_5_lateral"), 0.75);
  EXPECT_DOUBLE_EQ(find("internal", 1, "rib_left_5_lateral"), -0.5) << "each layer its own scale";
  const std::string csv = simulation::sweep_csv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "layer,fragment,probe,cranial_mm,normalised");
}

TEST(FragmentSweep, BadInputsAreNamed) {
  const test::TempDir tmp;
  const fs::path f = write_run(tmp.path(), "external_f1", 0.1, 0.2);
  fs::create_directories(tmp.path() / "somewhere");
  fs::copy_file(f, tmp.path() / "somewhere" / "probes.csv");
  EXPECT_THROW(simulation::read_sweep_run(tmp.path() / "somewhere" / "probes.csv"), InputError);
  std::ofstream(tmp.path() / "external_f1" / "probes.csv") << "time_s,step,point_a_uz_mm\n1,2,nan\n";
  try {
    simulation::read_sweep_run(f);
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("probes.csv:2: column point_a_uz_mm"), std::string::npos) << e.what();
  }
  std::vector<simulation::SweepRun> twice(2);
  twice[0] = {"external", 1, {{"point_a", 1.0}}};
  twice[1] = twice[0];
  EXPECT_THROW(simulation::sweep_table(twice, "point_a"), InputError);
  EXPECT_THROW(simulation::sweep_table({{"external", 1, {{"rib", 1.0}}}}, "point_a"), InputError);
}

// The CPR study's table and comparisons (simulation/cpr_study.h) on probes.csv fixtures whose
// peaks are known, and its errors on files that are not a CPR solve's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "simulation/cpr_study.h"

using namespace pneuma;
namespace fs = std::filesystem;

namespace {

class CprStudy : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pneuma_cpr_study_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // a run whose heart loses `ejected` mL at t = 0.3 s and gets `back` mL above its rest volume
  // at 0.6 s, the pleural pressure peaking at `pleural` cmH2O, the circuits taking what the heart loses
  fs::path run(const std::string& schedule, double ejected, double back, double pleural) {
    fs::create_directories(dir_ / schedule);
    const fs::path f = dir_ / schedule / "probes.csv";
    std::ofstream o(f);
    o << "time_s,step,point_a_ux_mm,point_a_uy_mm,point_a_uz_mm,lung_volume_change_mL,air_in_mL,alveolar_pressure_cmH2O,pleural_pressure_cmH2O,"
         "pleural_volume_change_percent,heart_volume_change_mL,heart_pressure_mmHg,afterload_flow_mL_s,afterload_volume_mL,"
         "afterload_compliance_pressure_mmHg,preload_flow_mL_s,preload_volume_mL,preload_compliance_pressure_mmHg\n";
    o << "0,0,0,0,0,0,0,0,-3.68,0,0,0,0,0,0,0,0,0\n";
    o << "0.3,1,0,40,0,-50,-50,1," << pleural << ",0," << -ejected << ",12,0," << 0.75 * ejected << ",3,0," << 0.25 * ejected << ",1\n";
    o << "0.6,2,0,2,0,-10,-10,0," << pleural / 3 << ",0," << back << ",-4,0," << -0.75 * back << ",1,0," << -0.25 * back << ",0.5\n";
    return f;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(CprStudy, SummarisesEachScheduleAndAnswersTheThesisComparisons) {
  std::vector<simulation::CprSummary> rows;
  const std::vector<std::tuple<std::string, double, double, double>> runs = {
      {"open", 20, 0, 2}, {"occluded", 30, 0, 5}, {"open_occluded", 20, 8, 2}, {"occluded_open", 30, 0, 5}, {"occluded_open_occluded_open", 30, 10, 5}};
  for (const auto& [name, ejected, back, pleural] : runs) rows.push_back(simulation::summarise_cpr_run(simulation::read_cpr_run(run(name, ejected, back, pleural)), "point_a"));
  const auto& open = rows[0];
  EXPECT_EQ(open.schedule, "open");
  EXPECT_DOUBLE_EQ(open.sternum_peak_mm, 40);
  EXPECT_DOUBLE_EQ(open.heart_volume_min_mL, -20);
  EXPECT_DOUBLE_EQ(open.heart_volume_swing_mL, 20);
  EXPECT_DOUBLE_EQ(open.pleural_pressure_max_cmH2O, 2);
  EXPECT_DOUBLE_EQ(open.lung_volume_min_mL, -50);
  EXPECT_DOUBLE_EQ(open.into_circuit_end_mL.at("afterload"), 0);
  EXPECT_EQ(open.into_circuit_end_mL.size(), 2u);
  EXPECT_NEAR(open.conservation_error_mL, 0, 1e-12) << "the fixture's circuits take exactly what the heart loses";
  EXPECT_DOUBLE_EQ(rows[4].heart_volume_swing_mL, 40);
  const auto c = simulation::cpr_comparisons(rows);
  ASSERT_EQ(c.size(), 3u);
  for (const auto& x : c) EXPECT_EQ(x["result"], "as in the thesis") << x.dump();
  const std::string csv = simulation::cpr_summary_csv(rows);
  EXPECT_NE(csv.find("occluded_open_occluded_open,40,-30,10,40,"), std::string::npos) << csv;

  rows.pop_back();  // without the four-phase run its comparison cannot be made
  EXPECT_EQ(simulation::cpr_comparisons(rows)[2]["result"], "runs missing");
  std::swap(rows[0], rows[1]);
  rows[0].schedule = "open", rows[1].schedule = "occluded";  // the open run now has the larger swing
  EXPECT_EQ(simulation::cpr_comparisons(rows)[1]["result"], "not as in the thesis");
}

TEST_F(CprStudy, AProbesFileWithoutTheCirculationIsRefusedByName) {
  fs::create_directories(dir_ / "open");
  const fs::path f = dir_ / "open" / "probes.csv";
  std::ofstream(f) << "time_s,step,point_a_uy_mm\n0,0,0\n0.3,1,40\n";
  try {
    simulation::read_cpr_run(f);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("probes.csv: no column heart_volume_change_mL"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "time_s,heart_volume_change_mL,heart_pressure_mmHg\n0,0,0\n0.3,x,1\n";
  try {
    simulation::read_cpr_run(f);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("probes.csv:3: column 'heart_volume_change_mL' is not a number"), std::string::npos) << e.what();
  }
}

// The CPR keys of a scenario (thesis §5.1): the Windkessel circuits in the solver's units, the
// built-in airway schedules and their switch times, and the errors for bad values with the line.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "io/yaml_reader.h"
#include "simulation/scenario.h"

using namespace pneuma;

namespace {

simulation::Scenario parse(const std::string& text) { return simulation::read_scenario(YamlDocument::load_string(text, "cpr.yaml")); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const std::string kHead = "pneuma_scenario: 1\nmaterials:\n  heart: {law: porous_neo_hookean, mu: 0.21, lambda: 0.32, permeability: 1.0e10}\n";

}  // namespace

TEST(ScenarioCpr, CircuitsReachTheSolverInMpaAndMm) {
  const auto sc = parse(kHead + "circulation:\n  - {name: afterload, set: heart_outlet, R1: 10, R2: 160, C: 0.016}\n"
                                "  - {name: preload, set: heart_outlet, tissue: heart, R1: 3.466, R2: 12, C: 0.016}\n");
  ASSERT_EQ(sc.circulation.size(), 2u);
  const auto& a = sc.circulation[0];
  EXPECT_EQ(a.name, "afterload");
  EXPECT_EQ(a.tissue, "heart");
  // 1 Pa s/ml = 1e-6 MPa s / 1e3 mm^3; 1 ml/Pa = 1e3 mm^3 / 1e-6 MPa
  EXPECT_DOUBLE_EQ(a.circuit.r1, 10e-9);
  EXPECT_DOUBLE_EQ(a.circuit.r2, 160e-9);
  EXPECT_DOUBLE_EQ(a.circuit.compliance, 0.016e9);
  EXPECT_DOUBLE_EQ(sc.circulation[1].circuit.r1, 3.466e-9);
  // the afterload's time constant R2 C, 2.56 s, is unit-free
  EXPECT_NEAR(a.circuit.r2 * a.circuit.compliance, 2.56, 1e-12);
}

TEST(ScenarioCpr, BuiltInAirwaySchedulesSwitchAtTheCompressionsPhases) {
  using S = std::vector<std::pair<double, bool>>;
  EXPECT_EQ(simulation::cpr_airway_schedule("open", 0.3, 0.15), (S{{0, true}}));
  EXPECT_EQ(simulation::cpr_airway_schedule("occluded", 0.3, 0.15), (S{{0, false}}));
  EXPECT_EQ(simulation::cpr_airway_schedule("open_occluded", 0.3, 0.15), (S{{0, true}, {0.3, false}}));
  EXPECT_EQ(simulation::cpr_airway_schedule("occluded_open", 0.3, 0.15), (S{{0, false}, {0.3, true}}));
  const S four = simulation::cpr_airway_schedule("occluded_open_occluded_open", 0.3, 0.15);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_DOUBLE_EQ(four[2].first, 0.45);
  EXPECT_DOUBLE_EQ(four[3].first, 0.75);
  EXPECT_EQ(simulation::cpr_airway_schedule_names().size(), 5u);
  for (const auto& n : simulation::cpr_airway_schedule_names()) EXPECT_NO_THROW(simulation::cpr_airway_schedule(n, 0.3, 0.1)) << n;

  const auto sc = parse(kHead + "airways:\n  - {set: airway_opening_left, schedule: occluded_open}\n"
                                "  - {set: airway_opening_right, schedule: {cpr: occluded_open_occluded_open, compression: 0.25, hold: 0.1}}\n");
  EXPECT_EQ(sc.airways[0].schedule, (S{{0, false}, {0.3, true}}));
  EXPECT_DOUBLE_EQ(sc.airways[1].schedule[3].first, 0.6);
}

TEST(ScenarioCpr, BadCircuitsAndSchedulesNameTheLineAndTheChoices) {
  const std::string zero = error_of(kHead + "circulation:\n  - {name: afterload, set: heart_outlet, R1: 10, R2: 0, C: 0.016}\n");
  EXPECT_NE(zero.find("cpr.yaml:5"), std::string::npos) << zero;
  EXPECT_NE(zero.find("circulation[0].R2"), std::string::npos) << zero;
  const std::string missing = error_of(kHead + "circulation:\n  - {name: afterload, set: heart_outlet, R1: 10, R2: 160}\n");
  EXPECT_NE(missing.find("C"), std::string::npos) << missing;
  const std::string twice = error_of(kHead + "circulation:\n  - {name: a, set: s, R1: 1, R2: 1, C: 1}\n  - {name: a, set: s, R1: 1, R2: 1, C: 1}\n");
  EXPECT_NE(twice.find("given twice"), std::string::npos) << twice;
  const std::string unknown = error_of(kHead + "circulation:\n  - {name: a, set: s, R1: 1, R2: 1, C: 1, L: 2}\n");
  EXPECT_NE(unknown.find("L"), std::string::npos) << unknown;
  const std::string schedule = error_of(kHead + "airways:\n  - {set: airway_opening_left, schedule: closed_open}\n");
  EXPECT_NE(schedule.find("cpr.yaml:5"), std::string::npos) << schedule;
  EXPECT_NE(schedule.find("'closed_open' is not a built-in schedule (open, occluded, open_occluded"), std::string::npos) << schedule;
}

TEST(ScenarioCpr, SeveralCompressionsInARowAsACurveAndARepeatedSchedule) {
  const auto sc = parse(kHead + "loads:\n  - {type: force, set: sternal_loading, newton: [0, 400, 0], curve: {compressions: 3, compression: 0.3, hold: 0.1, release: 0.3, period: 1}}\n"
                                "airways:\n  - {set: airway_opening_left, schedule: {cpr: occluded_open, compression: 0.3, cycles: 3, period: 1}}\n");
  const auto& c = sc.loads[0].curve;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(c(k + 0.0), 0, 1e-12) << k;
    EXPECT_NEAR(c(k + 0.15), 0.5, 1e-12) << k;
    EXPECT_NEAR(c(k + 0.35), 1, 1e-12) << k;
    EXPECT_NEAR(c(k + 0.55), 0.5, 1e-12) << k;
    EXPECT_NEAR(c(k + 0.85), 0, 1e-12) << k;
  }
  const auto& s = sc.airways[0].schedule;
  ASSERT_EQ(s.size(), 6u);
  EXPECT_DOUBLE_EQ(s[4].first, 2.0);
  EXPECT_DOUBLE_EQ(s[5].first, 2.3);
  simulation::AirwaySpec a = sc.airways[0];
  mechanics::FluidOutlet o;
  o.schedule = a.schedule;
  EXPECT_FALSE(o.is_open(1.2)) << "occluded while the second compression goes down";
  EXPECT_TRUE(o.is_open(1.5)) << "open while it is released";
  const std::string short_period = error_of(kHead + "loads:\n  - {type: force, set: s, newton: [0, 1, 0], curve: {compressions: 2, period: 0.4}}\n");
  EXPECT_NE(short_period.find("period (0.4 s) is shorter than a compression, its hold and its release (0.6 s)"), std::string::npos) << short_period;
  const std::string no_period = error_of(kHead + "airways:\n  - {set: a, schedule: {cpr: open, cycles: 2}}\n");
  EXPECT_NE(no_period.find("give the period"), std::string::npos) << no_period;
}

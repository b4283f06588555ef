// pneuma-report from fixture metrics: every section present, each check marked against its
// band, charts and pictures inline (one self-contained file), report.json; bad input refused.
#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace {

ProcessResult run(const TempDir& dir, std::vector<std::string> args) { return pneuma::test::run_bin("pneuma-report", std::move(args), dir.path()); }

// A breathing simulation's metrics: three frames, ribs 2-9, diaphragm, lungs and pressures.
nlohmann::json simulation_metrics() {
  nlohmann::json frames = nlohmann::json::array();
  for (int f = 0; f < 3; ++f) {
    const double s = f / 2.0;
    nlohmann::json ribs = nlohmann::json::array();
    for (const char* side : {"right", "left"})
      for (int i = 2; i <= 9; ++i)
        ribs.push_back({{"side", side}, {"index", i}, {"points", 100}, {"theta_deg", s * (2.2 - 0.05 * i)}, {"omega_deg", s * (1.5 - 0.05 * i)},
                        {"rotation_deg", s * (2.6 - 0.06 * i)}, {"fit_rms_mm", 0.01}});
    frames.push_back({{"time_s", 1.0 * f}, {"name", "step"}, {"ribs", ribs}, {"D_mm", {{"L1", 14 * s}, {"L2", 12 * s}, {"L3", 16 * s}}},
                      {"D_over_D1", f ? nlohmann::json{{"L1", 1.0}, {"L2", 12.0 / 14}, {"L3", 16.0 / 14}} : nlohmann::json{{"L1", nullptr}, {"L2", nullptr}, {"L3", nullptr}}},
                      {"mtddcd_mm", 14 * s}, {"sternum_ventral_mm", 1.2 * s}, {"mtddcd_over_sternum_ventral", f ? nlohmann::json(14.0 / 1.2) : nlohmann::json(nullptr)},
                      {"lung_volume_change_ml", 520 * s}, {"air_in_ml", 519 * s}, {"alveolar_pressure_cmH2O", f == 1 ? -1.1 : 0.0},
                      {"pleural_pressure_cmH2O", -5 - 2.6 * s}});
  }
  nlohmann::json peak = frames[2];
  peak["frame"] = 2;
  return {{"pneuma_metrics", 1}, {"name", "simulation"}, {"source", "simulation"}, {"frames", frames}, {"peak", peak}, {"notes", nlohmann::json::array()}};
}

TEST(ReportStage, BuildsEverySectionAndMarksEachCheck) {
  TempDir d;
  fs::create_directories(d / "sim");
  pneuma::test::write_text(d / "sim" / "metrics.json", simulation_metrics().dump());
  pneuma::test::write_text(d / "pairs.json", nlohmann::json{{"pneuma_metrics", 1}, {"name", "DIR-Lab case 1"}, {"source", "landmarks"}, {"frames", nlohmann::json::array()},
                                                     {"peak", nullptr},
                                                     {"landmarks", {{"pairs", {{{"file", "case1_300_T50_xyz.txt"},
                                                                                {"all", {{"count", 300}, {"mean_mm", 3.89}, {"sd_mm", 2.78}, {"max_mm", 10.9}}},
                                                                                {"apical_third", {{"mean_mm", 1.8}}}, {"basal_third", {{"mean_mm", 7.0}}}}}}}}}
                                                     .dump());
  fs::create_directories(d / "reg");
  pneuma::test::write_text(d / "reg" / "registration_report.json",
                           nlohmann::json{{"method", "demons"}, {"phases", {{{"phase", 5}, {"seconds", 20.0},
                                                                             {"error_lungs", {{"mean_mm", 1.1}, {"p95_mm", 2.5}, {"mean_true_displacement_mm", 5.5}}},
                                                                             {"error_chest_wall", {{"mean_mm", 1.6}, {"p95_mm", 3.0}, {"mean_true_displacement_mm", 5.8}}}}}}}
                               .dump());
  ProcessResult r = run(d, {"--metrics", "sim/metrics.json", "--metrics", "pairs.json", "--registration", "reg/registration_report.json", "--report", "report.html",
                            "--summary", "report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = pneuma::test::read_text(d / "report.html");
  for (const char* section : {"Motions compared", "Against the literature", "Rib rotation at peak inspiration", "Diaphragm", "Lungs",
                              "Registration against the ground truth", "Landmark displacement"})
    EXPECT_NE(html.find(section), std::string::npos) << section;
  // Charts inline (bucket, pump, whole rotation, D/D1, dome, volume, pressures), nothing linked.
  std::size_t images = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos; at = html.find("data:image/png;base64,", at + 1)) ++images;
  EXPECT_EQ(images, 7u);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  EXPECT_EQ(html.find("src=\"file"), std::string::npos);
  EXPECT_FALSE(fs::exists(d / "report.html.charts")) << "the chart scratch folder is removed";
  // Each check against its band.
  const auto summary = nlohmann::json::parse(pneuma::test::read_text(d / "report.json"));
  std::map<std::string, std::string> mark;
  for (const auto& c : summary["checks"]) mark[c["target"].get<std::string>() + "/" + c["motion"].get<std::string>()] = c["mark"];
  EXPECT_EQ(mark["dome_excursion/simulation"], "within");                  // 14 mm in 10-21
  EXPECT_EQ(mark["dome_over_sternum/simulation"], "within");               // 11.7 in 8-16
  EXPECT_EQ(mark["tidal_volume/simulation"], "within");                    // 520 mL
  EXPECT_EQ(mark["pleural_pressure_end_inspiration/simulation"], "within");  // -7.6
  EXPECT_EQ(mark["alveolar_pressure_inspiration/simulation"], "within");   // -1.1
  EXPECT_EQ(mark["rib_rotation_quiet/simulation"], "within");              // 2.27 mean
  EXPECT_EQ(mark["rib_rotation_gradient/simulation"], "within");
  EXPECT_EQ(mark["dorsal_descends_more/simulation"], "within");
  EXPECT_EQ(mark["landmark_motion_dirlab/DIR-Lab case 1"], "within");
  EXPECT_EQ(mark["registration_accuracy/registration (reg)"], "outside");  // 1.6 mm > 1.5
  EXPECT_EQ(summary["checks"].size(), 10u) << summary.dump(1);
}

// A CPR run's metrics as pneuma-measure writes them: frames at the output times, and "cpr"
// with every step's curves and their summary.
nlohmann::json cpr_metrics(const std::string& schedule, double depth) {
  nlohmann::json frames = nlohmann::json::array(), series{{"time_s", nlohmann::json::array()}, {"sternum_dorsal_mm", nlohmann::json::array()},
                                                          {"heart_volume_change_ml", nlohmann::json::array()}, {"heart_pressure_mmHg", nlohmann::json::array()},
                                                          {"pleural_pressure_cmH2O", nlohmann::json::array()}, {"lung_volume_change_ml", nlohmann::json::array()}};
  for (int k = 0; k <= 4; ++k) {
    const double t = 0.15 * k, s = k <= 2 ? k / 2.0 : (4 - k) / 2.0;
    series["time_s"].push_back(t), series["sternum_dorsal_mm"].push_back(depth * s), series["heart_volume_change_ml"].push_back(-9 * s);
    series["heart_pressure_mmHg"].push_back(30 * s), series["pleural_pressure_cmH2O"].push_back(-5 + 3 * s), series["lung_volume_change_ml"].push_back(-100 * s);
    frames.push_back({{"time_s", t}, {"name", "step"}, {"ribs", nlohmann::json::array()}, {"mtddcd_mm", 0.5 * s}, {"sternum_ventral_mm", -depth * s},
                      {"lung_volume_change_ml", -100 * s}, {"pleural_pressure_cmH2O", -5 + 3 * s}, {"heart_volume_change_ml", -9 * s}, {"heart_pressure_mmHg", 30 * s}});
  }
  nlohmann::json peak = frames[2];
  peak["frame"] = 2;
  const nlohmann::json summary{{"schedule", schedule}, {"sternal_load_peak_mm", depth}, {"sternum_peak_mm", depth / 3}, {"heart_volume_min_mL", -9}, {"heart_volume_swing_mL", 9}, {"heart_pressure_max_mmHg", 30},
                               {"pleural_pressure_min_cmH2O", -5}, {"pleural_pressure_max_cmH2O", -2}, {"lung_volume_min_mL", -100},
                               {"into_circuits_end_mL", {{"afterload", 4}, {"preload", 5}}}, {"conservation_error_mL", 1e-9}};
  return {{"pneuma_metrics", 1}, {"name", "CPR, airway " + schedule}, {"source", "simulation"}, {"frames", frames}, {"peak", peak},
          {"notes", nlohmann::json::array()}, {"cpr", {{"schedule", schedule}, {"summary", summary}, {"series", series}}}};
}

TEST(ReportStage, ShowsCprRunsTheirTargetAndTheThesisComparisons) {
  TempDir d;
  pneuma::test::write_text(d / "open.json", cpr_metrics("open", 12).dump());
  pneuma::test::write_text(d / "occluded.json", cpr_metrics("occluded", 40).dump());
  pneuma::test::write_text(d / "breathing.json", simulation_metrics().dump());
  pneuma::test::write_text(d / "cpr_study.json", nlohmann::json{{"runs", nlohmann::json::array()},
                                                                {"comparisons", {{{"claim", "the occluded airway gives a higher pleural pressure than the open one"},
                                                                                  {"source", "thesis §5.2.2 (Fig. 5-7)"}, {"result", "as in the thesis"},
                                                                                  {"detail", "peak pleural pressure: occluded -2.03 cmH2O, open -3.25 cmH2O"}},
                                                                                 {{"claim", "occluded-open-occluded-open gives the largest heart volume change"},
                                                                                  {"source", "thesis §5.2.4"}, {"result", "runs missing"}}}}}
                                                     .dump());
  ProcessResult r = run(d, {"--metrics", "open.json", "--metrics", "occluded.json", "--metrics", "breathing.json", "--cpr_study", "cpr_study.json", "--report",
                            "report.html", "--summary", "report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = pneuma::test::read_text(d / "report.html");
  for (const char* text : {"<h2>CPR</h2>", "The thesis's comparisons", "as in the thesis", "runs missing", "occluded -2.03 cmH2O", "afterload 4.00; preload 5.00",
                           "0.3 s (compression)"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
  // The breathing charts (3 rib, D/D1, dome, volume, pressures) come from the breathing motion
  // alone; the CPR section adds sternum, heart volume, heart pressure, pleural pressure and
  // lung volume over the compression.
  std::size_t images = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos; at = html.find("data:image/png;base64,", at + 1)) ++images;
  EXPECT_EQ(images, 7u + 5u);
  const auto summary = nlohmann::json::parse(pneuma::test::read_text(d / "report.json"));
  std::map<std::string, std::string> mark;
  for (const auto& c : summary["checks"]) mark[c["target"].get<std::string>() + "/" + c["motion"].get<std::string>()] = c["mark"];
  EXPECT_EQ(mark["cpr_sternum_depth/CPR, airway open"], "outside");     // 12 mm at the loading surface, band 34-50
  EXPECT_EQ(mark["cpr_sternum_depth/CPR, airway occluded"], "within");  // 40 mm (point a 13.3 mm: not the one checked)
  EXPECT_EQ(mark.count("cpr_sternum_depth/simulation"), 0u) << "a CPR target says nothing about a breath";
  EXPECT_EQ(mark.count("dome_excursion/CPR, airway open"), 0u) << "nor a breathing target about a compression";
  EXPECT_EQ(mark.count("tidal_volume/CPR, airway occluded"), 0u);
  EXPECT_EQ(mark["tidal_volume/simulation"], "within");
  // A cpr_study that is not one is refused by name.
  pneuma::test::write_text(d / "not_study.json", "{\"runs\": []}");
  r = run(d, {"--metrics", "open.json", "--cpr_study", "not_study.json", "--report", "report2.html"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("not_study.json"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "report2.html"));
}

// A solve's log with its load budget (pneuma-solve's solver_log.json, steps[].budget): the report
// shows the last step's table, each term's share of the work in, and the chart over time.
nlohmann::json solver_log_with_budget() {
  nlohmann::json steps = nlohmann::json::array();
  for (int k = 1; k <= 3; ++k) {
    const double s = k / 3.0;
    steps.push_back({{"step", k}, {"time_s", 0.5 * k}, {"iterations", 4},
                     {"budget", {{"muscle_work_mJ", {{"diaphragm", 600 * s}, {"intercostals", 100 * s}}}, {"load_work_mJ", {{"cavity abdomen", -10 * s}}},
                                 {"strain_energy_mJ", {{"diaphragm_muscle", 420 * s}, {"lung", 150 * s}, {"bone", 5 * s}}},
                                 {"pressure_work_mJ", {{"lung", 100 * s}}}, {"in_mJ", 690 * s}, {"out_mJ", 675 * s}, {"closure_mJ", 15 * s},
                                 {"reaction_N", {{"vertebra", {0, 0, 1}}}}}}});
  }
  return {{"scenario", "quiet breathing, test"}, {"completed", true}, {"steps", steps}};
}

TEST(ReportStage, ShowsEachSolvesLoadBudget) {
  TempDir d;
  pneuma::test::write_text(d / "m.json", simulation_metrics().dump());
  fs::create_directories(d / "solve");
  pneuma::test::write_text(d / "solve" / "solver_log.json", solver_log_with_budget().dump());
  ProcessResult r = run(d, {"--metrics", "m.json", "--solver_log", "solve/solver_log.json", "--report", "report.html"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = pneuma::test::read_text(d / "report.html");
  for (const char* text : {"Where the muscles' work goes (load budget)", "quiet breathing, test (t = 1.5 s)", "<td>diaphragm</td><td>600.00</td><td>87.0 %</td>",
                           "<td>diaphragm_muscle</td><td>420.00</td><td>60.9 %</td>", "<td>cavity abdomen</td><td>-10.00</td><td>-1.4 %</td>", "<td>15.00</td><td>2.2 %</td>"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
  std::size_t images = 0;
  for (std::size_t at = html.find("data:image/png;base64,"); at != std::string::npos; at = html.find("data:image/png;base64,", at + 1)) ++images;
  EXPECT_EQ(images, 7u + 1u) << "the breathing charts and the budget's";
  // A log without a budget (a solve before it existed) and a malformed one are refused by name.
  nlohmann::json old = solver_log_with_budget();
  for (auto& st : old["steps"]) st.erase("budget");
  pneuma::test::write_text(d / "old_log.json", old.dump());
  nlohmann::json bad = solver_log_with_budget();
  bad["steps"][1]["budget"]["strain_energy_mJ"]["lung"] = "a lot";
  pneuma::test::write_text(d / "bad_log.json", bad.dump());
  pneuma::test::write_text(d / "report.html", "good");
  for (const auto& [file, says] : std::vector<std::pair<std::string, std::string>>{{"old_log.json", "no load budget"}, {"bad_log.json", "steps[1].budget.strain_energy_mJ.lung is not a number"}}) {
    r = run(d, {"--metrics", "m.json", "--solver_log", file, "--report", "report.html"});
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
    EXPECT_EQ(pneuma::test::read_text(d / "report.html"), "good");
  }
}

TEST(ReportStage, RefusesBadInput) {
  TempDir d;
  pneuma::test::write_text(d / "m.json", simulation_metrics().dump());
  pneuma::test::write_text(d / "not_metrics.json", "{\"frames\": []}");
  pneuma::test::write_text(d / "bad_targets.yaml", "pneuma_targets: 1\ntargets:\n  - id: x\n    quantity: q\n    metric: no_such_metric\n    low: 1\n    source: s\n");
  pneuma::test::write_text(d / "report.html", "good");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"--metrics", "missing.json"}, "missing.json"},
      {{"--metrics", "not_metrics.json"}, "not a metrics.json"},
      {{"--metrics", "m.json", "--targets", "bad_targets.yaml"}, "bad_targets.yaml:5"},
  };
  for (const auto& c : cases) {
    auto args = c.args;
    args.insert(args.end(), {"--report", "report.html"});
    const ProcessResult r = run(d, args);
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
    EXPECT_EQ(pneuma::test::read_text(d / "report.html"), "good") << "a good output survives a failed run";
  }
}

}  // namespace

// pneuma-measure on the phantom: its prescribed rib angles, D/D1 and tidal volume recovered
// from its ground-truth displacement fields (phantom -> labels -> mesh -> fibres -> measure, as
// the pipeline runs them, at coarse settings); a simulation's results read back through
// results.pvd; landmark pairs; and bad input refused.
#include <cmath>
#include <filesystem>
#include <memory>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/vtk_mesh_io.h"
#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::TempDir;

namespace pneuma {
namespace {

ProcessResult run(const TempDir& dir, const std::string& bin, std::vector<std::string> args) { return test::run_bin(bin, std::move(args), dir.path()); }
nlohmann::json read_json(const fs::path& f) { return nlohmann::json::parse(test::read_text(f)); }

class MeasurePhantom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<TempDir>();
    // Two phases: end-expiration (the reference) and end-inspiration.
    ProcessResult r = run(*dir_, "pneuma-phantom", {"--segmentation", "seg.nii.gz", "--ct", "ct.nii.gz", "--fourdct", "4dct", "--set", "phases=2", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run(*dir_, "pneuma-labels", {"--segmentation", "seg.nii.gz", "--ct", "ct.nii.gz", "--tissue", "tissue.nii.gz", "--labels", "labels.json", "--set", "spacing=3", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run(*dir_, "pneuma-mesh", {"--tissue", "tissue.nii.gz", "--labels", "labels.json", "--mesh", "mesh.vtu", "--surfaces", "s.vtp", "--set", "size_scale=2",
                                   "--set", "enforce_gates=false", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run(*dir_, "pneuma-fibres", {"--mesh", "mesh.vtu", "--tissue", "tissue.nii.gz", "--model", "model.vtu", "--landmarks", "landmarks.json", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The 4D-CT registered to its reference phase, checked against the ground truth.
    r = run(*dir_, "pneuma-register", {"--fourdct", "4dct", "--tissue", "tissue.nii.gz", "--truth", "4dct", "--fields", "registered", "--report", "registration.json", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run(*dir_, "pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--fields", "4dct", "--tissue", "tissue.nii.gz", "--metrics", "truth.json", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run(*dir_, "pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--fields", "registered", "--fourdct", "4dct", "--tissue", "tissue.nii.gz",
                                      "--metrics", "registered.json", "-q"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::unique_ptr<TempDir> dir_;
};
std::unique_ptr<TempDir> MeasurePhantom::dir_;

TEST_F(MeasurePhantom, RecoversThePrescribedMotionFromTheGroundTruthFields) {
  const TempDir& d = *dir_;
  // The phantom's own L1-L3 and dome apex in place of the fibres stage's estimates (a few mm
  // off on this coarse mesh, where the dome's descent fades towards its attachments): this
  // checks the measurement, not the landmark placement (tests/pipeline/fibres_phantom_test.cpp does that).
  auto lm = read_json(d / "landmarks.json");
  const auto anatomy = read_json(d / "4dct" / "ground_truth.json")["anatomy"]["diaphragm"];
  lm["diaphragm"]["lines"] = anatomy["lines"];
  lm["diaphragm"]["right_dome_apex"]["position"] = anatomy["right_dome_apex"];
  test::write_text(d / "landmarks_phantom_lines.json", lm.dump());
  ProcessResult r = run(d, "pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks_phantom_lines.json", "--fields", "4dct", "--tissue", "tissue.nii.gz",
                                              "--metrics", "metrics.json", "--tables", "tables"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(d / "metrics.json");
  const auto truth = read_json(d / "4dct" / "ground_truth.json")["phases"][1];
  ASSERT_EQ(m["frames"].size(), 2u);
  const auto& peak = m["peak"];
  EXPECT_EQ(peak["frame"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(peak["time_s"].get<double>(), truth["time_s"].get<double>());
  // Rib angles: the 0.1 deg for the phantom's prescribed angles, every rib, both sides.
  ASSERT_EQ(peak["ribs"].size(), 24u);
  double worst = 0;
  for (const auto& rib : peak["ribs"]) {
    bool found = false;
    for (const auto& t : truth["ribs"])
      if (t["side"] == rib["side"] && t["index"] == rib["index"]) {
        found = true;
        worst = std::max({worst, std::abs(rib["theta_deg"].get<double>() - t["theta_deg"].get<double>()),
                          std::abs(rib["omega_deg"].get<double>() - t["omega_deg"].get<double>())});
      }
    EXPECT_TRUE(found) << rib.dump();
  }
  std::cout << "rib angles against the phantom's: largest difference " << worst << " deg\n";
  EXPECT_LT(worst, 0.1);
  // D/D1 within 0.1, the tolerance; MTDDCD within 0.5 mm.
  for (const char* line : {"L2", "L3"})
    EXPECT_NEAR(peak["D_over_D1"][line].get<double>(), truth["D_over_D1"][line].get<double>(), 0.1) << line;
  EXPECT_NEAR(peak["mtddcd_mm"].get<double>(), truth["mtddcd_mm"].get<double>(), 0.5);
  EXPECT_NEAR(peak["sternum_ventral_mm"].get<double>(), truth["sternum_ventral_mm"].get<double>(), 0.2);
  // Tidal volume from the field's Jacobian over the 3 mm lung labels: within 3 % of the exact one.
  EXPECT_NEAR(peak["lung_volume_change_ml"].get<double>(), truth["lung_volume_change_ml"].get<double>(),
              0.03 * truth["lung_volume_change_ml"].get<double>());
  // The reference phase has no motion.
  EXPECT_NEAR(m["frames"][0]["mtddcd_mm"].get<double>(), 0, 1e-9);
  for (const char* csv : {"ribs.csv", "timeline.csv"}) EXPECT_TRUE(fs::exists(d / "tables" / csv)) << csv;
  EXPECT_TRUE(fs::exists(d / "metrics.json.meta.json"));
}

TEST_F(MeasurePhantom, ReadsASimulationsResultsAndMeasuresARigidTurnOfEveryRib) {
  const TempDir& d = *dir_;
  // A results folder as the solve writes it: one .vtu a time with point `displacement`,
  // listed in results.pvd. The whole body turns 2 deg about the left-right axis through the
  // origin (ventral end up) and shifts by 1 mm: each rib must measure omega = 2, theta = 0.
  meshing::TetMesh model = io::read_mesh_vtu(d / "model.vtu");
  fs::create_directories(d / "sim");
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-2.0 * 3.14159265358979323846 / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<std::pair<double, std::string>> steps;
  for (int s = 1; s <= 2; ++s) {
    const double share = s / 2.0;
    const Eigen::Matrix3d Rs = Eigen::AngleAxisd(Eigen::AngleAxisd(R).angle() * share, Eigen::AngleAxisd(R).axis()).toRotationMatrix();
    io::PointFields pf;
    std::vector<Eigen::Vector3d> u;
    for (const auto& p : model.points) u.push_back(Rs * p - p + Eigen::Vector3d(0, 0, share));
    pf.vectors.emplace_back("displacement", u);
    const std::string name = "step_000" + std::to_string(s) + ".vtu";
    io::write_mesh_vtu(model, d / "sim" / name, {}, pf);
    steps.emplace_back(share, name);
  }
  io::write_pvd(d / "sim" / "results.pvd", steps);
  ProcessResult r = run(d, "pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--results", "sim", "--metrics", "sim.json"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(d / "sim.json");
  ASSERT_EQ(m["frames"].size(), 3u);  // the reference state, then both steps
  EXPECT_EQ(m["frames"][0]["name"], "reference");
  const auto& last = m["frames"][2];
  for (const auto& rib : last["ribs"]) {
    EXPECT_NEAR(rib["omega_deg"].get<double>(), 2.0, 1e-6) << rib.dump();
    EXPECT_NEAR(rib["theta_deg"].get<double>(), 0.0, 1e-6) << rib.dump();
  }
  EXPECT_NEAR(m["frames"][1]["ribs"][0]["omega_deg"].get<double>(), 1.0, 1e-6);
  // A rigid motion keeps the lung volume.
  EXPECT_NEAR(last["lung_volume_change_ml"].get<double>(), 0, 1e-6);
}

// A CPR solve: the results hold two output times, its probes.csv every step with the heart and
// circuit columns. The whole body is pushed dorsally (a translation), 10 mm at 0.5 s and back
// to 2 mm at 1 s: the peak frame is the peak compression, the frames carry the heart's values
// at their times, and metrics "cpr" holds every step's curves with their summary.
TEST_F(MeasurePhantom, ReadsACprSolveAndItsHeartCurves) {
  const TempDir& d = *dir_;
  const meshing::TetMesh model = io::read_mesh_vtu(d / "model.vtu");
  const fs::path run_dir = d / "cpr" / "occluded";
  fs::create_directories(run_dir / "results");
  std::vector<std::pair<double, std::string>> steps;
  for (const auto& [t, dorsal] : std::vector<std::pair<double, double>>{{0.5, 10.0}, {1.0, 2.0}}) {
    io::PointFields pf;
    pf.vectors.emplace_back("displacement", std::vector<Eigen::Vector3d>(model.points.size(), Eigen::Vector3d(0, dorsal, 0)));
    const std::string name = fmt::format("step_{:04d}.vtu", static_cast<int>(t * 4));
    io::write_mesh_vtu(model, run_dir / "results" / name, {}, pf);
    steps.emplace_back(t, name);
  }
  io::write_pvd(run_dir / "results" / "results.pvd", steps);
  const auto probes_csv = [](bool with_sternum) {
    std::string csv = std::string("time_s,step,") + (with_sternum ? "point_a_ux_mm,point_a_uy_mm,point_a_uz_mm," : "") +
                      "lung_volume_change_mL,pleural_pressure_cmH2O,heart_volume_change_mL,heart_pressure_mmHg,afterload_flow_mL_s,afterload_volume_mL,"
                      "afterload_compliance_pressure_mmHg\n";
    const double dorsal[5] = {0, 5, 10, 6, 2}, heart[5] = {0, -4, -9, -7, -6};
    for (int k = 0; k < 5; ++k)
      csv += fmt::format("{},{},{}{},{},{},{},{},{},{}\n", 0.25 * k, k, with_sternum ? fmt::format("0,{},0,", dorsal[k]) : "", 20 * heart[k], -5 + 0.3 * dorsal[k],
                         heart[k], 2 * dorsal[k], k ? (heart[k - 1] - heart[k]) / 0.25 : 0.0, -heart[k], dorsal[k]);
    return csv;
  };
  const std::string csv = probes_csv(true);
  test::write_text(run_dir / "probes.csv", csv);
  ProcessResult r = run(d, "pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--results", "cpr/occluded/results", "--probes",
                                              "cpr/occluded/probes.csv", "--metrics", "cpr.json", "--tables", "cpr_tables"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(d / "cpr.json");
  ASSERT_EQ(m["frames"].size(), 3u);  // the reference state, 0.5 s, 1 s
  EXPECT_EQ(m["peak"]["frame"].get<int>(), 1) << "the peak compression";
  EXPECT_NEAR(m["peak"]["sternum_ventral_mm"].get<double>(), -10, 1e-6);
  EXPECT_DOUBLE_EQ(m["frames"][1]["heart_volume_change_ml"].get<double>(), -9);
  EXPECT_DOUBLE_EQ(m["frames"][2]["heart_pressure_mmHg"].get<double>(), 4);
  EXPECT_DOUBLE_EQ(m["frames"][0]["heart_volume_change_ml"].get<double>(), 0);
  const auto& cpr = m["cpr"];
  EXPECT_EQ(cpr["schedule"], "occluded");
  ASSERT_EQ(cpr["series"]["time_s"].size(), 5u) << "every step, not only the output times";
  EXPECT_DOUBLE_EQ(cpr["series"]["sternum_dorsal_mm"][2].get<double>(), 10);
  EXPECT_DOUBLE_EQ(cpr["series"]["circuits"]["afterload"]["flow_ml_s"][1].get<double>(), 16);
  EXPECT_DOUBLE_EQ(cpr["summary"]["sternum_peak_mm"].get<double>(), 10);
  // the loading surface, read from the results at the output times: the translation's 10 mm
  EXPECT_NEAR(cpr["summary"]["sternal_load_peak_mm"].get<double>(), 10, 1e-6);
  EXPECT_NEAR(m["frames"][2]["sternal_load_dorsal_mm"].get<double>(), 2, 1e-6);
  EXPECT_DOUBLE_EQ(cpr["summary"]["heart_volume_swing_mL"].get<double>(), 9);
  EXPECT_DOUBLE_EQ(cpr["summary"]["heart_pressure_max_mmHg"].get<double>(), 20);
  EXPECT_NEAR(cpr["summary"]["conservation_error_mL"].get<double>(), 0, 1e-12) << "the heart lost what went into the circuit";
  EXPECT_NE(test::read_text(d / "cpr_tables" / "timeline.csv").find("heart_volume_change_ml"), std::string::npos);
  // A CPR run's probes without the sternum's column: refused, saying what to add.
  test::write_text(run_dir / "probes.csv", probes_csv(false));
  r = run(d, "pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--results", "cpr/occluded/results", "--probes", "cpr/occluded/probes.csv",
                                "--metrics", "cpr_bad.json"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("point_a_uy_mm"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "cpr_bad.json"));
}

// Largest difference of theta or omega over ribs 2-9, both sides, at the peak.
double worst_rib_angle(const nlohmann::json& a, const nlohmann::json& b) {
  double worst = 0;
  for (const auto& x : a["peak"]["ribs"])
    for (const auto& y : b["peak"]["ribs"])
      if (x["side"] == y["side"] && x["index"] == y["index"] && x["index"].get<int>() >= 2 && x["index"].get<int>() <= 9)
        worst = std::max({worst, std::abs(x["theta_deg"].get<double>() - y["theta_deg"].get<double>()), std::abs(x["omega_deg"].get<double>() - y["omega_deg"].get<double>())});
  return worst;
}

TEST_F(MeasurePhantom, RegistrationFollowsTheLungsAndTheRibs) {
  const TempDir& d = *dir_;
  const auto report = read_json(d / "registration.json");
  ASSERT_EQ(report["phases"].size(), 2u);
  const auto& end = report["phases"][1];
  std::cout << "registration error at end-inspiration: lungs " << end["error_lungs"]["mean_mm"] << " mm (motion " << end["error_lungs"]["mean_true_displacement_mm"]
            << "), chest wall " << end["error_chest_wall"]["mean_mm"] << " mm (motion " << end["error_chest_wall"]["mean_true_displacement_mm"] << ")\n";
  EXPECT_LE(end["error_lungs"]["mean_mm"].get<double>(), 1.5);  // the goal
  EXPECT_DOUBLE_EQ(report["phases"][0]["error_lungs"]["mean_mm"].get<double>(), 0.0);  // the reference phase is not moved
  for (const char* f : {"displacement_00.nii.gz", "displacement_01.nii.gz"}) EXPECT_TRUE(fs::exists(d / "registered" / f)) << f;
  const auto truth = read_json(d / "truth.json"), registered = read_json(d / "registered.json");
  const double worst = worst_rib_angle(registered, truth);
  std::cout << "rib angles of the registered 4D-CT against the ground truth's: largest difference " << worst << " deg\n";
  // the issue asks 0.5 deg: met by the pipeline's 10 warm-started phases (0.46 deg,
  // test_registration_sample, labelled slow); this two-phase 4D-CT has no neighbour to start
  // from, so it is guarded at today's value
  EXPECT_LT(worst, 0.6);
  EXPECT_NEAR(registered["peak"]["lung_volume_change_ml"].get<double>(), truth["peak"]["lung_volume_change_ml"].get<double>(),
              0.1 * truth["peak"]["lung_volume_change_ml"].get<double>());
}

// The D/D1 within 0.1 of the ground truth's, D read off the phase images' lung floor
// (the thesis's way; the registered field alone misses part of the steep dorsal dome's descent,
// docs/measure.md, and is kept beside as D_field_mm).
TEST_F(MeasurePhantom, FourDctDiaphragmRatiosWithinATenth) {
  const TempDir& d = *dir_;
  const auto truth = read_json(d / "truth.json"), registered = read_json(d / "registered.json");
  for (const char* line : {"L2", "L3"}) {
    const double ratio = registered["peak"]["D_over_D1"][line].get<double>(), expected = truth["peak"]["D_over_D1"][line].get<double>();
    std::cout << line << ": D/D1 " << ratio << " from the images (the field alone: "
              << registered["peak"]["D_field_mm"][line].get<double>() / registered["peak"]["D_field_mm"]["L1"].get<double>() << "), truth " << expected << "\n";
    EXPECT_NEAR(ratio, expected, 0.1) << line;
  }
  for (const char* line : {"L1", "L2", "L3"})
    EXPECT_NEAR(registered["peak"]["D_mm"][line].get<double>(), truth["peak"]["D_mm"][line].get<double>(), 0.5) << line << ": D itself, to a sixth of the voxel";
  EXPECT_NEAR(registered["peak"]["mtddcd_mm"].get<double>(), truth["peak"]["mtddcd_mm"].get<double>(), 0.5) << "the apex, read off the images too";
  EXPECT_TRUE(registered["peak"]["mtddcd_field_mm"].is_number()) << "the field's own, kept beside";
  bool noted = false;
  for (const auto& n : registered["notes"]) noted |= n.get<std::string>().find("read off the phase images") != std::string::npos;
  EXPECT_TRUE(noted) << registered["notes"].dump();
  // phase images that do not match the fields: refused, naming what is missing
  fs::create_directories(d / "no_reference");
  fs::copy_file(d / "4dct" / "phase_01.nii.gz", d / "no_reference" / "phase_01.nii.gz", fs::copy_options::overwrite_existing);
  const ProcessResult r = run(d, "pneuma-measure", {"--model", "model.vtu", "--landmarks", "landmarks.json", "--fields", "registered", "--fourdct", "no_reference",
                                                    "--metrics", "bad.json"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no phase_00"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "bad.json"));
}

TEST(MeasureStage, LandmarkPairsAndBadInput) {
  TempDir d;
  test::write_text(d / "pairs.csv", "x_ref,y_ref,z_ref,x,y,z\n0,0,0,3,4,0\n0,0,10,0,0,22\n");
  ProcessResult r = run(d, "pneuma-measure", {"--pairs", "pairs.csv", "--metrics", "m.json", "--tables", "t"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(d / "m.json");
  EXPECT_DOUBLE_EQ(m["landmarks"]["pairs"][0]["all"]["mean_mm"].get<double>(), 8.5);
  EXPECT_TRUE(fs::exists(d / "t" / "landmarks.csv"));
  // No motion, two motions, a field folder without the model, DIR-Lab without its spacing,
  // a broken CSV: a message that says what is wrong, a non-zero exit, nothing written.
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  test::write_text(d / "a.txt", "1 1 1\n2 2 2\n3 3 4\n");
  test::write_text(d / "b.txt", "1 1 2\n2 2 3\n3 3 5\n");
  test::write_text(d / "broken.csv", "x_ref,y_ref,z_ref,x,y,z\n0,0,0,1,1\n");
  fs::create_directories(d / "fields");
  const std::vector<Case> cases = {
      {{}, "exactly one motion"},
      {{"--pairs", "pairs.csv", "--fields", "fields"}, "exactly one motion"},
      {{"--fields", "fields"}, "--model and --landmarks"},
      {{"--pairs", "a.txt", "--pairs", "b.txt"}, "dirlab_spacing_mm"},
      {{"--pairs", "broken.csv"}, "broken.csv:2"},
      {{"--pairs", "pairs.csv", "--fourdct", "fields"}, "goes with --fields"},
  };
  for (const auto& c : cases) {
    auto args = c.args;
    args.insert(args.end(), {"--metrics", "bad.json"});
    r = run(d, "pneuma-measure", args);
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "bad.json"));
  }
  // An existing good output survives a failed run.
  r = run(d, "pneuma-measure", {"--pairs", "broken.csv", "--metrics", "m.json"});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_DOUBLE_EQ(read_json(d / "m.json")["landmarks"]["pairs"][0]["all"]["mean_mm"].get<double>(), 8.5);
}

}  // namespace
}  // namespace pneuma

// pneuma-measure: see stages/measure/spec.cpp and docs/measure.md.
#include <algorithm>
#include <cmath>
#include <map>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "anatomy/landmarks_file.h"
#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "core/paths.h"
#include "core/progress.h"
#include "imaging/image_io.h"
#include "io/csv_table.h"
#include "io/stage_cli.h"
#include "io/vtk_mesh_io.h"
#include "measure/diaphragm_image_line.h"
#include "measure/field_motion.h"
#include "measure/landmark_pairs.h"
#include "measure/measure_reference.h"
#include "measure/mesh_motion.h"
#include "measure/motion_metrics.h"
#include "simulation/cpr_study.h"

namespace fs = std::filesystem;
using namespace pneuma;
using measure::FrameMetrics;

namespace {

const std::vector<Eigen::Vector3d>* find_vectors(const io::PointFields& pf, const std::string& name) {
  for (const auto& [n, v] : pf.vectors)
    if (n == name) return &v;
  return nullptr;
}

measure::MeasureReference model_reference(const StageContext& ctx, const char* source) {
  if (!ctx.has_input("model") || !ctx.has_input("landmarks"))
    throw UsageError(fmt::format("measuring {} needs --model and --landmarks (the fibres stage's model.vtu and landmarks.json)", source));
  const meshing::TetMesh model = io::read_mesh_vtu(ctx.input("model"));
  auto ref = measure::reference_from_model(model, read_landmarks(ctx.input("landmarks"), model.points.size()));
  for (const auto& note : ref.notes) log::warn("{}", note);
  return ref;
}

// Which measured points the solve's mesh does not hold (tissues it left out), by name.
std::string unreached_note(const measure::MeasureReference& ref, const measure::MeshMotion& motion) {
  std::vector<std::string> missed;
  std::size_t at = 0;
  for (const auto& rib : ref.ribs) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < rib.points.size(); ++i) out += !motion.located(at++);
    if (out) missed.push_back(fmt::format("{} of {} points of rib {} {}", out, rib.points.size(), rib.side > 0 ? "left" : "right", rib.index));
  }
  const char* lines[3] = {"L1", "L2", "L3"};
  for (std::size_t l = 0; l < 3; ++l)
    if (ref.line_top[l] && !motion.located(at++)) missed.push_back(fmt::format("the diaphragm point on {}", lines[l]));
  if (ref.dome_apex && !motion.located(at++)) missed.push_back("the dome apex");
  if (ref.sternum && !motion.located(at++)) missed.push_back("point a");
  // the loading surface is measured on whatever part of it the solve holds: no note
  if (missed.empty()) return "";
  return fmt::format("not in the solved tissues, so not measured: {}", fmt::join(missed, ", "));
}

// The probes row at time t (the solve writes one row per converged step).
void add_probes(const io::CsvTable& probes, FrameMetrics& f) {
  const auto tc = probes.column("time_s");
  if (!tc) return;
  const std::vector<double>* best = nullptr;
  for (const auto& row : probes.rows)
    if (std::abs(row[*tc] - f.time_s) <= 1e-9 * std::max(1.0, std::abs(f.time_s))) best = &row;
  if (!best) return;
  auto get = [&](const char* name) -> std::optional<double> {
    const auto c = probes.column(name);
    if (!c || std::isnan((*best)[*c])) return std::nullopt;
    return (*best)[*c];
  };
  f.air_in_ml = get("air_in_mL");
  f.alveolar_pressure_cmH2O = get("alveolar_pressure_cmH2O");
  f.pleural_pressure_cmH2O = get("pleural_pressure_cmH2O");
  f.heart_volume_change_ml = get("heart_volume_change_mL");
  f.heart_pressure_mmHg = get("heart_pressure_mmHg");
}

// A CPR solve's curves at every step (its results hold only the output times) and their
// summary, as the cpr-study stage makes it: metrics.json "cpr". Nothing for other solves.
std::optional<nlohmann::json> cpr_curves(const fs::path& probes_csv, const io::CsvTable& probes) {
  if (!probes.column("heart_volume_change_mL")) return std::nullopt;
  const simulation::CprRun run = simulation::cpr_run_from_table(probes_csv, probes);
  const std::string sternum = "point_a";  // the mid-sternum landmark, where the load is
  if (!run.columns.count(sternum + "_uy_mm"))
    throw InputError(probes_csv.string() + ": a CPR run's probes.csv without the column point_a_uy_mm: add point_a to the scenario's outputs.probes");
  nlohmann::json series{{"time_s", run.column("time_s")}, {"sternum_dorsal_mm", run.column(sternum + "_uy_mm")},
                        {"heart_volume_change_ml", run.column("heart_volume_change_mL")}, {"heart_pressure_mmHg", run.column("heart_pressure_mmHg")}};
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"pleural_pressure_cmH2O", "pleural_pressure_cmH2O"}, {"lung_volume_change_mL", "lung_volume_change_ml"}, {"air_in_mL", "air_in_ml"}})
    if (run.columns.count(from)) series[to] = run.column(from);
  nlohmann::json circuits = nlohmann::json::object();
  const std::string flow = "_flow_mL_s";
  for (const auto& [name, values] : run.columns)
    if (name.size() > flow.size() && name.compare(name.size() - flow.size(), flow.size(), flow) == 0) {
      const std::string circuit = name.substr(0, name.size() - flow.size());
      circuits[circuit] = {{"flow_ml_s", values}, {"volume_ml", run.column(circuit + "_volume_mL")},
                           {"compliance_pressure_mmHg", run.column(circuit + "_compliance_pressure_mmHg")}};
    }
  series["circuits"] = circuits;
  return nlohmann::json{{"schedule", run.schedule}, {"summary", simulation::cpr_summary_json(simulation::summarise_cpr_run(run, sternum))}, {"series", series}};
}

std::vector<FrameMetrics> measure_simulation(const StageContext& ctx, const std::optional<io::CsvTable>& probes, std::vector<std::string>& notes) {
  const auto ref = model_reference(ctx, "a simulation");
  const fs::path pvd = ctx.input("results") / "results.pvd";
  const auto steps = io::read_pvd(pvd);
  const auto query = ref.all_points();
  std::optional<measure::MeshMotion> motion;
  std::size_t first_nodes = 0;
  std::vector<FrameMetrics> frames;
  Progress progress("measure the simulation", static_cast<std::int64_t>(steps.size()));
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const auto& [time, file] = steps[s];
    io::PointFields pf;
    meshing::TetMesh m = io::read_mesh_vtu(file, nullptr, &pf);
    const auto* u = find_vectors(pf, "displacement");
    if (!u) throw InputError(file.string() + ": no point array 'displacement'");
    if (!motion) {
      motion.emplace(m.points, m.tets, m.tet_label);
      motion->set_query_points(query);
      if (motion->located() < query.size())
        if (const std::string note = unreached_note(ref, *motion); !note.empty()) notes.push_back(note);
      // The reference state itself, so curves start at rest.
      if (time > 0) {
        std::vector<Eigen::Vector3d> zero(m.points.size(), Eigen::Vector3d::Zero());
        FrameMetrics f0 = measure::measure_frame(ref, motion->displacement(zero));
        f0.name = "reference";
        f0.lung_volume_change_ml = motion->lung_volume_change_ml(zero);
        if (probes) add_probes(*probes, f0);
        frames.push_back(f0);
      }
    } else if (m.points.size() != first_nodes) {
      throw InputError(fmt::format("{}: {} nodes, but the first results file has {}: one mesh is expected throughout", file.string(), m.points.size(), first_nodes));
    }
    if (first_nodes == 0) first_nodes = m.points.size();
    FrameMetrics f = measure::measure_frame(ref, motion->displacement(*u));
    f.time_s = time;
    f.name = file.filename().string();
    f.lung_volume_change_ml = motion->lung_volume_change_ml(*u);
    if (probes) add_probes(*probes, f);
    frames.push_back(f);
    progress.update(static_cast<std::int64_t>(s + 1), fmt::format("t = {:g} s", time));
  }
  progress.finish();
  notes.insert(notes.end(), ref.notes.begin(), ref.notes.end());
  return frames;
}

// displacement_NN.nii.gz, by phase number.
std::map<int, fs::path> field_files(const fs::path& dir) {
  auto files = numbered_image_files(dir, "displacement");
  if (files.empty()) throw InputError(dir.string() + ": no displacement_NN.nii.gz files");
  return files;
}

// D along L1-L3 and MTDDCD read off the phase images (`fourdct`, phase_NN as the fields are
// numbered; 00 the reference), as the thesis read them off the 4D-CT: the lung's floor on each
// line and at the dome apex, followed from phase to phase (each searched near the one before),
// D = its height in 00 minus its height in the phase. The fields' own values stay beside them
// (D_field_mm, mtddcd_field_mm).
void diaphragm_lines_from_images(const fs::path& dir, const measure::MeasureReference& ref, std::vector<FrameMetrics>& frames,
                                 const std::vector<int>& phase_of_frame, std::vector<std::string>& notes) {
  const auto images = numbered_image_files(dir, "phase");
  if (!images.count(0)) throw InputError(dir.string() + ": no phase_00 image (the reference phase the fields map to)");
  for (int phase : phase_of_frame)
    if (!images.count(phase)) throw InputError(fmt::format("{}: no phase_{:02d} image for displacement_{:02d}", dir.string(), phase, phase));
  // L1, L2, L3 and the dome apex (MTDDCD)
  constexpr std::size_t kReadings = 4;
  const char* names[kReadings] = {"L1", "L2", "L3", "the dome apex"};
  const std::array<std::optional<Eigen::Vector3d>, kReadings> at = {ref.line_top[0], ref.line_top[1], ref.line_top[2], ref.dome_apex};
  auto value = [](FrameMetrics& f, std::size_t r) -> std::optional<double>& { return r < 3 ? f.D_mm[r] : f.mtddcd_mm; };
  auto field_value = [](FrameMetrics& f, std::size_t r) -> std::optional<double>& { return r < 3 ? f.D_field_mm[r] : f.mtddcd_field_mm; };
  std::array<std::optional<double>, kReadings> reference, previous;
  std::array<std::vector<int>, kReadings> missed;
  for (std::size_t r = 0; r < kReadings; ++r)
    if (at[r]) previous[r] = at[r]->z();
  auto floors = [&](int phase) {
    const Volume<float> ct = imaging::read_intensity_image(images.at(phase));
    std::array<std::optional<double>, kReadings> z;
    for (std::size_t r = 0; r < kReadings; ++r)
      if (previous[r]) z[r] = measure::lung_floor_on_vertical_line(ct, at[r]->x(), at[r]->y(), *previous[r]);
    return z;
  };
  reference = floors(0);
  for (std::size_t r = 0; r < kReadings; ++r)
    if (at[r] && !reference[r]) notes.push_back(fmt::format("{}: no lung floor near the diaphragm in phase_00, so from the fields there", names[r]));
  previous = reference;
  Progress progress("read the diaphragm off the phase images", static_cast<std::int64_t>(frames.size()));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const auto z = phase_of_frame[f] == 0 ? reference : floors(phase_of_frame[f]);
    for (std::size_t r = 0; r < kReadings; ++r) {
      if (!reference[r]) continue;
      field_value(frames[f], r) = value(frames[f], r);
      if (z[r]) {
        value(frames[f], r) = *reference[r] - *z[r];
        previous[r] = z[r];
      } else {
        missed[r].push_back(phase_of_frame[f]);
      }
    }
    progress.update(static_cast<std::int64_t>(f + 1), frames[f].name);
  }
  progress.finish();
  bool all = true;
  for (std::size_t r = 0; r < kReadings; ++r)
    if (!missed[r].empty()) {
      all = false;
      notes.push_back(fmt::format("{}: no lung floor near it in phases {}, so from the fields there", names[r], fmt::join(missed[r], ", ")));
    }
  notes.push_back(fmt::format("D along L1-L3 and MTDDCD read off the phase images{} (the lung's floor; the registered field's own values as D_field_mm, mtddcd_field_mm)",
                              all ? "" : " where the lung's floor is found"));
}

std::vector<FrameMetrics> measure_fields(const StageContext& ctx, std::vector<std::string>& notes) {
  auto ref = model_reference(ctx, "displacement fields");
  const auto files = field_files(ctx.input("fields"));
  const int phases = ctx.params()["phases"].get<int>() > 0 ? ctx.params()["phases"].get<int>()
                                                           : static_cast<int>(files.size()) + (files.count(0) ? 0 : 1);
  const double period = ctx.params()["period_s"].get<double>();
  std::optional<LabelVolume> tissue;
  if (ctx.has_input("tissue")) tissue = imaging::read_labels(ctx.input("tissue"));
  std::vector<FrameMetrics> frames;
  bool ribs_from_voxels = false;
  std::vector<Eigen::Vector3d> query;
  std::vector<int> phase_of_frame;
  Progress progress("measure the displacement fields", static_cast<std::int64_t>(files.size()));
  std::int64_t done = 0;
  for (const auto& [phase, file] : files) {
    const DisplacementField field = imaging::read_displacement(file);
    if (tissue && !ribs_from_voxels) {
      ref.ribs = measure::rib_voxel_points(*tissue, field.grid);
      ribs_from_voxels = true;
      notes.push_back(fmt::format("rib angles from the field's own voxels in {} ribs of the tissue labels", ref.ribs.size()));
    }
    if (query.empty()) query = ref.all_points();
    FrameMetrics f = measure::measure_frame(ref, measure::sample_field(field, query));
    f.time_s = phase * period / phases;
    f.name = file.filename().string();
    if (tissue) f.lung_volume_change_ml = measure::field_lung_volume_change_ml(field, *tissue);
    frames.push_back(f);
    phase_of_frame.push_back(phase);
    progress.update(++done, f.name);
  }
  progress.finish();
  if (ctx.has_input("fourdct")) diaphragm_lines_from_images(ctx.input("fourdct"), ref, frames, phase_of_frame, notes);
  if (!tissue) notes.push_back("no --tissue: rib angles from the model's rib nodes, no lung volume");
  notes.insert(notes.end(), ref.notes.begin(), ref.notes.end());
  return frames;
}

// The time of a DIR-Lab phase from its name (T00 ... T90: percent of the breath), else its order.
double phase_time(const fs::path& file, std::size_t order, int phases, double period) {
  std::smatch m;
  const std::string f = file.filename().string();
  if (std::regex_search(f, m, std::regex("_T([0-9]{2})"))) return std::stoi(m[1].str()) / 100.0 * period;
  return static_cast<double>(order) * period / phases;
}

nlohmann::json measure_pairs(const StageContext& ctx, std::string& table) {
  const auto& files = ctx.inputs("pairs");
  nlohmann::json j;
  table = "file,time_s,count,mean_mm,sd_mm,max_mm,apical_mean_mm,basal_mean_mm\n";
  auto row = [&](const std::string& name, double t, const nlohmann::json& s) {
    table += fmt::format("{},{:.6g},{},{},{},{},{},{}\n", name, t, s["all"]["count"].get<std::size_t>(), s["all"]["mean_mm"].get<double>(),
                         s["all"]["sd_mm"].get<double>(), s["all"]["max_mm"].get<double>(), s["apical_third"]["mean_mm"].get<double>(),
                         s["basal_third"]["mean_mm"].get<double>());
  };
  if (files.size() == 1 && files[0].extension() == ".csv") {
    const auto p = measure::read_landmark_csv(files[0]);
    j = {{"format", "csv"}, {"pairs", nlohmann::json::array()}};
    nlohmann::json s = measure::landmark_stats_json(p.reference, p.moved);
    s["file"] = files[0].filename().string();
    j["pairs"].push_back(s);
    row(files[0].filename().string(), 0, s);
    return j;
  }
  if (files.size() < 2) throw UsageError("--pairs: give one CSV of pairs, or two or more DIR-Lab files (the reference phase first)");
  const auto& sp = ctx.params()["dirlab_spacing_mm"];
  if (sp.size() != 3) throw UsageError("DIR-Lab landmark files need --set dirlab_spacing_mm=[sx,sy,sz] (the case's voxel size in mm)");
  const Eigen::Vector3d spacing(sp[0].get<double>(), sp[1].get<double>(), sp[2].get<double>());
  const int phases = ctx.params()["phases"].get<int>() > 0 ? ctx.params()["phases"].get<int>() : 10;
  const double period = ctx.params()["period_s"].get<double>();
  const auto reference = measure::read_dirlab_points(files[0], spacing);
  j = {{"format", "dirlab"}, {"reference", files[0].filename().string()}, {"spacing_mm", sp}, {"pairs", nlohmann::json::array()}};
  for (std::size_t i = 1; i < files.size(); ++i) {
    const auto moved = measure::read_dirlab_points(files[i], spacing);
    if (moved.size() != reference.size())
      throw InputError(fmt::format("{}: {} landmarks, but the reference {} has {}", files[i].string(), moved.size(), files[0].filename().string(), reference.size()));
    nlohmann::json s = measure::landmark_stats_json(reference, moved);
    s["file"] = files[i].filename().string();
    s["time_s"] = phase_time(files[i], i, phases, period);
    log::info("{}: {} pairs, mean displacement {:.2f} mm (SD {:.2f}, max {:.2f})", files[i].filename().string(), moved.size(),
              s["all"]["mean_mm"].get<double>(), s["all"]["sd_mm"].get<double>(), s["all"]["max_mm"].get<double>());
    row(files[i].filename().string(), s["time_s"].get<double>(), s);
    j["pairs"].push_back(s);
  }
  return j;
}

void run(StageContext& ctx) {
  const int sources = ctx.has_input("results") + ctx.has_input("fields") + ctx.has_input("pairs");
  if (sources != 1) throw UsageError("give exactly one motion: --results (a solve), --fields (displacement fields) or --pairs (landmark files)");
  const std::string kind = ctx.has_input("results") ? "simulation" : ctx.has_input("fields") ? "fields" : "landmarks";
  if (ctx.has_input("fourdct") && kind != "fields") throw UsageError("--fourdct (the phase images) goes with --fields (their registered displacement fields)");
  std::string name = ctx.params()["name"].get<std::string>();
  if (name.empty()) name = kind;
  nlohmann::json metrics;
  metrics["pneuma_metrics"] = 1;
  metrics["name"] = name;
  metrics["source"] = kind;
  metrics["definitions"] =
      "DESIGN.md 'Measurement definitions': rib angles from the best-fit rigid motion of each rib (theta bucket-handle, omega "
      "pump-handle, degrees); D: craniocaudal displacement (mm, positive caudal) of where the upper diaphragm surface crosses "
      "L1-L3 (for a 4D-CT with its phase images: where the lung's floor crosses the line, read off the images; so MTDDCD too); MTDDCD: that of the right dome apex; sternum_ventral: ventral displacement of point a (mm)";
  std::vector<std::string> notes;
  std::vector<FrameMetrics> frames;
  std::string pairs_table;
  if (kind == "simulation") {
    std::optional<io::CsvTable> probes;
    if (ctx.has_input("probes")) probes = io::read_csv_table(ctx.input("probes"));
    frames = measure_simulation(ctx, probes, notes);
    if (probes)
      if (auto cpr = cpr_curves(ctx.input("probes"), *probes)) {
        // the compression depth where the force pushes, at the output times (the probes hold point a only)
        std::optional<double> deepest;
        for (const auto& f : frames)
          if (f.sternal_load_dorsal_mm && (!deepest || *f.sternal_load_dorsal_mm > *deepest)) deepest = f.sternal_load_dorsal_mm;
        (*cpr)["summary"]["sternal_load_peak_mm"] = deepest ? nlohmann::json(*deepest) : nlohmann::json(nullptr);
        metrics["cpr"] = std::move(*cpr);
      }
  }
  if (kind == "fields") frames = measure_fields(ctx, notes);
  if (kind == "landmarks") metrics["landmarks"] = measure_pairs(ctx, pairs_table);
  metrics["frames"] = measure::frames_json(frames);
  metrics["peak"] = measure::peak_summary_json(frames);
  metrics["notes"] = notes;
  for (const auto& n : notes) log::info("{}", n);
  if (!frames.empty()) {
    const auto& peak = metrics["peak"];
    log::info("peak {} at t = {} s: MTDDCD {} mm, sternum ventral {} mm, lung volume change {} mL", metrics.contains("cpr") ? "compression" : "inspiration",
              peak["time_s"].dump(), peak["mtddcd_mm"].dump(), peak["sternum_ventral_mm"].dump(), peak["lung_volume_change_ml"].dump());
  }
  if (metrics.contains("cpr")) {
    const auto& c = metrics["cpr"]["summary"];
    log::info("CPR ({}): loading surface {} mm and point a {:.2f} mm dorsal at most, heart volume swing {:.2f} mL, heart pressure up to {:.2f} mmHg", metrics["cpr"]["schedule"].get<std::string>(),
              c["sternal_load_peak_mm"].dump(), c["sternum_peak_mm"].get<double>(), c["heart_volume_swing_mL"].get<double>(), c["heart_pressure_max_mmHg"].get<double>());
  }
  write_file_atomic(ctx.output("metrics"), metrics.dump(1) + "\n");
  if (ctx.has_output("tables")) {
    const fs::path dir = ctx.output("tables");
    if (!frames.empty()) {
      write_file_atomic(dir / "ribs.csv", measure::ribs_csv(frames));
      write_file_atomic(dir / "timeline.csv", measure::timeline_csv(frames));
    }
    if (!pairs_table.empty()) write_file_atomic(dir / "landmarks.csv", pairs_table);
  }
}

}  // namespace

int main(int argc, char** argv) { return run_stage(measure_stage_spec(), argc, argv, run); }

// pneuma-register: see stages/register/spec.cpp and docs/measure.md.
#include <chrono>
#include <cmath>
#include <iterator>
#include <map>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "core/paths.h"
#include "core/progress.h"
#include "imaging/image_io.h"
#include "imaging/registration.h"
#include "io/stage_cli.h"
#include "anatomy/label_schema.h"
#include "measure/field_error.h"

namespace fs = std::filesystem;
using namespace pneuma;

namespace {

std::string phase_name(int phase) { return fmt::format("{:02d}", phase); }

void run(StageContext& ctx) {
  const auto& p = ctx.params();
  const auto phases = numbered_image_files(ctx.input("fourdct"), "phase");
  if (phases.size() < 2) throw InputError(ctx.input("fourdct").string() + ": fewer than two phase_NN images");
  const int ref_phase = p["reference_phase"].get<int>();
  if (!phases.count(ref_phase)) throw InputError(fmt::format("{}: no reference phase {} (phase_{}.nii.gz)", ctx.input("fourdct").string(), ref_phase, phase_name(ref_phase)));
  const Volume<float> fixed = imaging::read_intensity_image(phases.at(ref_phase));
  const double spacing = fixed.grid.spacing.mean();
  imaging::DemonsSettings s;
  s.levels = p["levels"].get<unsigned>();
  s.iterations.clear();
  for (const auto& v : p["iterations"]) s.iterations.push_back(static_cast<unsigned>(std::lround(v.get<double>())));
  if (s.iterations.size() != s.levels) throw UsageError(fmt::format("iterations: {} values for {} levels (one per level, coarsest first)", s.iterations.size(), s.levels));
  s.field_sigma_voxels = p["field_sigma_mm"].get<double>() / spacing;
  s.update_sigma_voxels = p["update_sigma_mm"].get<double>() / spacing;
  s.first_order_exp = p["first_order_exp"].get<bool>();
  s.image_sigma_mm = p["image_sigma_mm"].get<double>();
  s.intensity_threshold = p["intensity_threshold"].get<double>();
  s.max_step_voxels = p["max_step_mm"].get<double>() / spacing;
  if (p["window"].size() != 2 || !(p["window"][0].get<double>() < p["window"][1].get<double>())) throw UsageError("window: two values, low < high (HU)");
  s.intensity_low = p["window"][0].get<double>();
  s.intensity_high = p["window"][1].get<double>();
  const bool bspline = p["method"].get<std::string>() == "bspline";
  // warm start: one level, the finest, from the neighbouring phase's field
  const bool warm_start = !bspline && p["warm_start"].get<bool>();
  imaging::DemonsSettings warm = s;
  warm.levels = 1;
  warm.iterations = {static_cast<unsigned>(p["warm_iterations"].get<int>())};
  imaging::BsplineSettings b;
  b.levels = s.levels;
  b.iterations = s.iterations;
  b.grid_mm = p["bspline_grid_mm"].get<double>();
  b.sampling = p["bspline_sampling"].get<double>();
  b.intensity_low = s.intensity_low;
  b.intensity_high = s.intensity_high;

  std::map<int, fs::path> truth;
  std::optional<LabelVolume> tissue;
  if (ctx.has_input("truth")) {
    truth = numbered_image_files(ctx.input("truth"), "displacement");
    if (!ctx.has_input("tissue")) throw UsageError("--truth needs --tissue (the regions the error is reported in)");
  }
  if (ctx.has_input("tissue")) tissue = imaging::read_labels(ctx.input("tissue"));

  const fs::path out = ctx.output("fields");
  unsigned per_phase = 0;
  for (unsigned it : s.iterations) per_phase += it;
  if (warm_start) per_phase = std::max(per_phase, warm.iterations[0]);
  Progress progress(fmt::format("register {} phases to phase {}", phases.size() - 1, phase_name(ref_phase)),
                    static_cast<std::int64_t>(per_phase * (phases.size() - 1)));
  std::int64_t done = 0, phases_done = 0;
  nlohmann::json report;
  report["method"] = bspline ? fmt::format("ITK B-spline free-form deformation ({:g} mm control-point grid at the finest level), L-BFGS-B, mean squares", b.grid_mm)
                             : "ITK multi-resolution diffeomorphic demons, symmetric forces";
  report["settings"] = p;
  report["reference"] = phases.at(ref_phase).filename().string();
  report["phases"] = nlohmann::json::array();
  // Registered outward from the reference, each phase (with warm_start) from its neighbour's
  // field towards the reference: the breath moves little from one phase to the next.
  std::vector<int> order{ref_phase};
  for (auto it = phases.upper_bound(ref_phase); it != phases.end(); ++it) order.push_back(it->first);
  for (auto it = std::make_reverse_iterator(phases.lower_bound(ref_phase)); it != phases.rend(); ++it) order.push_back(it->first);
  std::map<int, std::pair<int, DisplacementField>> neighbours;  // side of the reference -> its last phase and field
  std::map<int, nlohmann::json> by_phase;
  for (const int phase : order) {
    const fs::path& file = phases.at(phase);
    nlohmann::json ph{{"phase", phase}, {"image", file.filename().string()}};
    DisplacementField field(fixed.grid, Vec3f::Zero());
    if (phase != ref_phase) {
      const auto start = std::chrono::steady_clock::now();
      const Volume<float> moving = imaging::read_intensity_image(file);
      imaging::DemonsReport rep;
      imaging::BsplineReport brep;
      if (!(moving.grid == fixed.grid))
        throw InputError(fmt::format("{}: on different grids from the reference phase {} ({}x{}x{} voxels against {}x{}x{}, or another spacing or origin)",
                                     file.string(), phases.at(ref_phase).filename().string(), moving.grid.size[0], moving.grid.size[1], moving.grid.size[2],
                                     fixed.grid.size[0], fixed.grid.size[1], fixed.grid.size[2]));
      const auto shown = [&](unsigned level, unsigned iteration, double metric) {
        progress.update(++done, fmt::format("phase {} level {} iteration {} mismatch {:.0f}", phase_name(phase), level + 1, iteration, metric));
      };
      if (bspline) {
        field = imaging::register_bspline(fixed, moving, b, &brep, shown);
        rep.final_metric = brep.final_metric;
        rep.iterations_run = brep.iterations_run;
        ph["parameters"] = brep.parameters;
      } else {
        const int side = phase > ref_phase ? 1 : -1;
        const auto from = warm_start ? neighbours.find(side) : neighbours.end();
        if (from != neighbours.end()) {
          field = imaging::register_demons(fixed, moving, warm, &rep, shown, &from->second.second);
          ph["started_from_phase"] = from->second.first;
        } else {
          field = imaging::register_demons(fixed, moving, s, &rep, shown);
        }
        if (warm_start) neighbours.insert_or_assign(side, std::make_pair(phase, field));
      }
      // Demons stops a level early once the field settles: the bar moves on to the next phase.
      done = std::max<std::int64_t>(done, static_cast<std::int64_t>(per_phase) * ++phases_done);
      progress.update(done, fmt::format("phase {} done", phase_name(phase)));
      ph["iterations"] = rep.iterations_run;
      ph["final_mean_squared_difference"] = std::round(rep.final_metric * 100) / 100;
      ph["seconds"] = std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * 10) / 10;
    }
    const std::string name = "displacement_" + phase_name(phase) + ".nii.gz";
    imaging::write_displacement(field, out / name);
    ph["field"] = name;
    if (truth.count(phase) && tissue) {
      const DisplacementField t = imaging::read_displacement(truth.at(phase));
      const auto lungs = measure::field_error(field, t, *tissue, measure::in_lungs);
      const auto wall = measure::field_error(field, t, *tissue, measure::in_chest_wall);
      ph["error_lungs"] = measure::field_error_json(lungs);
      ph["error_chest_wall"] = measure::field_error_json(wall);
      // The chest wall's parts: bone is seen, the muscle between the ribs only through them.
      nlohmann::json parts;
      parts["ribs"] = measure::field_error_json(measure::field_error(field, t, *tissue, [](std::uint8_t id) { return schema::is_rib(id); }));
      parts["cartilages"] = measure::field_error_json(measure::field_error(field, t, *tissue, [](std::uint8_t id) { return schema::is_cartilage(id); }));
      parts["sternum"] = measure::field_error_json(measure::field_error(field, t, *tissue, [](std::uint8_t id) { return id == schema::kSternum; }));
      parts["intercostal_muscles"] = measure::field_error_json(measure::field_error(field, t, *tissue, [](std::uint8_t id) { return schema::is_intercostal(id); }));
      ph["error_chest_wall_parts"] = parts;
      log::info("phase {}: error {:.2f} mm in the lungs (motion {:.2f} mm), {:.2f} mm in the chest wall (motion {:.2f} mm)", phase_name(phase),
                lungs.mean_mm, lungs.mean_true_mm, wall.mean_mm, wall.mean_true_mm);
    }
    by_phase[phase] = ph;
  }
  for (auto& [phase, ph] : by_phase) report["phases"].push_back(std::move(ph));
  progress.finish();
  if (ctx.has_output("report")) write_file_atomic(ctx.output("report"), report.dump(1) + "\n");
}

}  // namespace

int main(int argc, char** argv) { return run_stage(register_stage_spec(), argc, argv, run); }

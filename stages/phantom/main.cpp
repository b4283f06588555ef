// pneuma-phantom: generates the synthetic thorax (see stages/phantom/spec.cpp and the README).
#include <chrono>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "anatomy/phantom/breathing_motion.h"
#include "anatomy/phantom/ground_truth.h"
#include "anatomy/phantom/phantom_render.h"
#include "anatomy/phantom/thorax_model.h"
#include "anatomy/phantom/phantom_checks.h"
#include "anatomy/totalsegmentator_ids.h"
#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "imaging/image_io.h"
#include "io/stage_cli.h"
#include "render/label_slices.h"
#include "render/surface_render.h"

namespace fs = std::filesystem;
using namespace pneuma;
using namespace pneuma::phantom;

namespace {

PhantomParams to_params(const nlohmann::json& j) {
  PhantomParams p;
  p.spacing = j["spacing"];
  p.scale = j["scale"];
  p.breadth_scale = j["breadth_scale"];
  p.depth_scale = j["depth_scale"];
  p.left_right_ratio = j["left_right_ratio"];
  p.right_dome_height = j["right_dome_height"];
  p.left_dome_height = j["left_dome_height"];
  p.noise_hu = j["noise_hu"];
  p.psf_sigma = j["psf_sigma"];
  p.lung_vessel_hu = j["lung_vessel_hu"];
  p.lung_vessel_spacing = j["lung_vessel_spacing"];
  p.supersampling = j["supersampling"];
  p.seed = j["seed"].get<std::uint64_t>();
  p.phases = j["phases"];
  p.period = j["period"];
  p.diaphragm_descent = j["diaphragm_descent"];
  p.dorsal_descent_gain = j["dorsal_descent_gain"];
  p.rib_rotation_upper = j["rib_rotation_upper"];
  p.rib_rotation_lower = j["rib_rotation_lower"];
  p.field_spacing = j["field_spacing"];
  return p;
}

Grid field_grid(const Grid& image, double spacing) {
  if (spacing <= 0) return image;
  Grid g;
  g.origin = image.origin;
  g.spacing = Eigen::Vector3d::Constant(spacing);
  for (int a = 0; a < 3; ++a) g.size[a] = static_cast<int>(std::ceil((image.size[a] - 1) * image.spacing[a] / spacing)) + 1;
  return g;
}

void write_pictures(const ThoraxModel& model, const LabelVolume& labels, const Volume<std::int16_t>& ct, const fs::path& dir) {
  const auto palette = [](int l) { return render::totalsegmentator_colour(l); };
  const double z_heart = model.vertebrae()[6].z_center;
  const double y_coronal = model.spine_y(z_heart) - 30;
  const double x_sagittal = model.right_dome_apex().x();
  render::write_slice_png(labels, &ct, render::Plane::Axial, z_heart, palette, dir / "axial_T7.png");
  render::write_slice_png(labels, &ct, render::Plane::Axial, model.vertebrae()[9].z_center, palette, dir / "axial_T10.png");
  render::write_slice_png(labels, &ct, render::Plane::Coronal, y_coronal, palette, dir / "coronal.png");
  render::write_slice_png(labels, &ct, render::Plane::Coronal, model.spine_y(z_heart) + 25, palette, dir / "coronal_dorsal.png");
  render::write_slice_png(labels, &ct, render::Plane::Sagittal, x_sagittal, palette, dir / "sagittal_plane_Z.png");
  render::write_slice_png(labels, nullptr, render::Plane::Sagittal, 0.0, palette, dir / "sagittal_midline_labels.png");
  // 3D: bones opaque, heart opaque, lungs translucent.
  std::vector<int> bones, lungs;
  for (int l = 1; l < 256; ++l) {
    if (ts::is_rib(l) || ts::is_vertebra(l) || l == ts::kSternum || l == ts::kCostalCartilages) bones.push_back(l);
    if (ts::is_lung(l)) lungs.push_back(l);
  }
  const std::vector<render::SurfaceGroup> groups = {{bones, 1.0}, {{ts::kHeart}, 1.0}, {lungs, 0.35}};
  render::render_label_surfaces(labels, groups, palette,
                                {{{{0, -1, 0}, {0, 0, 1}}, dir / "3d_front.png"},
                                 {{{-1, 0, 0}, {0, 0, 1}}, dir / "3d_right.png"},
                                 {{{-0.6, -0.6, 0.5}, {0, 0, 1}}, dir / "3d_oblique.png"}});
}

void run(StageContext& ctx) {
  const auto t0 = std::chrono::steady_clock::now();
  const PhantomParams p = to_params(ctx.params());
  if (ctx.has_output("fourdct") && p.phases < 1) throw UsageError("output --fourdct needs parameter phases >= 1");
  const ThoraxModel model(p);
  const Grid grid = phantom_grid(model, p.spacing);
  log::info("grid {} x {} x {} at {} mm", grid.size[0], grid.size[1], grid.size[2], p.spacing);

  const LabelVolume labels = render_labels(model, grid, nullptr, "segmentation");
  imaging::write_labels(labels, ctx.output("segmentation"));
  const Volume<std::int16_t> ct = render_ct(model, grid, nullptr, 0, "CT");
  imaging::write_ct(ct, ctx.output("ct"));

  const DiaphragmLines lines =
      diaphragm_lines(model, ctx.params()["line_offset_ventral"], ctx.params()["line_offset_dorsal"]);
  if (ctx.has_output("report")) {
    nlohmann::json report = phantom_report(model, labels);
    report["parameters"] = ctx.params();
    write_file_atomic(ctx.output("report"), report.dump(1) + "\n");
  }

  if (ctx.has_output("fourdct")) {
    const fs::path dir = ctx.output("fourdct");
    BreathingMotion motion(model, grid);
    const Grid fgrid = field_grid(grid, p.field_spacing);
    const bool write_fields = ctx.params()["write_fields"].get<bool>();
    nlohmann::json gt;
    gt["generator"] = "pneuma-phantom";
    gt["parameters"] = ctx.params();
    gt["frame"] = "LPS, mm; reference state = segmentation.nii.gz = end-expiration (phase 0)";
    gt["field_convention"] = "displacement_NN maps a reference point X to X + u(X) in phase NN";
    gt["anatomy"] = anatomy_summary(model, lines);
    gt["phases"] = nlohmann::json::array();
    for (int i = 0; i < p.phases; ++i) {
      const double t = i * p.period / p.phases;
      motion.set_amplitude(motion.amplitude(t));
      const std::string nn = fmt::format("{:02}", i);
      // Phase 0 is the reference state with the reference noise: phase_00 equals ct.nii.gz.
      const auto reference = reference_points(grid, &motion, "phase " + nn + " motion");
      const LabelVolume moved = render_labels(model, grid, reference);
      const Volume<std::int16_t> ct_phase = render_ct(model, grid, reference, static_cast<std::uint64_t>(i), "phase " + nn + " CT");
      imaging::write_ct(ct_phase, dir / ("phase_" + nn + ".nii.gz"));
      if (ctx.has_output("pictures") && 2 * i == p.phases) {  // end-inspiration (amplitude 1)
        const auto palette = [](int l) { return render::totalsegmentator_colour(l); };
        const Volume<std::int16_t>& ct_in = ct_phase;
        const fs::path pics = ctx.output("pictures");
        render::write_slice_png(moved, &ct_in, render::Plane::Coronal, model.spine_y(model.vertebrae()[6].z_center) - 30, palette,
                                pics / "coronal_end_inspiration.png");
        render::write_slice_png(moved, &ct_in, render::Plane::Sagittal, model.right_dome_apex().x(), palette,
                                pics / "sagittal_plane_Z_end_inspiration.png");
      }
      imaging::write_labels(moved, dir / ("labels_" + nn + ".nii.gz"));
      const DisplacementField field = render_field(motion, grid);
      if (write_fields)
        imaging::write_displacement(fgrid == grid ? field : render_field(motion, fgrid), dir / ("displacement_" + nn + ".nii.gz"));
      nlohmann::json ph = phase_ground_truth(model, motion, lines);
      ph["index"] = i;
      ph["time_s"] = t;
      ph["ct"] = "phase_" + nn + ".nii.gz";
      ph["labels"] = "labels_" + nn + ".nii.gz";
      if (write_fields) ph["displacement"] = "displacement_" + nn + ".nii.gz";
      ph["lung_volume_ml"] = std::round(lung_volume_ml(moved) * 10) / 10;  // as the labels_NN segmentation counts it
      ph["lung_volume_change_ml"] = std::round(lung_volume_change_ml(field, labels) * 10) / 10;  // exact: the field's Jacobian
      gt["phases"].push_back(ph);
    }
    write_file_atomic(dir / "ground_truth.json", gt.dump(1) + "\n");
  }
  if (ctx.has_output("pictures")) write_pictures(model, labels, ct, ctx.output("pictures"));
  log::info("done in {:.1f} s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace

int main(int argc, char** argv) { return run_stage(phantom_stage_spec(), argc, argv, run); }

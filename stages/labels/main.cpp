// pneuma-labels: see stages/labels/spec.cpp and the README.
#include <filesystem>

#include <fmt/format.h>

#include "anatomy/completion/labels_pipeline.h"
#include "anatomy/label_schema.h"
#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "imaging/image_io.h"
#include "imaging/reorient.h"
#include "io/stage_cli.h"
#include "anatomy/label_colours.h"
#include "render/label_slices.h"

namespace fs = std::filesystem;
using namespace pneuma;
using namespace pneuma::completion;

namespace {

CompletionParams to_params(const nlohmann::json& j) {
  CompletionParams p;
  p.spacing = j["spacing"];
  p.crop_margin = j["crop_margin"];
  p.abdomen_extent = j["abdomen_extent"];
  p.body_threshold_hu = j["body_threshold_hu"];
  p.pleura_voxels = j["pleura_voxels"];
  p.lung_smoothing = j["lung_smoothing"];
  p.diaphragm_thickness = j["diaphragm_thickness"];
  p.diaphragm_margin = j["diaphragm_margin"];
  p.diaphragm_sternal_reach = j["diaphragm_sternal_reach"];
  p.diaphragm_apposition_reach = j["diaphragm_apposition_reach"];
  p.diaphragm_apposition_thickness = j["diaphragm_apposition_thickness"];
  p.central_tendon_fraction = j["central_tendon_fraction"];
  p.crus_reach = j["crus_reach"];
  p.external_thickness = j["external_thickness"];
  p.internal_thickness = j["internal_thickness"];
  p.intercostal_reach = j["intercostal_reach"];
  p.intercostal_gap_max = j["intercostal_gap_max"];
  p.external_dorsal_limit = j["external_dorsal_limit"];
  p.internal_dorsal_limit = j["internal_dorsal_limit"];
  p.build_missing_cartilage = j["build_missing_cartilage"];
  p.cartilage_radius = j["cartilage_radius"];
  p.mediastinum = j["mediastinum"];
  p.endothoracic_depth = j["endothoracic_depth"];
  return p;
}

bool same_grid(const Grid& a, const Grid& b) {
  return a.size == b.size && (a.spacing - b.spacing).norm() < 1e-3 && (a.origin - b.origin).norm() < 1e-2;
}

void run(StageContext& ctx) {
  const auto& params = ctx.params();
  LabelsOptions opt;
  opt.completion = to_params(params);
  opt.allow_partial = params["allow_partial"];
  opt.unknown_as_soft_tissue = params["unknown_as_soft_tissue"];
  if (ctx.has_input("ct") && ctx.has_input("ct_dicom")) throw UsageError("give --ct or --ct_dicom, not both");

  const fs::path seg_file = ctx.input("segmentation");
  std::string orientation;
  const Volume<std::int32_t> seg = imaging::read_label_image(seg_file, &orientation);
  log::info("{}: {} x {} x {} voxels, {} orientation", seg_file.string(), seg.grid.size[0], seg.grid.size[1], seg.grid.size[2], orientation);
  std::optional<Volume<float>> ct;
  if (ctx.has_input("ct") || ctx.has_input("ct_dicom")) {
    const fs::path ct_path = ctx.has_input("ct") ? ctx.input("ct") : ctx.input("ct_dicom");
    ct = imaging::read_intensity_image(ct_path);
    if (!same_grid(ct->grid, seg.grid)) {
      if (!params["resample_ct"].get<bool>())
        throw InputError(fmt::format("{} and {} are on different grids ({}x{}x{} vs {}x{}x{} voxels); set resample_ct to resample the CT",
                                     ct_path.string(), seg_file.string(), ct->grid.size[0], ct->grid.size[1], ct->grid.size[2],
                                     seg.grid.size[0], seg.grid.size[1], seg.grid.size[2]));
      ct = imaging::resample_linear(*ct, seg.grid, -1000.f);
    }
  }
  const LabelMap map = ctx.has_input("label_map") ? read_label_map(ctx.input("label_map")) : totalsegmentator_map();
  LabelsResult r;
  try {
    r = build_tissue_labels(seg, ct ? &*ct : nullptr, map, opt);
  } catch (const InputError& e) {
    throw InputError(seg_file.string() + ": " + e.what());
  }
  if (!r.missing.empty()) {
    std::string list;
    for (const auto& m : r.missing) list += (list.empty() ? "" : ", ") + m;
    log::warn("missing (allow_partial): {}", list);
  }
  for (const auto& c : r.report["checks"])
    if (!c["passed"].get<bool>()) log::warn("check failed: {}: {}", c["check"].get<std::string>(), c["detail"].get<std::string>());
  r.report["input"] = {{"segmentation", seg_file.filename().string()}, {"orientation", orientation}};

  imaging::write_labels(r.tissue, ctx.output("tissue"));
  std::vector<std::uint8_t> ids;
  {
    std::vector<char> seen(256, 0);
    for (auto l : r.tissue.data) seen[l] = 1;
    for (int id = 1; id < 256; ++id)
      if (seen[static_cast<std::size_t>(id)]) ids.push_back(static_cast<std::uint8_t>(id));
  }
  write_file_atomic(ctx.output("labels"), schema::labels_json(ids).dump(1) + "\n");
  if (ctx.has_output("report")) write_file_atomic(ctx.output("report"), r.report.dump(1) + "\n");
  if (ctx.has_output("overlays")) {
    const fs::path dir = ctx.output("overlays");
    Volume<std::int16_t> ct16;
    if (r.ct) {
      ct16 = Volume<std::int16_t>(r.tissue.grid);
      for (std::size_t v = 0; v < ct16.data.size(); ++v) ct16.data[v] = static_cast<std::int16_t>(std::clamp(r.ct->data[v], -1024.f, 3071.f));
    }
    const Volume<std::int16_t>* under = r.ct ? &ct16 : nullptr;
    const Grid& g = r.tissue.grid;
    const Eigen::Vector3d mid = g.origin + 0.5 * Eigen::Vector3d((g.size[0] - 1) * g.spacing.x(), (g.size[1] - 1) * g.spacing.y(), (g.size[2] - 1) * g.spacing.z());
    render::write_slice_png(r.tissue, under, render::Plane::Axial, mid.z(), schema::tissue_colour, dir / "axial.png");
    render::write_slice_png(r.tissue, under, render::Plane::Coronal, mid.y(), schema::tissue_colour, dir / "coronal.png");
    render::write_slice_png(r.tissue, under, render::Plane::Sagittal, mid.x() - 0.2 * (g.size[0] - 1) * g.spacing.x(), schema::tissue_colour,
                            dir / "sagittal_right.png");
    render::write_slice_png(r.tissue, nullptr, render::Plane::Coronal, mid.y() + 0.15 * (g.size[1] - 1) * g.spacing.y(), schema::tissue_colour,
                            dir / "coronal_dorsal_labels.png");
    // the right chest wall seen from the side: ribs in section, intercostal layers between them
    double wall_x = mid.x();
    {
      std::size_t best = 0;
      for (int i = 0; i < g.size[0] / 2; ++i) {
        std::size_t n = 0;
        for (int k = 0; k < g.size[2]; ++k)
          for (int j = 0; j < g.size[1]; ++j) n += schema::is_intercostal(r.tissue.at(i, j, k));
        if (n > best) {
          best = n;
          wall_x = g.point(i, 0, 0).x();
        }
      }
    }
    render::write_slice_png(r.tissue, nullptr, render::Plane::Sagittal, wall_x, schema::tissue_colour, dir / "sagittal_right_chest_wall_labels.png");
  }
}

}  // namespace

int main(int argc, char** argv) { return run_stage(labels_stage_spec(), argc, argv, run); }

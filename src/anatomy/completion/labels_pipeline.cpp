#include "anatomy/completion/labels_pipeline.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "anatomy/completion/volume_ops.h"
#include "anatomy/label_schema.h"
#include "core/error.h"
#include "core/log.h"
#include "imaging/reorient.h"

namespace pneuma::completion {

namespace {

bool thoracic(std::uint8_t l) {
  return schema::is_lung(l) || schema::is_rib(l) || schema::is_cartilage(l) || l == kUnassignedCartilage || l == kUnnumberedRib ||
         l == schema::kSternum || l == schema::kHeart || (schema::is_vertebra(l) && l <= schema::vertebra(12));
}

// Box of the thoracic structures, grown by the margin and extended below the lungs.
Grid crop_grid(const LabelVolume& l, const CompletionParams& p, std::array<int, 3>& lo_out) {
  const Grid& g = l.grid;
  std::array<int, 3> lo{g.size[0], g.size[1], g.size[2]}, hi{-1, -1, -1};
  int lung_low = g.size[2];
  for (std::size_t v = 0; v < l.data.size(); ++v) {
    if (!thoracic(l.data[v])) continue;
    const auto c = voxel_of(g, v);
    for (std::size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
    if (schema::is_lung(l.data[v])) lung_low = std::min(lung_low, c[2]);
  }
  if (hi[0] < 0) throw InputError("the segmentation holds none of the thoracic structures Pneuma models (lungs, ribs, sternum, heart, vertebrae)");
  for (std::size_t a = 0; a < 3; ++a) {
    const int m = static_cast<int>(std::ceil(p.crop_margin / g.spacing[static_cast<Eigen::Index>(a)]));
    lo[a] = std::max(0, lo[a] - m);
    hi[a] = std::min(g.size[a] - 1, hi[a] + m);
  }
  if (lung_low < g.size[2])
    lo[2] = std::max(0, std::min(lo[2], lung_low - static_cast<int>(std::ceil(p.abdomen_extent / g.spacing.z()))));
  Grid out;
  for (std::size_t a = 0; a < 3; ++a) out.size[a] = hi[a] - lo[a] + 1;
  out.spacing = g.spacing;
  out.origin = g.point(lo[0], lo[1], lo[2]);
  lo_out = lo;
  return out;
}

template <typename T>
Volume<T> crop(const Volume<T>& in, const Grid& sub, const std::array<int, 3>& lo) {
  Volume<T> out(sub);
  for (int k = 0; k < sub.size[2]; ++k)
    for (int j = 0; j < sub.size[1]; ++j)
      for (int i = 0; i < sub.size[0]; ++i) out.at(i, j, k) = in.at(i + lo[0], j + lo[1], k + lo[2]);
  return out;
}

}  // namespace

std::vector<std::string> missing_structures(const LabelVolume& tissue) {
  std::map<std::uint8_t, std::size_t> n;
  for (auto l : tissue.data) ++n[l];
  std::vector<std::string> missing;
  auto need = [&](std::uint8_t id) {
    if (!n[id]) missing.push_back(schema::label_name(id));
  };
  need(schema::kLungLeft);
  need(schema::kLungRight);
  need(schema::kHeart);
  need(schema::kSternum);
  for (int side : {1, -1})
    for (int k = 1; k <= 12; ++k) need(schema::rib(side, k));
  for (int side : {1, -1})
    for (int k = 1; k <= 10; ++k)
      if (n[schema::rib(side, k)]) need(schema::cartilage(side, k));
  for (int k = 1; k <= 12; ++k) need(schema::vertebra(k));
  return missing;
}

nlohmann::json check_tissue_labels(const LabelVolume& t) {
  const Grid& g = t.grid;
  nlohmann::json checks = nlohmann::json::array();
  auto add = [&](const std::string& name, bool ok, const std::string& detail) {
    checks.push_back({{"check", name}, {"passed", ok}, {"detail", detail}});
  };
  std::map<std::uint8_t, std::size_t> n;
  for (auto l : t.data) ++n[l];
  // each rib one piece
  std::string broken;
  for (int side : {1, -1})
    for (int k = 1; k <= 12; ++k) {
      const std::uint8_t id = schema::rib(side, k);
      if (!n[id]) continue;
      std::vector<std::size_t> sizes;
      components(g, mask_where(t, [&](std::uint8_t l) { return l == id; }), sizes);
      if (sizes.size() != 1) broken += fmt::format("{}{} ({} pieces)", broken.empty() ? "" : ", ", schema::label_name(id), sizes.size());
    }
  add("each rib connected", broken.empty(), broken.empty() ? "every rib present is one 6-connected piece" : broken);
  // each interspace with both ribs has both layers
  std::string thin;
  int interspaces = 0;
  for (int side : {1, -1})
    for (int k = 1; k <= 11; ++k) {
      if (!n[schema::rib(side, k)] || !n[schema::rib(side, k + 1)]) continue;
      ++interspaces;
      const bool ext = n[schema::external_intercostal(side, k)] > 0;
      const bool in = n[schema::internal_intercostal(side, k)] + n[schema::parasternal_intercostal(side, k)] > 0;
      if (!ext || !in)
        thin += fmt::format("{}{} {} lacks {}", thin.empty() ? "" : "; ", side > 0 ? "left" : "right", k, !ext ? "the external layer" : "the internal layer");
    }
  add("each interspace has both layers", thin.empty(), thin.empty() ? fmt::format("{} interspaces", interspaces) : thin);
  // the diaphragm separates thorax from abdomen
  std::size_t contacts = 0;
  for (std::size_t v = 0; v < t.data.size(); ++v) {
    if (t.data[v] != schema::kAbdomen) continue;
    const auto c = voxel_of(g, v);
    for (const auto& d : kFaces) {
      const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
      if (!g.contains(a, b, e)) continue;
      const std::uint8_t l = t.at(a, b, e);
      if (schema::is_lung(l) || l == schema::kPleuraLeft || l == schema::kPleuraRight || l == schema::kHeart) ++contacts;
    }
  }
  const bool have_diaphragm = n[schema::kDiaphragmCostal] + n[schema::kCentralTendon] > 0;
  add("diaphragm closed", have_diaphragm && contacts == 0,
      !have_diaphragm ? "no diaphragm" : fmt::format("{} faces where the abdomen touches lung, pleura or heart", contacts));
  // pleural coverage of the lung surface
  std::size_t faces = 0, covered = 0;
  for (std::size_t v = 0; v < t.data.size(); ++v) {
    if (!schema::is_lung(t.data[v])) continue;
    const auto c = voxel_of(g, v);
    for (const auto& d : kFaces) {
      const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
      const std::uint8_t l = g.contains(a, b, e) ? t.at(a, b, e) : schema::kBackground;
      if (schema::is_lung(l)) continue;
      ++faces;
      covered += l == schema::kPleuraLeft || l == schema::kPleuraRight;
    }
  }
  const double coverage = faces ? static_cast<double>(covered) / static_cast<double>(faces) : 0.0;
  add("pleural layer covers the lungs", coverage >= 0.95, fmt::format("{:.1f} % of the lung surface", 100 * coverage));
  return checks;
}

LabelsResult build_tissue_labels(const Volume<std::int32_t>& seg, const Volume<float>* ct, const LabelMap& map,
                                 const LabelsOptions& opt) {
  const CompletionParams& p = opt.completion;
  LabelsResult r;
  ImportResult imported = apply_label_map(seg, map);
  if (imported.source_counts.empty()) throw InputError("the segmentation is empty (every voxel is 0)");
  if (!imported.unknown.empty()) {
    std::string ids;
    for (auto id : imported.unknown) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    if (!opt.unknown_as_soft_tissue)
      throw InputError(fmt::format("label ids unknown to the map ({}): {}; give a --label_map, or set unknown_as_soft_tissue", map.name, ids));
    for (std::size_t v = 0; v < seg.data.size(); ++v)
      if (imported.unknown.count(seg.data[v])) imported.labels.data[v] = schema::kSoftTissue;
  }
  std::vector<std::string> notes = number_ribs(imported.labels);
  // crop, then resample
  std::array<int, 3> lo{};
  const Grid sub = crop_grid(imported.labels, p, lo);
  LabelVolume labels = imaging::resample_nearest(crop(imported.labels, sub, lo), p.spacing);
  if (ct) r.ct = imaging::resample_linear(*ct, labels.grid, -1000.f);
  for (auto& n : assign_cartilages(labels)) notes.push_back(n);
  // what the segmentation gave, before completion
  std::map<std::uint8_t, std::size_t> imported_count;
  for (auto l : labels.data) ++imported_count[l];
  for (auto& n : build_missing_cartilage(labels, p)) notes.push_back(n);
  if (p.lung_smoothing > 0) smooth_lungs(labels, p.lung_smoothing);
  add_pleura(labels, p);
  const std::vector<char> body = body_mask(labels, r.ct ? &*r.ct : nullptr, p);
  log::info("intercostal layers");
  const nlohmann::json ic = add_intercostals(labels, body, p);
  log::info("diaphragm and abdomen");
  const nlohmann::json dia = add_diaphragm_and_abdomen(labels, body, p);
  fill_soft_tissue(labels, body);
  nlohmann::json mediastinum = nlohmann::json::object();
  if (p.mediastinum || p.endothoracic_depth > 0) mediastinum = add_mediastinum(labels, p);

  r.missing = missing_structures(labels);
  if (!r.missing.empty() && !opt.allow_partial) {
    std::string list;
    for (const auto& m : r.missing) list += (list.empty() ? "" : ", ") + m;
    throw InputError("required structures are missing: " + list + " (set allow_partial to build what exists)");
  }
  // report
  std::map<std::uint8_t, std::size_t> count;
  for (auto l : labels.data) ++count[l];
  nlohmann::json volumes = nlohmann::json::object();
  const double vv = labels.grid.voxel_volume() / 1000;
  for (const auto& [id, c] : count) {
    if (id == schema::kBackground) continue;
    volumes[schema::label_name(id)] = {{"id", id},
                                       {"ml", std::round(c * vv * 100) / 100},
                                       {"origin", imported_count.count(id) ? "imported" : "derived"}};
  }
  r.report["map"] = map.name;
  r.report["grid"] = {{"size", {labels.grid.size[0], labels.grid.size[1], labels.grid.size[2]}},
                      {"spacing_mm", {labels.grid.spacing.x(), labels.grid.spacing.y(), labels.grid.spacing.z()}},
                      {"origin_mm", {labels.grid.origin.x(), labels.grid.origin.y(), labels.grid.origin.z()}},
                      {"orientation", "LPS"}};
  r.report["volumes"] = volumes;
  r.report["missing"] = r.missing;
  r.report["notes"] = notes;
  r.report["intercostals"] = ic;
  r.report["diaphragm"] = dia;
  r.report["mediastinum"] = mediastinum;
  r.report["checks"] = check_tissue_labels(labels);
  r.tissue = std::move(labels);
  return r;
}

}  // namespace pneuma::completion

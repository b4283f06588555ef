// The soft tissue that closes the pleural cavities. A breathing scenario that leaves soft
// tissue out (it is most of the body's elements) would leave the pleural layers' faces free
// where they meet it, and the lungs would follow the diaphragm by changing shape instead of
// filling (docs/breathing.md). Two rules:
//  - mediastinum, per axial slice up to the top of the sternum (the thoracic inlet): the
//    soft-tissue voxels inside the convex hull of the lungs, their pleural layers and the
//    heart, and ventral of the vertebrae's centre (the spinal canal and the back muscles stay
//    soft tissue). Above the inlet the hull of the two apices would span the neck, and its
//    area would jump with the slice an apex ends in;
//  - endothoracic: the soft tissue within endothoracic_depth of a pleural layer that is not
//    mediastinum, the chest wall's inner lining between the pleura and the ribs (and the
//    intercostal gaps beside the spine, which have no muscle layer).
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/volume_ops.h"
#include "core/convex_hull_2d.h"
#include "core/distance_transform.h"
#include "anatomy/label_schema.h"

namespace pneuma::completion {

namespace {

bool bounds_the_cavity(std::uint8_t l) {
  return schema::is_lung(l) || l == schema::kPleuraLeft || l == schema::kPleuraRight || l == schema::kHeart;
}

// What the pleural layers face outwards (not lung, not pleura), as fractions of their outer
// voxel faces by tissue: whatever is soft tissue there is a hole in the cavity's wall when a
// scenario leaves soft tissue out.
nlohmann::json pleura_outer_faces(const LabelVolume& labels) {
  const Grid& g = labels.grid;
  std::map<std::string, std::size_t> by_tissue;
  std::size_t total = 0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const std::uint8_t l = labels.data[g.index(i, j, k)];
        if (l != schema::kPleuraLeft && l != schema::kPleuraRight) continue;
        for (const auto& d : kFaces) {
          const int a = i + d[0], b = j + d[1], c = k + d[2];
          const std::uint8_t n = g.contains(a, b, c) ? labels.data[g.index(a, b, c)] : schema::kBackground;
          if (schema::is_lung(n) || n == schema::kPleuraLeft || n == schema::kPleuraRight) continue;
          const auto info = schema::describe(n);
          ++by_tissue[info ? schema::material_group(info->tissue) : "unknown"];
          ++total;
        }
      }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [tissue, n] : by_tissue) out[tissue] = std::round(1e4 * static_cast<double>(n) / static_cast<double>(total)) / 1e4;
  return out;
}

}  // namespace

nlohmann::json add_mediastinum(LabelVolume& labels, const CompletionParams& p) {
  const Grid& g = labels.grid;
  std::size_t voxels = 0;
  int k_lo = g.size[2], k_hi = -1;
  int inlet = g.size[2] - 1;  // the highest sternum slice (+k is cranial)
  for (int k = g.size[2] - 1; k >= 0; --k) {
    bool sternum = false;
    for (int j = 0; j < g.size[1] && !sternum; ++j)
      for (int i = 0; i < g.size[0] && !sternum; ++i) sternum = labels.data[g.index(i, j, k)] == schema::kSternum;
    if (sternum) {
      inlet = k;
      break;
    }
  }
  for (int k = 0; k <= inlet && p.mediastinum; ++k) {
    // the cavity's outline: the first and last bounding voxel of each row is enough for the hull
    std::vector<Eigen::Vector2d> outline;  // (i, j) voxel indices in the slice
    double vertebra_j = 0;
    std::size_t vertebra_n = 0;
    for (int j = 0; j < g.size[1]; ++j) {
      int first = -1, last = -1;
      for (int i = 0; i < g.size[0]; ++i) {
        const std::uint8_t l = labels.data[g.index(i, j, k)];
        if (bounds_the_cavity(l)) {
          if (first < 0) first = i;
          last = i;
        }
        if (schema::is_vertebra(l)) vertebra_j += j, ++vertebra_n;
      }
      if (first >= 0) outline.emplace_back(first, j), outline.emplace_back(last, j);
    }
    const auto hull = convex_hull_2d(std::move(outline));
    if (hull.size() < 3) continue;
    // +j is dorsal (LPS): nothing dorsal of the vertebrae's centre in this slice
    const double dorsal_limit = vertebra_n ? vertebra_j / static_cast<double>(vertebra_n) : g.size[1];
    for (int j = 0; j < g.size[1] && j <= dorsal_limit; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        auto& l = labels.data[g.index(i, j, k)];
        if (l != schema::kSoftTissue || !inside_convex_polygon(hull, Eigen::Vector2d(i, j))) continue;
        l = schema::kMediastinum;
        ++voxels;
        k_lo = std::min(k_lo, k), k_hi = std::max(k_hi, k);
      }
  }
  nlohmann::json report = {{"ml", std::round(static_cast<double>(voxels) * g.voxel_volume() / 10) / 100}};
  if (voxels)
    report["z_range_mm"] = {std::round(g.point(0, 0, k_lo).z() * 10) / 10, std::round(g.point(0, 0, k_hi).z() * 10) / 10};
  std::size_t lining = 0;
  if (p.endothoracic_depth > 0) {
    std::vector<char> pleura(labels.data.size());
    for (std::size_t v = 0; v < pleura.size(); ++v) pleura[v] = labels.data[v] == schema::kPleuraLeft || labels.data[v] == schema::kPleuraRight;
    const Volume<float> d = distance_to(g, pleura);
    for (std::size_t v = 0; v < pleura.size(); ++v)
      if (labels.data[v] == schema::kSoftTissue && d.data[v] <= p.endothoracic_depth) labels.data[v] = schema::kEndothoracic, ++lining;
  }
  report["endothoracic_ml"] = std::round(static_cast<double>(lining) * g.voxel_volume() / 10) / 100;
  report["pleura_outer_faces"] = pleura_outer_faces(labels);
  return report;
}

}  // namespace pneuma::completion

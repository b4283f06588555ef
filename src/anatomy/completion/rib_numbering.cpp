#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/label_import.h"
#include "anatomy/completion/volume_ops.h"
#include "anatomy/label_schema.h"

namespace pneuma::completion {

std::vector<std::string> number_ribs(LabelVolume& labels) {
  std::vector<std::string> notes;
  const Grid& g = labels.grid;
  const auto mask = mask_where(labels, [](std::uint8_t l) { return l == kUnnumberedRib; });
  std::vector<std::size_t> sizes;
  const auto comp = components(g, mask, sizes);
  if (sizes.empty()) return notes;
  // Midline and vertebra levels.
  double mid_x = 0, n = 0;
  std::map<int, std::pair<double, double>> level;  // vertebra index -> (sum z, count)
  for (std::size_t v = 0; v < labels.data.size(); ++v)
    if (schema::is_vertebra(labels.data[v])) {
      const auto c = voxel_of(g, v);
      const auto p = g.point(c[0], c[1], c[2]);
      mid_x += p.x();
      ++n;
      auto& L = level[labels.data[v] - 19];
      L.first += p.z();
      L.second += 1;
    }
  if (n > 0) mid_x /= n;
  else mid_x = g.origin.x() + 0.5 * (g.size[0] - 1) * g.spacing.x();
  const std::size_t largest = *std::max_element(sizes.begin(), sizes.end());
  struct Piece { int comp; int side; Eigen::Vector3d medial; double z; };
  std::vector<Piece> pieces;
  std::vector<Eigen::Vector3d> sum(sizes.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> medial(sizes.size(), Eigen::Vector3d::Constant(1e30));
  for (std::size_t v = 0; v < labels.data.size(); ++v) {
    if (comp[v] < 0) continue;
    const auto c = voxel_of(g, v);
    const auto p = g.point(c[0], c[1], c[2]);
    sum[static_cast<std::size_t>(comp[v])] += p;
    auto& m = medial[static_cast<std::size_t>(comp[v])];
    if (std::abs(p.x() - mid_x) < std::abs(m.x() - mid_x)) m = p;
  }
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    if (sizes[c] < std::max<std::size_t>(10, largest / 50)) continue;  // specks: left as soft tissue
    const Eigen::Vector3d centroid = sum[c] / static_cast<double>(sizes[c]);
    pieces.push_back({static_cast<int>(c), centroid.x() > mid_x ? 1 : -1, medial[c], medial[c].z()});
  }
  std::map<int, std::uint8_t> comp_label;
  for (int side : {-1, 1}) {
    std::vector<Piece*> mine;
    for (auto& p : pieces)
      if (p.side == side) mine.push_back(&p);
    std::sort(mine.begin(), mine.end(), [](const Piece* a, const Piece* b) { return a->z > b->z; });
    for (std::size_t r = 0; r < mine.size(); ++r) {
      int index = static_cast<int>(r) + 1;
      if (!level.empty()) {
        // the thoracic vertebra whose mean height is nearest the rib's head
        double best = 1e30;
        for (const auto& [vi, zs] : level) {
          if (vi > 12) continue;
          const double d = std::abs(zs.first / zs.second - mine[r]->z);
          if (d < best) {
            best = d;
            index = vi;
          }
        }
      }
      index = std::clamp(index, 1, 12);
      comp_label[mine[r]->comp] = schema::rib(side, index);
    }
  }
  if (level.empty()) notes.push_back("ribs numbered cranio-caudally from 1 (no vertebrae to anchor the numbering)");
  for (std::size_t v = 0; v < labels.data.size(); ++v) {
    if (labels.data[v] != kUnnumberedRib) continue;
    const auto it = comp_label.find(comp[v]);
    labels.data[v] = it == comp_label.end() ? schema::kSoftTissue : it->second;
  }
  notes.push_back(fmt::format("split one rib label into {} ribs by connected components", comp_label.size()));
  return notes;
}

}  // namespace pneuma::completion

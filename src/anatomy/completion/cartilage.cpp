#include <algorithm>
#include <cmath>
#include <deque>

#include <fmt/format.h>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/label_import.h"
#include "anatomy/completion/volume_ops.h"
#include "anatomy/label_schema.h"

namespace pneuma::completion {

std::vector<std::string> assign_cartilages(LabelVolume& labels) {
  const Grid& g = labels.grid;
  // Multi-source breadth-first growth through the cartilage, from the voxels touching each rib:
  // each cartilage voxel goes to the rib it is reached from first.
  std::deque<std::size_t> q;
  for (std::size_t v = 0; v < labels.data.size(); ++v) {
    if (labels.data[v] != kUnassignedCartilage) continue;
    const auto c = voxel_of(g, v);
    for (const auto& d : kFaces) {
      const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
      if (!g.contains(a, b, e)) continue;
      const std::uint8_t l = labels.at(a, b, e);
      if (schema::is_rib(l)) {
        const auto info = schema::describe(l);
        labels.data[v] = schema::cartilage(info->side, info->index);
        q.push_back(v);
        break;
      }
    }
  }
  while (!q.empty()) {
    const std::size_t v = q.front();
    q.pop_front();
    const auto c = voxel_of(g, v);
    for (const auto& d : kFaces) {
      const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
      if (!g.contains(a, b, e)) continue;
      const std::size_t n = g.index(a, b, e);
      if (labels.data[n] == kUnassignedCartilage) {
        labels.data[n] = labels.data[v];
        q.push_back(n);
      }
    }
  }
  std::size_t orphans = 0;
  for (auto& l : labels.data)
    if (l == kUnassignedCartilage) {
      l = schema::kSoftTissue;
      ++orphans;
    }
  std::vector<std::string> notes;
  if (orphans) notes.push_back(fmt::format("{} costal-cartilage voxels touch no rib: made soft tissue", orphans));
  return notes;
}

namespace {

// The end of a rib away from the spine: the voxel geodesically farthest from the rib's most
// medial voxel.
std::optional<Eigen::Vector3d> ventral_end(const LabelVolume& labels, std::uint8_t rib, double mid_x) {
  const Grid& g = labels.grid;
  std::size_t start = labels.data.size();
  double best = 1e30;
  for (std::size_t v = 0; v < labels.data.size(); ++v)
    if (labels.data[v] == rib) {
      const auto c = voxel_of(g, v);
      const double d = std::abs(g.point(c[0], c[1], c[2]).x() - mid_x);
      if (d < best) {
        best = d;
        start = v;
      }
    }
  if (start == labels.data.size()) return std::nullopt;
  std::vector<int> dist(labels.data.size(), -1);
  std::deque<std::size_t> q{start};
  dist[start] = 0;
  std::size_t far = start;
  while (!q.empty()) {
    const std::size_t v = q.front();
    q.pop_front();
    if (dist[v] > dist[far]) far = v;
    const auto c = voxel_of(g, v);
    for (const auto& d : kFaces) {
      const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
      if (!g.contains(a, b, e)) continue;
      const std::size_t n = g.index(a, b, e);
      if (labels.data[n] == rib && dist[n] < 0) {
        dist[n] = dist[v] + 1;
        q.push_back(n);
      }
    }
  }
  const auto c = voxel_of(g, far);
  return g.point(c[0], c[1], c[2]);
}

}  // namespace

std::vector<std::string> build_missing_cartilage(LabelVolume& labels, const CompletionParams& p) {
  std::vector<std::string> notes;
  if (!p.build_missing_cartilage) return notes;
  const Grid& g = labels.grid;
  std::map<std::uint8_t, std::size_t> count;
  double mid_x = 0, n = 0;
  std::vector<Eigen::Vector3d> sternum;
  for (std::size_t v = 0; v < labels.data.size(); ++v) {
    const std::uint8_t l = labels.data[v];
    ++count[l];
    const auto c = voxel_of(g, v);
    if (schema::is_vertebra(l)) {
      mid_x += g.point(c[0], c[1], c[2]).x();
      ++n;
    }
    if (l == schema::kSternum) sternum.push_back(g.point(c[0], c[1], c[2]));
  }
  mid_x = n > 0 ? mid_x / n : g.origin.x() + 0.5 * (g.size[0] - 1) * g.spacing.x();
  for (int side : {1, -1})
    for (int k = 1; k <= 10; ++k) {
      const std::uint8_t rib = schema::rib(side, k);
      if (!count[rib] || count[schema::cartilage(side, k)]) continue;
      const auto end = ventral_end(labels, rib, mid_x);
      if (!end) continue;
      // target: nearest sternum voxel (1-7) or nearest voxel of the cartilage/rib above (8-10)
      std::vector<Eigen::Vector3d> targets;
      if (k <= 7) {
        targets = sternum;
      } else {
        const std::uint8_t above_c = schema::cartilage(side, k - 1);
        for (std::size_t v = 0; v < labels.data.size(); ++v)
          if (labels.data[v] == above_c) {
            const auto c = voxel_of(g, v);
            targets.push_back(g.point(c[0], c[1], c[2]));
          }
      }
      if (targets.empty()) continue;
      const Eigen::Vector3d to = *std::min_element(targets.begin(), targets.end(), [&](const auto& a, const auto& b) {
        return (a - *end).squaredNorm() < (b - *end).squaredNorm();
      });
      if ((to - *end).norm() > 150) continue;  // implausibly far: leave it
      const std::uint8_t cart = schema::cartilage(side, k);
      const Eigen::Vector3d ab = to - *end;
      std::size_t made = 0;
      for (std::size_t v = 0; v < labels.data.size(); ++v) {
        const std::uint8_t l = labels.data[v];
        if (l != schema::kBackground && l != schema::kSoftTissue) continue;
        const auto c = voxel_of(g, v);
        const Eigen::Vector3d x = g.point(c[0], c[1], c[2]);
        const double t = std::clamp((x - *end).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        if ((x - (*end + t * ab)).norm() <= p.cartilage_radius) {
          labels.data[v] = cart;
          ++made;
        }
      }
      notes.push_back(fmt::format("built costal cartilage {} ({} voxels, {:.0f} mm) to the {}", schema::label_name(cart), made,
                                  ab.norm(), k <= 7 ? "sternum" : "cartilage above"));
    }
  return notes;
}

}  // namespace pneuma::completion

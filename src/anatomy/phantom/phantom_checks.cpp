#include "anatomy/phantom/phantom_checks.h"

#include <algorithm>
#include <deque>

#include <Eigen/LU>

#include "anatomy/phantom/ground_truth.h"
#include "anatomy/totalsegmentator_ids.h"

namespace pneuma::phantom {

namespace {
constexpr int kFace[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}

std::map<int, std::size_t> voxel_counts(const LabelVolume& labels) {
  std::map<int, std::size_t> out;
  for (auto v : labels.data)
    if (v) ++out[v];
  return out;
}

double lung_volume_ml(const LabelVolume& labels) {
  std::size_t n = 0;
  for (auto v : labels.data) n += ts::is_lung(v);
  return static_cast<double>(n) * labels.grid.voxel_volume() / 1000.0;
}

double lung_volume_change_ml(const DisplacementField& f, const LabelVolume& ref) {
  const Grid& g = f.grid;
  double grow = 0;
  for (int k = 1; k + 1 < g.size[2]; ++k)
    for (int j = 1; j + 1 < g.size[1]; ++j)
      for (int i = 1; i + 1 < g.size[0]; ++i) {
        if (!ts::is_lung(ref.at(i, j, k))) continue;
        Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
        for (int a = 0; a < 3; ++a) {
          int lo[3] = {i, j, k}, hi[3] = {i, j, k};
          lo[a] -= 1;
          hi[a] += 1;
          const bool lo_in = ts::is_lung(ref.at(lo[0], lo[1], lo[2]));
          const bool hi_in = ts::is_lung(ref.at(hi[0], hi[1], hi[2]));
          const Vec3f& c = f.at(i, j, k);
          if (lo_in == hi_in)
            F.col(a) += (f.at(hi[0], hi[1], hi[2]) - f.at(lo[0], lo[1], lo[2])).cast<double>() / (2 * g.spacing[a]);
          else if (hi_in)
            F.col(a) += (f.at(hi[0], hi[1], hi[2]) - c).cast<double>() / g.spacing[a];
          else
            F.col(a) += (c - f.at(lo[0], lo[1], lo[2])).cast<double>() / g.spacing[a];
        }
        grow += F.determinant() - 1;
      }
  return grow * g.voxel_volume() / 1000;
}

int connected_components(const LabelVolume& labels, int label) { return static_cast<int>(component_sizes(labels, label).size()); }

std::vector<std::size_t> component_sizes(const LabelVolume& labels, int label) {
  const Grid& g = labels.grid;
  std::vector<char> seen(labels.data.size(), 0);
  std::vector<std::size_t> sizes;
  std::deque<std::array<int, 3>> queue;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const std::size_t idx = g.index(i, j, k);
        if (labels.data[idx] != label || seen[idx]) continue;
        sizes.push_back(0);
        seen[idx] = 1;
        queue.push_back({i, j, k});
        while (!queue.empty()) {
          const auto c = queue.front();
          queue.pop_front();
          ++sizes.back();
          for (const auto& d : kFace) {
            const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
            if (!g.contains(a, b, e)) continue;
            const std::size_t n = g.index(a, b, e);
            if (labels.data[n] == label && !seen[n]) {
              seen[n] = 1;
              queue.push_back({a, b, e});
            }
          }
        }
      }
  std::sort(sizes.rbegin(), sizes.rend());
  return sizes;
}

double fraction_two_voxels_thick(const LabelVolume& labels, int label) {
  const Grid& g = labels.grid;
  auto is = [&](int i, int j, int k) { return g.contains(i, j, k) && labels.at(i, j, k) == label; };
  std::vector<char> eroded(labels.data.size(), 0);
  for (int k = 0; k + 1 < g.size[2]; ++k)
    for (int j = 0; j + 1 < g.size[1]; ++j)
      for (int i = 0; i + 1 < g.size[0]; ++i) {
        bool all = true;
        for (int c = 0; c < 8 && all; ++c) all = is(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        eroded[g.index(i, j, k)] = all;
      }
  std::size_t total = 0, kept = 0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        if (labels.at(i, j, k) != label) continue;
        ++total;
        bool in = false;
        for (int c = 0; c < 8 && !in; ++c) {
          const int a = i - (c & 1), b = j - ((c >> 1) & 1), e = k - ((c >> 2) & 1);
          in = g.contains(a, b, e) && eroded[g.index(a, b, e)];
        }
        kept += in;
      }
  return total ? static_cast<double>(kept) / static_cast<double>(total) : 0.0;
}

bool labels_touch(const LabelVolume& labels, int a, int b) {
  const Grid& g = labels.grid;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        if (labels.at(i, j, k) != a) continue;
        for (const auto& d : kFace) {
          const int x = i + d[0], y = j + d[1], z = k + d[2];
          if (g.contains(x, y, z) && labels.at(x, y, z) == b) return true;
        }
      }
  return false;
}

nlohmann::json phantom_report(const ThoraxModel& model, const LabelVolume& labels) {
  nlohmann::json r;
  const Grid& g = labels.grid;
  r["grid"] = {{"size", {g.size[0], g.size[1], g.size[2]}},
               {"spacing_mm", {g.spacing.x(), g.spacing.y(), g.spacing.z()}},
               {"origin_mm", {g.origin.x(), g.origin.y(), g.origin.z()}},
               {"orientation", "LPS"}};
  const double vv = g.voxel_volume() / 1000.0;
  nlohmann::json volumes = nlohmann::json::object();
  double lungs = 0;
  for (const auto& [label, n] : voxel_counts(labels)) {
    volumes[ts::label_name(label)] = {{"id", label}, {"voxels", n}, {"ml", std::round(n * vv * 10) / 10}};
    if (ts::is_lung(label)) lungs += n * vv;
  }
  r["volumes"] = volumes;
  r["lungs_total_ml"] = std::round(lungs * 10) / 10;
  const Vec3 lo = model.box_min(), hi = model.box_max();
  r["body_extent_mm"] = {{"left_right", hi.x() - lo.x()}, {"dorsal_ventral", hi.y() - lo.y()}, {"cranio_caudal", hi.z() - lo.z()}};
  nlohmann::json ribs = nlohmann::json::array();
  for (const auto& rb : model.ribs()) {
    const int id = ts::rib(rb.side, rb.index);
    ribs.push_back({{"label", id}, {"name", ts::label_name(id)}, {"components", component_sizes(labels, id)},
                    {"two_voxel_fraction", std::round(fraction_two_voxels_thick(labels, id) * 1000) / 1000},
                    {"neck_axis_angle_to_midsagittal_deg", std::round(neck_axis_angle_to_midsagittal_deg(rb) * 100) / 100},
                    {"arc_length_mm", std::round(rb.arc_length)}});
  }
  r["ribs"] = ribs;
  const Vec3 ra = model.right_dome_apex(), la = model.left_dome_apex();
  r["diaphragm"] = {{"right_apex", {ra.x(), ra.y(), ra.z()}}, {"left_apex", {la.x(), la.y(), la.z()}},
                    {"right_above_left_mm", ra.z() - la.z()}};
  r["sternum"] = {{"top_z", model.sternum_top_z()}, {"bottom_z", model.sternum_bottom_z()},
                  {"manubrium_mm", model.sternum_top_z() - model.manubrium_bottom_z()},
                  {"manubrium_and_body_mm", model.sternum_top_z() - model.xiphoid_top_z()}};
  return r;
}

}  // namespace pneuma::phantom

namespace pneuma::phantom {

std::size_t keep_largest_components(LabelVolume& labels) {
  const Grid& g = labels.grid;
  std::vector<int> comp(labels.data.size(), -1);
  std::vector<std::size_t> size;
  std::vector<int> comp_label;
  std::deque<std::size_t> queue;
  for (std::size_t start = 0; start < labels.data.size(); ++start) {
    if (!labels.data[start] || comp[start] >= 0) continue;
    const int id = static_cast<int>(size.size());
    size.push_back(0);
    comp_label.push_back(labels.data[start]);
    comp[start] = id;
    queue.push_back(start);
    while (!queue.empty()) {
      const std::size_t v = queue.front();
      queue.pop_front();
      ++size.back();
      const int i = static_cast<int>(v % static_cast<std::size_t>(g.size[0]));
      const int j = static_cast<int>((v / static_cast<std::size_t>(g.size[0])) % static_cast<std::size_t>(g.size[1]));
      const int k = static_cast<int>(v / (static_cast<std::size_t>(g.size[0]) * static_cast<std::size_t>(g.size[1])));
      for (const auto& d : kFace) {
        const int a = i + d[0], b = j + d[1], c = k + d[2];
        if (!g.contains(a, b, c)) continue;
        const std::size_t n = g.index(a, b, c);
        if (comp[n] < 0 && labels.data[n] == labels.data[start]) {
          comp[n] = id;
          queue.push_back(n);
        }
      }
    }
  }
  std::map<int, int> best;  // label -> largest component
  for (int c = 0; c < static_cast<int>(size.size()); ++c) {
    auto it = best.find(comp_label[static_cast<std::size_t>(c)]);
    if (it == best.end() || size[static_cast<std::size_t>(c)] > size[static_cast<std::size_t>(it->second)])
      best[comp_label[static_cast<std::size_t>(c)]] = c;
  }
  // The costal-cartilage label holds many cartilages: there only specks go.
  auto keep = [&](std::size_t v) {
    const int c = comp[v];
    if (labels.data[v] == ts::kCostalCartilages) return size[static_cast<std::size_t>(c)] >= 4;
    return best[labels.data[v]] == c;
  };
  std::size_t removed = 0;
  for (std::size_t v = 0; v < labels.data.size(); ++v)
    if (labels.data[v] && !keep(v)) {
      labels.data[v] = 0;
      ++removed;
    }
  return removed;
}

}  // namespace pneuma::phantom

#include "measure/diaphragm_image_line.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace pneuma::measure {

namespace {

// The upper median (of an even count, the higher of the middle two).
double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The image's column at (x, y), bilinear between the four voxel columns around it: one value
// per voxel layer k (nullopt outside the image).
std::vector<std::optional<double>> column(const Volume<float>& ct, double x, double y) {
  const Grid& g = ct.grid;
  const Eigen::Vector3d c = g.continuous_index(Eigen::Vector3d(x, y, g.origin.z()));
  std::vector<std::optional<double>> v(static_cast<std::size_t>(g.size[2]));
  if (!(c.x() >= 0 && c.x() <= g.size[0] - 1 && c.y() >= 0 && c.y() <= g.size[1] - 1)) return v;
  const int i = std::min(static_cast<int>(c.x()), std::max(g.size[0] - 2, 0)), j = std::min(static_cast<int>(c.y()), std::max(g.size[1] - 2, 0));
  const double wx = g.size[0] > 1 ? c.x() - i : 0, wy = g.size[1] > 1 ? c.y() - j : 0;
  const int i1 = std::min(i + 1, g.size[0] - 1), j1 = std::min(j + 1, g.size[1] - 1);
  for (int k = 0; k < g.size[2]; ++k)
    v[static_cast<std::size_t>(k)] = (1 - wx) * (1 - wy) * ct.at(i, j, k) + wx * (1 - wy) * ct.at(i1, j, k) + (1 - wx) * wy * ct.at(i, j1, k) + wx * wy * ct.at(i1, j1, k);
  return v;
}

// One line. A lung-to-tissue step between layers k+1 (lung) and k (tissue) is a floor when
// the layers beyond the blur on either side are lung above and tissue below (their medians,
// against edge_hu: a vessel in the lung has lung under it). Its height is then the lung's
// share of the layers across the blur: z_top - sum of f_k h, f_k = (v_k - T) / (L - T) clamped
// to [0, 1], with L and T those medians. A blur and a partial-volume sampling keep that sum,
// so the height does not depend on where the edge falls between layers, as a level crossing
// of interpolated samples does (by up to a tenth of the voxel).
std::optional<double> floor_on_one_line(const Volume<float>& ct, double x, double y, double z_near, const LungFloorSettings& s) {
  const Grid& g = ct.grid;
  const double h = g.spacing.z();
  const auto v = column(ct, x, y);
  const int layers = g.size[2], blur = std::max(1, static_cast<int>(std::ceil(s.blur_mm / h))), run = std::max(1, static_cast<int>(std::ceil(s.run_mm / h)));
  std::optional<double> best;
  for (int k = blur + run; k + 1 + blur + run < layers; ++k) {
    const auto& below = v[static_cast<std::size_t>(k)];
    const auto& above = v[static_cast<std::size_t>(k + 1)];
    if (!below || !above || !(*above < s.edge_hu && *below >= s.edge_hu)) continue;
    // lung layers above the blur, tissue layers below it
    std::vector<double> lung, tissue;
    for (int r = 0; r < run; ++r) {
      const auto& a = v[static_cast<std::size_t>(k + 1 + blur + 1 + r)];
      const auto& b = v[static_cast<std::size_t>(k - blur - 1 - r)];
      if (!a || !b) break;
      lung.push_back(*a), tissue.push_back(*b);
    }
    if (static_cast<int>(lung.size()) < run) continue;
    const double L = median(lung), T = median(tissue);
    if (!(L < s.edge_hu && T >= s.edge_hu)) continue;
    // layers k - blur .. k + 1 + blur, each h thick, centred on its voxel
    const int lo = k - blur, hi = k + 1 + blur;
    double air = 0;
    for (int q = lo; q <= hi; ++q) air += std::clamp((*v[static_cast<std::size_t>(q)] - T) / (L - T), 0.0, 1.0);
    const double z = g.origin.z() + (hi + 0.5) * h - air * h;
    if (std::abs(z - z_near) > s.search_mm) continue;
    if (!best || std::abs(z - z_near) < std::abs(*best - z_near)) best = z;
  }
  return best;
}

}  // namespace

std::optional<double> lung_floor_on_vertical_line(const Volume<float>& ct, double x, double y, double z_near,
                                                  const LungFloorSettings& s) {
  // Lines spread evenly over a square of a few voxels around (x, y), averaged: each voxel
  // column's floor is quantised by the image's partial volume (and noisy), the square's mean
  // much less so; a planar floor's mean is its height at (x, y).
  const int n = std::max(1, s.footprint_lines);
  double sum = 0;
  int found = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double dx = ((a + 0.5) / n - 0.5) * s.footprint_voxels * ct.grid.spacing.x(), dy = ((b + 0.5) / n - 0.5) * s.footprint_voxels * ct.grid.spacing.y();
      if (const auto z = floor_on_one_line(ct, x + dx, y + dy, z_near, s)) sum += *z, ++found;
    }
  if (found < n * n) return std::nullopt;  // part of the footprint misses the floor: no clean edge here
  return sum / found;
}

}  // namespace pneuma::measure

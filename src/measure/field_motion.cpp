#include "measure/field_motion.h"

#include <cmath>

#include <Eigen/Dense>

#include "anatomy/label_schema.h"
#include "measure/lung_region.h"
#include "measure/tissue_lookup.h"

namespace pneuma::measure {

std::vector<std::optional<Eigen::Vector3d>> sample_field(const DisplacementField& field, const std::vector<Eigen::Vector3d>& points) {
  const Grid& g = field.grid;
  std::vector<std::optional<Eigen::Vector3d>> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d c = g.continuous_index(points[i]);
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside &= c[a] >= -0.5 && c[a] <= g.size[a] - 0.5;
    if (inside) out[i] = sample_trilinear(field, points[i]);
  }
  return out;
}

std::optional<double> field_lung_volume_change_ml(const DisplacementField& field, const LabelVolume& tissue) {
  const Grid& g = field.grid;
  double change = 0;
  bool any = false;
  auto u = [&](int i, int j, int k) { return field.at(i, j, k).cast<double>(); };
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const auto id = tissue_at(tissue, g.point(i, j, k));
        if (!id || !counts_as_lung(*id)) continue;
        any = true;
        Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
        const int idx[3] = {i, j, k};
        for (int d = 0; d < 3; ++d) {
          int lo[3] = {i, j, k}, hi[3] = {i, j, k};
          lo[d] = std::max(0, idx[d] - 1);
          hi[d] = std::min(g.size[d] - 1, idx[d] + 1);
          if (hi[d] == lo[d]) continue;
          F.col(d) += (u(hi[0], hi[1], hi[2]) - u(lo[0], lo[1], lo[2])) / ((hi[d] - lo[d]) * g.spacing[d]);
        }
        change += (F.determinant() - 1) * g.voxel_volume();
      }
  if (!any) return std::nullopt;
  return change / 1000;
}

}  // namespace pneuma::measure

#include "measure/field_error.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "anatomy/label_schema.h"
#include "measure/lung_region.h"
#include "measure/tissue_lookup.h"

namespace pneuma::measure {

bool in_lungs(std::uint8_t id) { return counts_as_lung(id); }
bool in_chest_wall(std::uint8_t id) {
  return schema::is_rib(id) || schema::is_cartilage(id) || id == schema::kSternum || schema::is_intercostal(id);
}

FieldError field_error(const DisplacementField& est, const DisplacementField& truth, const LabelVolume& tissue,
                       const std::function<bool(std::uint8_t)>& in_region) {
  const Grid& g = est.grid;
  std::vector<double> err;
  double true_sum = 0;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d p = g.point(i, j, k);
        const auto id = tissue_at(tissue, p);
        if (!id || !in_region(*id)) continue;
        const Eigen::Vector3d t = truth.grid == g ? Eigen::Vector3d(truth.at(i, j, k).cast<double>()) : sample_trilinear(truth, p);
        err.push_back((est.at(i, j, k).cast<double>() - t).norm());
        true_sum += t.norm();
      }
  FieldError r;
  r.voxels = err.size();
  if (err.empty()) return r;
  double sum = 0;
  for (double x : err) sum += x;
  r.mean_mm = sum / static_cast<double>(err.size());
  r.mean_true_mm = true_sum / static_cast<double>(err.size());
  std::sort(err.begin(), err.end());
  r.max_mm = err.back();
  r.p95_mm = err[static_cast<std::size_t>(0.95 * static_cast<double>(err.size() - 1))];
  return r;
}

nlohmann::json field_error_json(const FieldError& e) {
  auto r = [](double x) { return std::round(x * 1e4) / 1e4; };
  return {{"voxels", e.voxels}, {"mean_mm", r(e.mean_mm)}, {"p95_mm", r(e.p95_mm)}, {"max_mm", r(e.max_mm)}, {"mean_true_displacement_mm", r(e.mean_true_mm)}};
}

}  // namespace pneuma::measure

#include "anatomy/fibres/fragments.h"

#include <algorithm>
#include <cmath>

namespace pneuma::fibres {

namespace {
int layer_of(Muscle m) { return m == Muscle::External ? 1 : (m == Muscle::Internal || m == Muscle::Parasternal ? 2 : 0); }
}  // namespace

void assign_fragments(const MeshContext& ctx, const FibreParams& p, FibreModel& model) {
  const std::size_t n = ctx.mesh.tets.size();
  model.fragment.assign(n, 0);
  model.ventral.assign(n, 0);
  model.interspace_position.assign(n, 0);
  for (int layer : {1, 2})
    for (int side : {+1, -1}) {
      double lo = 1e9, hi = -1e9;
      int k_lo = 99, k_hi = 0;
      std::vector<double> angle(n, 0);
      for (std::size_t t = 0; t < n; ++t) {
        if (layer_of(model.muscle[t]) != layer || model.side[t] != side) continue;
        angle[t] = ctx.axis.angle_deg(ctx.centroid[t], side);
        lo = std::min(lo, angle[t]);
        hi = std::max(hi, angle[t]);
        k_lo = std::min(k_lo, model.interspace[t]);
        k_hi = std::max(k_hi, model.interspace[t]);
      }
      if (hi < lo) continue;
      for (std::size_t t = 0; t < n; ++t) {
        if (layer_of(model.muscle[t]) != layer || model.side[t] != side) continue;
        const double v = hi > lo ? (angle[t] - lo) / (hi - lo) : 0.0;
        model.ventral[t] = v;
        model.fragment[t] = std::clamp(1 + static_cast<int>(std::floor(v * p.fragments)), 1, p.fragments);
        model.interspace_position[t] = k_hi > k_lo ? static_cast<double>(model.interspace[t] - k_lo) / (k_hi - k_lo) : 0.0;
      }
    }
}

}  // namespace pneuma::fibres

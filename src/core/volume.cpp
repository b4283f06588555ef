#include "core/volume.h"

#include <algorithm>
#include <cmath>

namespace pneuma {

Eigen::Vector3d sample_trilinear(const DisplacementField& field, const Eigen::Vector3d& p) {
  const Grid& g = field.grid;
  Eigen::Vector3d c = g.continuous_index(p);
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double hi = std::max(0, g.size[a] - 1);
    c[a] = std::clamp(c[a], 0.0, hi);
    i0[a] = std::min(static_cast<int>(std::floor(c[a])), std::max(0, g.size[a] - 2));
    f[a] = c[a] - i0[a];
    if (g.size[a] == 1) { i0[a] = 0; f[a] = 0; }
  }
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double w = (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]);
        if (w == 0) continue;
        const int i = std::min(i0[0] + dx, g.size[0] - 1), j = std::min(i0[1] + dy, g.size[1] - 1),
                  k = std::min(i0[2] + dz, g.size[2] - 1);
        out += w * field.at(i, j, k).cast<double>();
      }
  return out;
}

}  // namespace pneuma

#pragma once
// The meshing tests' labelled image: a ball (label 2) of radius r_in inside a shell (label 1)
// out to r_out, centred in a cube of h-mm voxels with three voxels of background around it.
#include <cmath>

#include "core/volume.h"

namespace pneuma::test {

inline LabelVolume sphere_in_shell(double h, double r_in, double r_out, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  Grid g;
  const int n = static_cast<int>(std::ceil(2 * (r_out + 3 * h) / h));
  g.size = {n, n, n};
  g.spacing = Eigen::Vector3d::Constant(h);
  g.origin = origin;
  LabelVolume l(g, 0);
  const Eigen::Vector3d c = origin + Eigen::Vector3d::Constant(0.5 * (n - 1) * h);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double r = (g.point(i, j, k) - c).norm();
        l.at(i, j, k) = r <= r_in ? 2 : (r <= r_out ? 1 : 0);
      }
  return l;
}

}  // namespace pneuma::test

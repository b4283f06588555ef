#include "core/gaussian_blur.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"

namespace pneuma {

void gaussian_blur(Volume<float>& v, double sigma_mm) {
  if (sigma_mm <= 0) return;
  const Grid& g = v.grid;
  for (int axis = 0; axis < 3; ++axis) {
    const double s = sigma_mm / g.spacing[axis];
    if (s < 0.05) continue;
    const int r = std::max(1, static_cast<int>(std::ceil(3 * s)));
    std::vector<double> k(static_cast<std::size_t>(2 * r + 1));
    double total = 0;
    for (int i = -r; i <= r; ++i) total += (k[static_cast<std::size_t>(i + r)] = std::exp(-0.5 * i * i / (s * s)));
    for (auto& x : k) x /= total;
    std::vector<float> out(v.data.size());
    const int n = g.size[static_cast<std::size_t>(axis)];
    parallel_for(g.size[2], [&](int kz) {
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i) {
          int idx[3] = {i, j, kz};
          const int c = idx[axis];
          double acc = 0;
          for (int o = -r; o <= r; ++o) {
            idx[axis] = std::clamp(c + o, 0, n - 1);
            acc += k[static_cast<std::size_t>(o + r)] * v.data[g.index(idx[0], idx[1], idx[2])];
          }
          out[g.index(i, j, kz)] = static_cast<float>(acc);
        }
    });
    v.data.swap(out);
  }
}

}  // namespace pneuma

#include "core/distance_transform.h"

#include <cmath>
#include <limits>

namespace pneuma {

namespace {

// 1D lower envelope of parabolas: f in squared-distance units (inf = no site), spacing h.
void transform_line(const double* f, double* d, int n, double h, std::vector<int>& v, std::vector<double>& z) {
  const double inf = std::numeric_limits<double>::infinity();
  v.assign(static_cast<std::size_t>(n), 0);
  z.assign(static_cast<std::size_t>(n) + 1, 0);
  auto meet = [&](int q, int p) {
    return ((f[q] + (q * h) * (q * h)) - (f[p] + (p * h) * (p * h))) / (2 * h * (q - p));
  };
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == inf) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -inf;
      z[1] = inf;
      continue;
    }
    double s = meet(q, v[static_cast<std::size_t>(k)]);
    while (s <= z[static_cast<std::size_t>(k)]) {  // z[0] = -inf stops this at k = 0
      --k;
      s = meet(q, v[static_cast<std::size_t>(k)]);
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = s;
    z[static_cast<std::size_t>(k) + 1] = inf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = inf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<std::size_t>(j) + 1] < q * h) ++j;
    const int p = v[static_cast<std::size_t>(j)];
    d[q] = (q - p) * h * (q - p) * h + f[p];
  }
}

}  // namespace

Volume<float> distance_to(const Grid& g, const std::vector<char>& inside) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> D(g.voxel_count());
  for (std::size_t i = 0; i < D.size(); ++i) D[i] = inside[i] ? 0.0 : inf;
  std::vector<int> v;
  std::vector<double> z;
  for (int axis = 0; axis < 3; ++axis) {
    const int n = g.size[axis];
    std::vector<double> f(static_cast<std::size_t>(n)), d(static_cast<std::size_t>(n));
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int u = 0; u < g.size[a1]; ++u)
      for (int w = 0; w < g.size[a2]; ++w) {
        int idx[3];
        idx[a1] = u;
        idx[a2] = w;
        for (int q = 0; q < n; ++q) {
          idx[axis] = q;
          f[static_cast<std::size_t>(q)] = D[g.index(idx[0], idx[1], idx[2])];
        }
        transform_line(f.data(), d.data(), n, g.spacing[axis], v, z);
        for (int q = 0; q < n; ++q) {
          idx[axis] = q;
          D[g.index(idx[0], idx[1], idx[2])] = d[static_cast<std::size_t>(q)];
        }
      }
  }
  Volume<float> out(g);
  for (std::size_t i = 0; i < D.size(); ++i) out.data[i] = static_cast<float>(std::sqrt(D[i]));
  return out;
}

}  // namespace pneuma

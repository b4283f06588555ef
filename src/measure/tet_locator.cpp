#include "measure/tet_locator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace pneuma::measure {

TetLocator::TetLocator(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 4>>& tets,
                       const std::vector<char>& keep)
    : points_(points), tets_(tets) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  std::size_t kept = 0;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (!keep.empty() && !keep[t]) continue;
    ++kept;
    for (int v : tets[t]) {
      lo = lo.cwiseMin(points[static_cast<std::size_t>(v)]);
      hi = hi.cwiseMax(points[static_cast<std::size_t>(v)]);
    }
  }
  if (kept == 0) {
    lo_ = Eigen::Vector3d::Zero();
    cell_ = Eigen::Vector3d::Ones();
    bucket_.resize(1);
    return;
  }
  // About two tetrahedra a bucket on average.
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(1e-6);
  const double side = std::cbrt(extent.prod() / std::max<double>(1, static_cast<double>(kept) / 2));
  for (int a = 0; a < 3; ++a) n_[a] = std::clamp(static_cast<int>(std::ceil(extent[a] / side)), 1, 512);
  lo_ = lo;
  cell_ = extent.cwiseQuotient(Eigen::Vector3d(n_[0], n_[1], n_[2]));
  bucket_.resize(static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]));
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (!keep.empty() && !keep[t]) continue;
    Eigen::Vector3d a = Eigen::Vector3d::Constant(1e300), b = Eigen::Vector3d::Constant(-1e300);
    for (int v : tets[t]) {
      a = a.cwiseMin(points[static_cast<std::size_t>(v)]);
      b = b.cwiseMax(points[static_cast<std::size_t>(v)]);
    }
    const auto ca = cell_of(a), cb = cell_of(b);
    for (int k = ca[2]; k <= cb[2]; ++k)
      for (int j = ca[1]; j <= cb[1]; ++j)
        for (int i = ca[0]; i <= cb[0]; ++i)
          bucket_[(static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(j)) * static_cast<std::size_t>(n_[0]) +
                  static_cast<std::size_t>(i)]
              .push_back(static_cast<int>(t));
  }
}

std::array<int, 3> TetLocator::cell_of(const Eigen::Vector3d& p) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo_[a]) / cell_[a])), 0, n_[a] - 1);
  return c;
}

std::array<double, 4> TetLocator::barycentric(int tet, const Eigen::Vector3d& p) const {
  const auto& t = tets_[static_cast<std::size_t>(tet)];
  const Eigen::Vector3d& x0 = points_[static_cast<std::size_t>(t[0])];
  Eigen::Matrix3d m;
  for (int a = 0; a < 3; ++a) m.col(a) = points_[static_cast<std::size_t>(t[a + 1])] - x0;
  const Eigen::Vector3d w = m.partialPivLu().solve(p - x0);
  return {1 - w.sum(), w[0], w[1], w[2]};
}

std::optional<TetHit> TetLocator::locate(const Eigen::Vector3d& p, double tolerance_mm) const {
  // Look in the bucket of p and, for points near a boundary, the buckets around it.
  const auto c = cell_of(p);
  std::optional<TetHit> best;
  double best_violation = 1e300;
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
        if (i < 0 || j < 0 || k < 0 || i >= n_[0] || j >= n_[1] || k >= n_[2]) continue;
        const bool centre = di == 0 && dj == 0 && dk == 0;
        for (int t : bucket_[(static_cast<std::size_t>(k) * static_cast<std::size_t>(n_[1]) + static_cast<std::size_t>(j)) *
                                 static_cast<std::size_t>(n_[0]) + static_cast<std::size_t>(i)]) {
          const auto w = barycentric(t, p);
          const double most_negative = -std::min({w[0], w[1], w[2], w[3]});
          if (most_negative <= 0 && centre) return TetHit{t, w};
          if (most_negative < best_violation) {
            best_violation = most_negative;
            best = TetHit{t, w};
          }
        }
      }
  if (!best) return std::nullopt;
  // Tolerance in mm: the barycentric violation times the tetrahedron's size.
  const auto& t = tets_[static_cast<std::size_t>(best->tet)];
  const double size = (points_[static_cast<std::size_t>(t[0])] - points_[static_cast<std::size_t>(t[1])]).norm();
  if (best_violation * size > tolerance_mm) return std::nullopt;
  // Clamp onto the tetrahedron so interpolation stays inside it.
  double sum = 0;
  for (double& w : best->weight) sum += (w = std::max(0.0, w));
  for (double& w : best->weight) w /= sum;
  return best;
}

}  // namespace pneuma::measure

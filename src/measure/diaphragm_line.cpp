#include "measure/diaphragm_line.h"

#include <algorithm>
#include <cmath>

namespace pneuma::measure {

namespace {

// z where the vertical line through (x, y) crosses triangle abc, if it does (edges included).
std::optional<double> crossing_z(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double x,
                                 double y) {
  const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  if (std::abs(det) < 1e-12) return std::nullopt;  // the face is vertical: its neighbours carry the crossing
  const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
  const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
  constexpr double eps = -1e-12;
  if (u < eps || v < eps || u + v > 1 - eps) return std::nullopt;
  return a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
}

}  // namespace

std::optional<Eigen::Vector3d> top_on_vertical_line(const std::vector<Eigen::Vector3d>& points,
                                                    const std::vector<std::array<int, 4>>& tets,
                                                    const std::vector<char>& keep, double x, double y) {
  static constexpr int faces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::optional<double> top;
  for (std::size_t t = 0; t < tets.size(); ++t) {
    if (!keep[t]) continue;
    const auto& q = tets[t];
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (int v : q) {
      const auto& p = points[static_cast<std::size_t>(v)];
      xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x()), ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
    }
    if (x < xmin || x > xmax || y < ymin || y > ymax) continue;
    for (const auto& f : faces) {
      const auto z = crossing_z(points[static_cast<std::size_t>(q[f[0]])], points[static_cast<std::size_t>(q[f[1]])],
                                points[static_cast<std::size_t>(q[f[2]])], x, y);
      if (z && (!top || *z > *top)) top = z;
    }
  }
  if (!top) return std::nullopt;
  return Eigen::Vector3d(x, y, *top);
}

}  // namespace pneuma::measure

#include "anatomy/fibres/body_axis.h"

#include <cmath>
#include <set>

#include "anatomy/label_schema.h"

namespace pneuma::fibres {

namespace {
constexpr double kDeg = 180 / 3.14159265358979323846;
int side_of(const BodyAxis& a, const Eigen::Vector3d& p, int side) { return side != 0 ? side : (p.x() >= a.centre.x() ? 1 : -1); }
}  // namespace

double BodyAxis::angle_deg(const Eigen::Vector3d& p, int side) const {
  const int s = side_of(*this, p, side);
  // LPS: +x left, +y posterior. On each side the angle runs from +y (dorsal) to -y (ventral).
  const double dx = (p.x() - centre.x()) * s, dy = p.y() - centre.y();
  return std::atan2(dx, dy) * kDeg;  // 0 dorsal, 90 lateral, 180 ventral (negative: across the midline)
}

Eigen::Vector3d BodyAxis::ventral_tangent(const Eigen::Vector3d& p, int side) const {
  const int s = side_of(*this, p, side);
  const double psi = angle_deg(p, s) / kDeg;
  // r(psi) = (s sin psi, cos psi): d r / d psi = (s cos psi, -sin psi)
  return Eigen::Vector3d(s * std::cos(psi), -std::sin(psi), 0);
}

Eigen::Vector3d BodyAxis::outward(const Eigen::Vector3d& p) const {
  Eigen::Vector3d r(p.x() - centre.x(), p.y() - centre.y(), 0);
  return r.norm() > 0 ? Eigen::Vector3d(r.normalized()) : Eigen::Vector3d(1, 0, 0);
}

BodyAxis body_axis(const meshing::TetMesh& m) {
  BodyAxis a;
  std::set<int> nodes;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (schema::is_vertebra(static_cast<std::uint8_t>(m.tet_label[t]))) nodes.insert(m.tets[t].begin(), m.tets[t].end());
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  if (!nodes.empty()) {
    for (int v : nodes) c += m.points[static_cast<std::size_t>(v)].head<2>();
    a.centre = c / static_cast<double>(nodes.size());
    a.from_vertebrae = true;
  } else if (!m.points.empty()) {
    Eigen::Vector2d lo = m.points[0].head<2>(), hi = lo;
    for (const auto& p : m.points) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
    a.centre = 0.5 * (lo + hi);
  }
  return a;
}

}  // namespace pneuma::fibres

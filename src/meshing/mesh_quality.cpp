#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "meshing/mesh_topology.h"
#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

double dihedral_min_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                        double* max_deg) {
  const Eigen::Vector3d p[4] = {a, b, c, d};
  double lo = 180, hi = 0;
  // the dihedral angle along edge (i, j) between faces (i, j, k) and (i, j, l)
  const int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  for (const auto& e : edges) {
    const Eigen::Vector3d axis = (p[e[1]] - p[e[0]]).normalized();
    Eigen::Vector3d u = p[e[2]] - p[e[0]], v = p[e[3]] - p[e[0]];
    u -= u.dot(axis) * axis;
    v -= v.dot(axis) * axis;
    const double cosang = std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0);
    const double ang = std::acos(cosang) * 180 / 3.14159265358979323846;
    lo = std::min(lo, ang);
    hi = std::max(hi, ang);
  }
  if (max_deg) *max_deg = hi;
  return lo;
}

namespace {

double circumradius(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  Eigen::Matrix3d A;
  A.row(0) = (b - a).transpose();
  A.row(1) = (c - a).transpose();
  A.row(2) = (d - a).transpose();
  const Eigen::Vector3d rhs(0.5 * (b - a).squaredNorm(), 0.5 * (c - a).squaredNorm(), 0.5 * (d - a).squaredNorm());
  const double det = A.determinant();
  if (std::abs(det) < 1e-18) return std::numeric_limits<double>::infinity();
  return (A.inverse() * rhs).norm();
}

}  // namespace

MeshQuality mesh_quality(const TetMesh& m) {
  MeshQuality q;
  q.nodes = m.points.size();
  q.cells = m.tets.size();
  q.triangles = m.triangles.size();
  std::vector<char> used(m.points.size(), 0);
  double sum_re = 0;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& tet = m.tets[t];
    for (int v : tet) used[static_cast<std::size_t>(v)] = 1;
    const Eigen::Vector3d& a = m.points[static_cast<std::size_t>(tet[0])];
    const Eigen::Vector3d& b = m.points[static_cast<std::size_t>(tet[1])];
    const Eigen::Vector3d& c = m.points[static_cast<std::size_t>(tet[2])];
    const Eigen::Vector3d& d = m.points[static_cast<std::size_t>(tet[3])];
    const double vol = (b - a).cross(c - a).dot(d - a) / 6;
    if (vol <= 1e-12) ++q.inverted;
    double hi = 0;
    const double lo = dihedral_min_deg(a, b, c, d, &hi);
    q.min_dihedral_deg = std::min(q.min_dihedral_deg, lo);
    q.max_dihedral_deg = std::max(q.max_dihedral_deg, hi);
    ++q.dihedral_histogram[std::min<std::size_t>(17, static_cast<std::size_t>(lo / 10))];
    const double shortest = std::min({(b - a).norm(), (c - a).norm(), (d - a).norm(), (c - b).norm(), (d - b).norm(), (d - c).norm()});
    const double re = circumradius(a, b, c, d) / shortest;
    q.max_radius_edge = std::max(q.max_radius_edge, re);
    sum_re += re;
    ++q.cells_per_label[m.tet_label[t]];
    q.volume_per_label[m.tet_label[t]] += vol;
  }
  q.mean_radius_edge = m.tets.empty() ? 0 : sum_re / static_cast<double>(m.tets.size());
  q.unused_nodes = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
  std::vector<std::size_t> order(m.points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    return std::lexicographical_compare(m.points[x].data(), m.points[x].data() + 3, m.points[y].data(), m.points[y].data() + 3);
  });
  for (std::size_t i = 1; i < order.size(); ++i)
    if ((m.points[order[i]] - m.points[order[i - 1]]).norm() < 1e-9) ++q.duplicate_nodes;
  int count = 0;
  const std::vector<int> comp = label_components(m, face_neighbours(m), &count);
  std::vector<int> label_of_component(static_cast<std::size_t>(count), 0);
  for (std::size_t t = 0; t < m.tets.size(); ++t) label_of_component[static_cast<std::size_t>(comp[t])] = m.tet_label[t];
  for (int label : label_of_component) ++q.components_per_label[label];
  return q;
}

}  // namespace pneuma::meshing

#include "meshing/mesh_topology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pneuma::meshing {

std::array<int, 3> outward_face(const std::array<int, 4>& t, int f) {
  // for (0,1,2,3) positively oriented: (1,2,3), (0,3,2), (0,1,3), (0,2,1) all face outwards
  switch (f) {
    case 0: return {t[1], t[2], t[3]};
    case 1: return {t[0], t[3], t[2]};
    case 2: return {t[0], t[1], t[3]};
    default: return {t[0], t[2], t[1]};
  }
}

std::vector<std::array<int, 4>> face_neighbours(const TetMesh& m) {
  struct Face {
    std::array<int, 3> key;
    int slot;  // 4 * tet + face
  };
  std::vector<Face> faces;
  faces.reserve(m.tets.size() * 4);
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> k = outward_face(m.tets[t], f);
      std::sort(k.begin(), k.end());
      faces.push_back({k, static_cast<int>(4 * t) + f});
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key != b.key ? a.key < b.key : a.slot < b.slot; });
  std::vector<std::array<int, 4>> nb(m.tets.size(), {-1, -1, -1, -1});
  for (std::size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].key == faces[i + 1].key) {
      const int a = faces[i].slot, b = faces[i + 1].slot;
      nb[static_cast<std::size_t>(a / 4)][static_cast<std::size_t>(a % 4)] = b / 4;
      nb[static_cast<std::size_t>(b / 4)][static_cast<std::size_t>(b % 4)] = a / 4;
      ++i;
    }
  return nb;
}

VertexStars vertex_stars(const TetMesh& m) {
  VertexStars s;
  s.offset.assign(m.points.size() + 1, 0);
  for (const auto& t : m.tets)
    for (int v : t) ++s.offset[static_cast<std::size_t>(v) + 1];
  std::partial_sum(s.offset.begin(), s.offset.end(), s.offset.begin());
  s.tets.resize(static_cast<std::size_t>(s.offset.back()));
  std::vector<int> fill(s.offset.begin(), s.offset.end() - 1);
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int v : m.tets[t]) s.tets[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)]++)] = static_cast<int>(t);
  return s;
}

void rebuild_interface_triangles(TetMesh& m, const std::vector<std::array<int, 4>>& nb) {
  m.triangles.clear();
  m.triangle_labels.clear();
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      const int o = nb[t][static_cast<std::size_t>(f)];
      const int a = m.tet_label[t];
      const int b = o < 0 ? 0 : m.tet_label[static_cast<std::size_t>(o)];
      if (a == b) continue;
      // each interface once, from the side with the smaller label (never from outside)
      if (b != 0 && (b < a || (b == a && o < static_cast<int>(t)))) continue;
      m.triangles.push_back(outward_face(m.tets[t], f));
      m.triangle_labels.push_back({a, b});
    }
}

std::vector<int> label_components(const TetMesh& m, const std::vector<std::array<int, 4>>& nb, int* count) {
  std::vector<int> comp(m.tets.size(), -1);
  std::vector<int> stack;
  int n = 0;
  for (std::size_t seed = 0; seed < m.tets.size(); ++seed) {
    if (comp[seed] >= 0) continue;
    comp[seed] = n;
    stack.assign(1, static_cast<int>(seed));
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int o : nb[static_cast<std::size_t>(t)])
        if (o >= 0 && comp[static_cast<std::size_t>(o)] < 0 &&
            m.tet_label[static_cast<std::size_t>(o)] == m.tet_label[static_cast<std::size_t>(t)]) {
          comp[static_cast<std::size_t>(o)] = n;
          stack.push_back(o);
        }
    }
    ++n;
  }
  if (count) *count = n;
  return comp;
}

double tet_volume(const TetMesh& m, int t) {
  const auto& q = m.tets[static_cast<std::size_t>(t)];
  const Eigen::Vector3d& a = m.points[static_cast<std::size_t>(q[0])];
  return (m.points[static_cast<std::size_t>(q[1])] - a).cross(m.points[static_cast<std::size_t>(q[2])] - a).dot(m.points[static_cast<std::size_t>(q[3])] - a) / 6;
}

double element_quality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                       double rel_flat) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, e3 = d - a;
  const double scale = std::max({e1.squaredNorm(), e2.squaredNorm(), e3.squaredNorm()});
  if (e1.cross(e2).dot(e3) <= rel_flat * scale * std::sqrt(scale)) return -1;
  return dihedral_min_deg(a, b, c, d);
}

double star_quality(const TetMesh& m, const VertexStars& stars, int v, const Eigen::Vector3d& x, double rel_flat) {
  double q = 180;
  for (const int* it = stars.begin(v); it != stars.end(v); ++it) {
    const auto& t = m.tets[static_cast<std::size_t>(*it)];
    Eigen::Vector3d c[4];
    for (int i = 0; i < 4; ++i)
      c[i] = t[static_cast<std::size_t>(i)] == v ? x : m.points[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])];
    const double e = element_quality(c[0], c[1], c[2], c[3], rel_flat);
    if (e < 0) return -1;
    q = std::min(q, e);
  }
  return q;
}

}  // namespace pneuma::meshing

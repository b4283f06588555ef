#include "meshing/sliver_flips.h"

#include <algorithm>
#include <array>
#include <set>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "meshing/mesh_topology.h"

namespace pneuma::meshing {

namespace {

using Tet = std::array<int, 4>;

double signed_volume(const TetMesh& m, const Tet& t) {
  const Eigen::Vector3d& a = m.points[static_cast<std::size_t>(t[0])];
  return (m.points[static_cast<std::size_t>(t[1])] - a).cross(m.points[static_cast<std::size_t>(t[2])] - a).dot(m.points[static_cast<std::size_t>(t[3])] - a);
}

// Smallest dihedral angle of a candidate tetrahedron; -1 if it is (nearly) flat or inverted.
double quality(const TetMesh& m, const Tet& t) {
  return element_quality(m.points[static_cast<std::size_t>(t[0])], m.points[static_cast<std::size_t>(t[1])],
                         m.points[static_cast<std::size_t>(t[2])], m.points[static_cast<std::size_t>(t[3])], 1e-9);
}

bool has(const Tet& t, int v) { return std::find(t.begin(), t.end(), v) != t.end(); }

struct Candidate {
  double gain = 0;  // new worst angle minus old worst angle
  std::vector<int> removed;
  std::vector<Tet> added;
};

}  // namespace

FlipCounts flip_slivers(TetMesh& m, double target_deg, std::vector<int>* candidates) {
  FlipCounts counts;
  const VertexStars stars = vertex_stars(m);
  // the tetrahedron across face f of t (-1 on the boundary), from the stars: a pass looks at a
  // few thousand elements, so this beats sorting every face of the mesh
  auto across = [&](int t, int f) {
    const auto face = outward_face(m.tets[static_cast<std::size_t>(t)], f);
    for (const int* it = stars.begin(face[0]); it != stars.end(face[0]); ++it)
      if (*it != t && has(m.tets[static_cast<std::size_t>(*it)], face[1]) && has(m.tets[static_cast<std::size_t>(*it)], face[2]))
        return *it;
    return -1;
  };
  std::vector<double> angle_cache(m.tets.size(), -2);
  auto angle_of = [&](int t) {
    double& a = angle_cache[static_cast<std::size_t>(t)];
    if (a < -1) a = quality(m, m.tets[static_cast<std::size_t>(t)]);
    return a;
  };
  std::vector<std::pair<double, int>> bad;
  if (candidates) {
    for (int t : *candidates)
      if (angle_of(t) < target_deg) bad.emplace_back(angle_of(t), t);
  } else {
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      if (angle_of(static_cast<int>(t)) < target_deg) bad.emplace_back(angle_of(static_cast<int>(t)), static_cast<int>(t));
  }
  std::sort(bad.begin(), bad.end());
  std::vector<char> touched(m.tets.size(), 0), dead(m.tets.size(), 0);
  std::vector<Tet> added;
  std::vector<int> added_label;
  std::set<std::array<int, 3>> added_faces;  // faces made in this pass
  // A 3-2 flip must not create a face the mesh already has.
  auto face_exists = [&](const std::array<int, 3>& sorted) {
    if (added_faces.count(sorted)) return true;
    for (const int* it = stars.begin(sorted[0]); it != stars.end(sorted[0]); ++it)
      if (!dead[static_cast<std::size_t>(*it)] && has(m.tets[static_cast<std::size_t>(*it)], sorted[1]) &&
          has(m.tets[static_cast<std::size_t>(*it)], sorted[2]))
        return true;
    return false;
  };

  for (const auto& [old_angle, t] : bad) {
    if (touched[static_cast<std::size_t>(t)]) continue;
    const Tet& T = m.tets[static_cast<std::size_t>(t)];
    const int label = m.tet_label[static_cast<std::size_t>(t)];
    Candidate best;
    // peel: a flat tetrahedron with two or more faces on the outer boundary
    int outside = 0;
    for (int f = 0; f < 4; ++f) outside += across(t, f) < 0;
    if (outside >= 2) {
      bool isolated_vertex = false;
      for (int v : T) isolated_vertex |= stars.size(v) <= 1;
      if (!isolated_vertex) best = {180 - old_angle, {t}, {}};
    }
    // 2-3 across each face shared with a tetrahedron of the same label
    for (int f = 0; f < 4 && best.removed.empty(); ++f) {
      const int o = across(t, f);
      if (o < 0 || touched[static_cast<std::size_t>(o)] || m.tet_label[static_cast<std::size_t>(o)] != label) continue;
      const Tet& U = m.tets[static_cast<std::size_t>(o)];
      const int d = T[static_cast<std::size_t>(f)];
      int e = -1;
      for (int v : U)
        if (!has(T, v)) e = v;
      const auto abc = outward_face(T, f);  // normal points towards e
      // the three tetrahedra around the new edge d-e; positively oriented exactly when d-e
      // passes through the triangle, otherwise quality() refuses them
      const std::array<Tet, 3> cand{Tet{abc[0], abc[1], d, e}, Tet{abc[1], abc[2], d, e}, Tet{abc[2], abc[0], d, e}};
      double worst = 180;
      for (const auto& c : cand) worst = std::min(worst, quality(m, c));
      const double before = std::min(old_angle, angle_of(o));
      if (worst > before + 1e-6 && worst - before > best.gain) best = {worst - before, {t, o}, {cand.begin(), cand.end()}};
    }
    // 3-2 around each edge of T that has exactly three tetrahedra, all of this label
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const int a = T[static_cast<std::size_t>(i)], b = T[static_cast<std::size_t>(j)];
        std::vector<int> ring;
        for (const int* it = stars.begin(a); it != stars.end(a); ++it)
          if (has(m.tets[static_cast<std::size_t>(*it)], b)) ring.push_back(*it);
        if (ring.size() != 3) continue;
        bool ok = true;
        for (int r : ring) ok &= !touched[static_cast<std::size_t>(r)] && m.tet_label[static_cast<std::size_t>(r)] == label;
        if (!ok) continue;
        std::set<int> others;
        for (int r : ring)
          for (int v : m.tets[static_cast<std::size_t>(r)])
            if (v != a && v != b) others.insert(v);
        if (others.size() != 3) continue;  // the edge is on the boundary (open ring)
        // interior edge: each ring face containing a-b must be shared within the ring
        int shared = 0;
        for (int r : ring)
          for (int f = 0; f < 4; ++f) {
            const int o = across(r, f);
            const int opp = m.tets[static_cast<std::size_t>(r)][static_cast<std::size_t>(f)];
            if (opp != a && opp != b && std::find(ring.begin(), ring.end(), o) != ring.end()) ++shared;
          }
        if (shared != 6) continue;
        std::array<int, 3> cde{};
        std::copy(others.begin(), others.end(), cde.begin());
        if (face_exists(cde)) continue;
        Tet up{cde[0], cde[1], cde[2], a}, down{cde[0], cde[2], cde[1], b};
        if (signed_volume(m, up) < 0) {
          up = {cde[0], cde[2], cde[1], a};
          down = {cde[0], cde[1], cde[2], b};
        }
        const double worst = std::min(quality(m, up), quality(m, down));
        double before = 180;
        for (int r : ring) before = std::min(before, angle_of(r));
        if (worst > before + 1e-6 && worst - before > best.gain) best = {worst - before, ring, {up, down}};
      }
    if (best.removed.empty()) continue;
    if (best.removed.size() == 1 && best.added.empty()) ++counts.peeled;
    else if (best.removed.size() == 2) ++counts.flips23;
    else ++counts.flips32;
    for (int r : best.removed) {
      touched[static_cast<std::size_t>(r)] = 1;
      dead[static_cast<std::size_t>(r)] = 1;
      // neighbours keep their faces, but their adjacency changed: leave them for the next pass
      for (int f = 0; f < 4; ++f) {
        const int o = across(r, f);
        if (o >= 0) touched[static_cast<std::size_t>(o)] = 1;
      }
    }
    for (const auto& c : best.added) {
      added.push_back(c);
      added_label.push_back(label);
      for (int f = 0; f < 4; ++f) {
        auto k = outward_face(c, f);
        std::sort(k.begin(), k.end());
        added_faces.insert(k);
      }
    }
  }
  if (candidates) {  // the bad tetrahedra that remain, renumbered, and every new one
    candidates->clear();
    for (const auto& [a, t] : bad)
      if (!dead[static_cast<std::size_t>(t)]) candidates->push_back(t);
  }
  if (counts.total() == 0) return counts;
  TetMesh out;
  out.points = std::move(m.points);
  std::vector<int> new_index(m.tets.size(), -1);
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (!dead[t]) {
      new_index[t] = static_cast<int>(out.tets.size());
      out.tets.push_back(m.tets[t]);
      out.tet_label.push_back(m.tet_label[t]);
    }
  if (candidates) {
    for (int& t : *candidates) t = new_index[static_cast<std::size_t>(t)];
    for (std::size_t i = 0; i < added.size(); ++i) candidates->push_back(static_cast<int>(out.tets.size() + i));
  }
  out.tets.insert(out.tets.end(), added.begin(), added.end());
  out.tet_label.insert(out.tet_label.end(), added_label.begin(), added_label.end());
  out.triangles = std::move(m.triangles);
  out.triangle_labels = std::move(m.triangle_labels);
  m = std::move(out);
  return counts;
}

void drop_unused_nodes(TetMesh& m) {
  std::vector<int> id(m.points.size(), -1);
  for (const auto& t : m.tets)
    for (int v : t) id[static_cast<std::size_t>(v)] = 0;
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (id[v] == 0) {
      id[v] = static_cast<int>(kept.size());
      kept.push_back(m.points[v]);
    }
  if (kept.size() == m.points.size()) return;
  m.points = std::move(kept);
  for (auto& t : m.tets)
    for (int& v : t) v = id[static_cast<std::size_t>(v)];
  for (auto& tri : m.triangles)
    for (int& v : tri) v = id[static_cast<std::size_t>(v)];
}

}  // namespace pneuma::meshing

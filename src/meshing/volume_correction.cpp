#include "meshing/volume_correction.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "meshing/mesh_topology.h"

namespace pneuma::meshing {

namespace {

std::map<int, double> volumes(const TetMesh& m, const std::vector<int>& tet_group) {
  std::map<int, double> v;
  for (std::size_t t = 0; t < m.tets.size(); ++t) v[tet_group[t]] += tet_volume(m, static_cast<int>(t));
  return v;
}

}  // namespace

VolumeCorrectionReport correct_volumes(TetMesh& m, const std::map<int, double>& target, const VolumeCorrectionOptions& o,
                                       const std::function<int(int)>& group_of) {
  VolumeCorrectionReport r;
  const std::function<int(int)> group = group_of ? group_of : std::function<int(int)>([](int l) { return l; });
  std::vector<int> tet_group(m.tets.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t) tet_group[t] = group(m.tet_label[t]);
  const auto nb = face_neighbours(m);
  const VertexStars stars = vertex_stars(m);
  const std::vector<Eigen::Vector3d> origin = m.points;
  std::vector<char> moved(m.points.size(), 0);
  auto ratios = [&](std::map<int, double>& out) {
    const auto v = volumes(m, tet_group);
    for (const auto& [l, t] : target) out[l] = (v.count(l) ? v.at(l) : 0.0) / t;
  };
  ratios(r.ratio_before);
  std::map<int, double> previous;
  for (int pass = 0; pass < o.passes; ++pass) {
    const auto vol = volumes(m, tet_group);
    std::map<int, double> area;
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      for (int f = 0; f < 4; ++f) {
        const int other = nb[t][static_cast<std::size_t>(f)];
        if (other >= 0 && tet_group[static_cast<std::size_t>(other)] == tet_group[t]) continue;
        const auto tri = outward_face(m.tets[t], f);
        const Eigen::Vector3d& a = m.points[static_cast<std::size_t>(tri[0])];
        area[tet_group[t]] += 0.5 * (m.points[static_cast<std::size_t>(tri[1])] - a).cross(m.points[static_cast<std::size_t>(tri[2])] - a).norm();
      }
    std::map<int, double> offset;  // outward, mm
    // done when every label is within `tolerance`, or stalled (the last pass changed its volume
    // by less than that: its vertices are at the offset bound or their moves were refused)
    bool converged = true;
    for (const auto& [l, t] : target) {
      if (!area.count(l) || !(area[l] > 0)) continue;
      const double v = vol.count(l) ? vol.at(l) : 0.0;
      offset[l] = std::clamp((t - v) / area[l], -o.max_offset_mm, o.max_offset_mm);
      const auto before = previous.find(l);
      const bool stalled = before != previous.end() && std::abs(v - before->second) < o.tolerance * t;
      if (!stalled && std::abs(v - t) > o.tolerance * t) converged = false;
    }
    previous = vol;
    if (converged) break;
    auto d = [&](int l) {
      const auto it = offset.find(l);
      return it == offset.end() ? 0.0 : it->second;
    };
    std::vector<Eigen::Vector3d> push(m.points.size(), Eigen::Vector3d::Zero());
    std::vector<double> weight(m.points.size(), 0);
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      for (int f = 0; f < 4; ++f) {
        const int other = nb[t][static_cast<std::size_t>(f)];
        const int a = tet_group[t], b = other < 0 ? 0 : tet_group[static_cast<std::size_t>(other)];
        if (other >= 0 && a == b) continue;
        // an interface is seen from both sides, each adding its move and its area: the mean is
        // d_A - d_B along the normal from A to B; the outer boundary moves by d_A
        const auto tri = outward_face(m.tets[t], f);
        const Eigen::Vector3d& p0 = m.points[static_cast<std::size_t>(tri[0])];
        const Eigen::Vector3d n2 = (m.points[static_cast<std::size_t>(tri[1])] - p0).cross(m.points[static_cast<std::size_t>(tri[2])] - p0);
        const double s = other < 0 ? d(a) : d(a) - d(b);
        for (int v : tri) {
          push[static_cast<std::size_t>(v)] += 0.5 * s * n2;  // |n2| / 2 = area
          weight[static_cast<std::size_t>(v)] += 0.5 * n2.norm();
        }
      }
    for (std::size_t v = 0; v < m.points.size(); ++v) {
      if (!(weight[v] > 0)) continue;
      Eigen::Vector3d step = push[v] / weight[v];
      if (step.norm() < 1e-3) continue;  // a micrometre: not worth checking the star for
      const int vi = static_cast<int>(v);
      double floor = -1;  // min(the star's angle before, the floor); computed only when needed
      bool done = false;
      for (int halving = 0; halving < 3 && !done; ++halving, step *= 0.5) {
        Eigen::Vector3d x = m.points[v] + step;
        const Eigen::Vector3d from_origin = x - origin[v];
        if (from_origin.norm() > o.max_offset_mm) x = origin[v] + from_origin * (o.max_offset_mm / from_origin.norm());
        const double after = star_quality(m, stars, vi, x, 0);
        if (after < o.min_dihedral_floor_deg && floor < 0)
          floor = std::min(star_quality(m, stars, vi, m.points[v], 0), o.min_dihedral_floor_deg);
        if (after >= o.min_dihedral_floor_deg || after >= floor) {
          m.points[v] = x;
          moved[v] = 1;
          r.max_move_mm = std::max(r.max_move_mm, (x - origin[v]).norm());
          done = true;
        }
      }
      if (!done) ++r.refused_moves;
    }
  }
  ratios(r.ratio_after);
  r.moved_vertices = static_cast<std::size_t>(std::count(moved.begin(), moved.end(), 1));
  return r;
}

}  // namespace pneuma::meshing

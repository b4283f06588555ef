#include "meshing/sliver_removal.h"

#include <algorithm>
#include <Eigen/Geometry>
#include <cmath>
#include <utility>
#include <vector>

#include "meshing/mesh_topology.h"
#include "meshing/sliver_flips.h"

namespace pneuma::meshing {

namespace {

constexpr double kRelFlat = 1e-9;  // as the flips: nearly flat counts as flat

double angle_of(const TetMesh& m, int t) {
  const auto& q = m.tets[static_cast<std::size_t>(t)];
  return dihedral_min_deg(m.points[static_cast<std::size_t>(q[0])], m.points[static_cast<std::size_t>(q[1])],
                          m.points[static_cast<std::size_t>(q[2])], m.points[static_cast<std::size_t>(q[3])]);
}

class Relocator {
 public:
  Relocator(TetMesh& mesh, const SliverOptions& o, const std::vector<Eigen::Vector3d>& origin, const std::vector<char>& on_surface)
      : m_(mesh), o_(o), stars_(vertex_stars(mesh)), origin_(origin), on_surface_(on_surface) {}

  const VertexStars& stars() const { return stars_; }

  double tet_angle(int t) const { return angle_of(m_, t); }

  // Smallest dihedral angle of v's star with v at x; -1 if an element flattens or inverts.
  double star_quality(int v, const Eigen::Vector3d& x) const { return meshing::star_quality(m_, stars_, v, x, kRelFlat); }

  // Gradient ascent on the star's smallest angle inside v's trust ball; true if v moved.
  bool relocate(int v) {
    const Eigen::Vector3d x0 = origin_[static_cast<std::size_t>(v)];
    double h = 1e300;
    for (const int* it = stars_.begin(v); it != stars_.end(v); ++it)
      for (int w : m_.tets[static_cast<std::size_t>(*it)])
        if (w != v) h = std::min(h, (origin_[static_cast<std::size_t>(w)] - x0).norm());
    const bool surface = on_surface_[static_cast<std::size_t>(v)] != 0;
    const double radius = surface ? std::min(o_.surface_move_mm, 0.3 * h) : o_.interior_move_fraction * h;
    if (!(radius > 0)) return false;
    Eigen::Vector3d x = m_.points[static_cast<std::size_t>(v)];
    double q = star_quality(v, x);
    const double start = q;
    auto clamp = [&](const Eigen::Vector3d& y) {
      const Eigen::Vector3d d = y - x0;
      const double n = d.norm();
      return n <= radius ? y : Eigen::Vector3d(x0 + d * (radius / n));
    };
    const double eps = 1e-4 * h;
    // forward differences, and no further than a little above the target: enough to clear the
    // sliver, cheap enough for every vertex of every bad element
    for (int iter = 0; iter < 12 && q < o_.target_deg + 2; ++iter) {
      Eigen::Vector3d g;
      for (int i = 0; i < 3; ++i) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[i] = eps;
        g[i] = star_quality(v, x + e) - q;
      }
      if (!(g.norm() > 0)) break;
      g.normalize();
      bool improved = false;
      for (double step : {0.3, 0.1, 0.03, 0.01, 0.003}) {
        const Eigen::Vector3d y = clamp(x + step * h * g);
        const double qy = star_quality(v, y);
        if (qy > q + 1e-9) {
          x = y;
          q = qy;
          improved = true;
          break;
        }
      }
      if (!improved) break;
    }
    if (!(q > start)) return false;
    m_.points[static_cast<std::size_t>(v)] = x;
    if (surface) max_surface_move_ = std::max(max_surface_move_, (x - x0).norm());
    return true;
  }

  double max_surface_move() const { return max_surface_move_; }

 private:
  TetMesh& m_;
  const SliverOptions& o_;
  VertexStars stars_;
  const std::vector<Eigen::Vector3d>& origin_;
  const std::vector<char>& on_surface_;
  double max_surface_move_ = 0;
};


// Vertices on a boundary or an interface. Flips keep interfaces, and a peeled element has all
// four vertices on the boundary already, so this holds through the whole removal.
std::vector<char> surface_vertices(const TetMesh& mesh) {
  const auto nb = face_neighbours(mesh);
  std::vector<char> on(mesh.points.size(), 0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      const int other = nb[t][static_cast<std::size_t>(f)];
      if (other >= 0 && mesh.tet_label[static_cast<std::size_t>(other)] == mesh.tet_label[t]) continue;
      for (int v : outward_face(mesh.tets[t], f)) on[static_cast<std::size_t>(v)] = 1;
    }
  return on;
}


// Sorted (angle, index) of the listed tetrahedra below target, worst first, ties by index.
std::vector<std::pair<double, int>> below_target(const TetMesh& m, const std::vector<int>& tets, double target) {
  std::vector<std::pair<double, int>> bad;
  for (int t : tets) {
    const double a = angle_of(m, t);
    if (a < target) bad.emplace_back(a, t);
  }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

}  // namespace

SliverReport remove_slivers(TetMesh& mesh, const SliverOptions& o) {
  SliverReport r;
  const std::vector<Eigen::Vector3d> origin = mesh.points;  // the trust regions stay centred here
  const std::vector<char> on_surface = surface_vertices(mesh);
  std::vector<char> moved(mesh.points.size(), 0);
  std::vector<int> all(mesh.tets.size());
  for (std::size_t t = 0; t < all.size(); ++t) all[t] = static_cast<int>(t);
  auto bad = below_target(mesh, all, o.target_deg);
  r.min_dihedral_before = 180;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) r.min_dihedral_before = std::min(r.min_dihedral_before, angle_of(mesh, static_cast<int>(t)));
  r.below_target_before = bad.size();
  double lo_prev = bad.empty() ? 180 : bad.front().first;
  std::size_t below_prev = bad.size();
  // Only the bad elements, the elements flips make and the stars of moved vertices can change
  // their angle, so each pass looks at those alone.
  for (r.passes = 0; r.passes < o.max_passes && !bad.empty(); ++r.passes) {
    std::vector<int> candidates;
    for (const auto& [a, t] : bad) candidates.push_back(t);
    const FlipCounts flips = flip_slivers(mesh, o.target_deg, &candidates);
    r.flips += flips.total();
    r.peeled += flips.peeled;
    bad = below_target(mesh, candidates, o.target_deg);
    Relocator relocator(mesh, o, origin, on_surface);
    bool any = flips.total() > 0;
    std::vector<int> changed;
    for (const auto& [angle, t] : bad) {
      changed.push_back(t);
      if (relocator.tet_angle(t) >= o.target_deg) continue;
      std::array<int, 4> verts = mesh.tets[static_cast<std::size_t>(t)];
      std::sort(verts.begin(), verts.end());
      for (int v : verts)
        if (relocator.relocate(v)) {
          any = true;
          moved[static_cast<std::size_t>(v)] = 1;
          changed.insert(changed.end(), relocator.stars().begin(v), relocator.stars().end(v));
          if (relocator.tet_angle(t) >= o.target_deg) break;
        }
    }
    r.max_surface_move_mm = std::max(r.max_surface_move_mm, relocator.max_surface_move());
    bad = below_target(mesh, changed, o.target_deg);
    const double lo = bad.empty() ? 180 : bad.front().first;
    // stop once a pass neither lifts the worst element by 0.1 deg nor removes a tenth of the
    // elements below target (later passes buy little: measured on the thorax phantom)
    const bool progress = lo > lo_prev + 0.1 || 10 * bad.size() < 9 * below_prev;
    lo_prev = lo;
    below_prev = bad.size();
    if (!any || !progress) break;
  }
  r.below_target_after = bad.size();
  r.min_dihedral_after = 180;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) r.min_dihedral_after = std::min(r.min_dihedral_after, angle_of(mesh, static_cast<int>(t)));
  r.moved_vertices = static_cast<std::size_t>(std::count(moved.begin(), moved.end(), 1));
  drop_unused_nodes(mesh);
  return r;
}

}  // namespace pneuma::meshing

// Verification of the P1 harmonic field solve against closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <Eigen/Geometry>

#include "mechanics/elements/laplace_p1.h"
#include "mechanics/elements/p1_tetrahedron.h"
#include "meshing/tet_mesh.h"
#include "../unit/meshing/sphere_in_shell.h"

using namespace pneuma;
using namespace pneuma::mechanics;

namespace {

// A box [0,a]x[0,b]x[0,c] cut into n^3 cubes, each split into six tetrahedra (Kuhn).
meshing::TetMesh box(int n, double a, double b, double c) {
  meshing::TetMesh m;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.points.emplace_back(a * i / n, b * j / n, c * k / n);
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c0[3] = {i, j, k};
          std::array<int, 4> t{};
          t[0] = id(c0[0], c0[1], c0[2]);
          for (int s = 0; s < 3; ++s) {
            ++c0[p[s]];
            t[static_cast<std::size_t>(s) + 1] = id(c0[0], c0[1], c0[2]);
          }
          const P1Tetrahedron e = p1_tetrahedron(m.points[static_cast<std::size_t>(t[0])], m.points[static_cast<std::size_t>(t[1])],
                                                 m.points[static_cast<std::size_t>(t[2])], m.points[static_cast<std::size_t>(t[3])]);
          if (e.volume < 0) std::swap(t[1], t[2]);
          m.tets.push_back(t);
        }
  return m;
}

}  // namespace

TEST(P1Tetrahedron, ShapeGradientsReproduceLinearFields) {
  const Eigen::Vector3d x[4] = {{0.1, 0.2, -0.3}, {2.0, 0.1, 0.4}, {0.3, 1.7, 0.2}, {0.5, 0.4, 1.9}};
  const P1Tetrahedron e = p1_tetrahedron(x[0], x[1], x[2], x[3]);
  EXPECT_NEAR(e.volume, (x[1] - x[0]).cross(x[2] - x[0]).dot(x[3] - x[0]) / 6, 1e-14);
  const Eigen::Vector3d g(0.7, -1.3, 2.1);
  Eigen::Vector3d rebuilt = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) rebuilt += (g.dot(x[i]) + 5.0) * e.gradient[static_cast<std::size_t>(i)];
  EXPECT_LT((rebuilt - g).norm(), 1e-12);
}

// P1 elements hold linear fields exactly: u = z / c between two fixed faces of a box.
TEST(HarmonicField, LinearSolutionBetweenTwoFacesIsExact) {
  const meshing::TetMesh m = box(6, 2.0, 3.0, 1.5);
  std::map<int, double> fixed;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (m.points[v].z() < 1e-12) fixed[static_cast<int>(v)] = 0;
    if (m.points[v].z() > 1.5 - 1e-12) fixed[static_cast<int>(v)] = 1;
  }
  const HarmonicField u = solve_harmonic(m.points, m.tets, fixed);
  for (std::size_t v = 0; v < m.points.size(); ++v) EXPECT_NEAR(u.at(static_cast<int>(v)), m.points[v].z() / 1.5, 1e-10);
  for (const auto& t : m.tets) EXPECT_LT((harmonic_gradient(u, m.points, t) - Eigen::Vector3d(0, 0, 1 / 1.5)).norm(), 1e-9);
}

// Between two spheres: u = (1/a - 1/r) / (1/a - 1/b) is harmonic. On a CGAL mesh of the shell,
// with the closed form imposed on its two boundaries (polyhedral, so at each node's own radius),
// the interior nodal error is the P1 discretisation error alone: about h^2/8 |u''| (0.03 at
// h = 2 mm), so it must fall about fourfold when h halves, and be below 1.5 % at h = 1 mm.
static double shell_error(double h) {
  meshing::MeshCriteria c;
  c.cell_size = h;
  c.facet_size = h;
  c.facet_distance = 0.1 * h;
  const auto labels = test::sphere_in_shell(0.5, 8, 16);
  meshing::TetMesh m = meshing::mesh_labelled_image(labels, c);
  std::vector<std::array<int, 4>> shell;
  std::vector<char> inner(m.points.size(), 0), in_shell(m.points.size(), 0);
  std::vector<int> count(m.points.size(), 0);
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    for (int v : m.tets[t]) ++count[static_cast<std::size_t>(v)];
    if (m.tet_label[t] == 1) {
      shell.push_back(m.tets[t]);
      for (int v : m.tets[t]) in_shell[static_cast<std::size_t>(v)] = 1;
    } else {
      for (int v : m.tets[t]) inner[static_cast<std::size_t>(v)] = 1;
    }
  }
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5 * (labels.grid.size[0] - 1) * 0.5);
  const double a = 8, b = 16;
  auto exact = [&](int v) {
    const double r = (m.points[static_cast<std::size_t>(v)] - centre).norm();
    return (1 / a - 1 / r) / (1 / a - 1 / b);
  };
  // boundary nodes: on the ball (shared with label 2) or on the outer surface (a face with no neighbour)
  std::map<std::array<int, 3>, int> faces;
  for (const auto& t : shell)
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> k{t[static_cast<std::size_t>((f + 1) % 4)], t[static_cast<std::size_t>((f + 2) % 4)], t[static_cast<std::size_t>((f + 3) % 4)]};
      std::sort(k.begin(), k.end());
      ++faces[k];
    }
  std::map<int, double> fixed;
  for (const auto& [k, n] : faces)
    if (n == 1)
      for (int v : k) fixed[v] = exact(v);
  const HarmonicField u = solve_harmonic(m.points, shell, fixed);
  double worst = 0;
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (!in_shell[v] || fixed.count(static_cast<int>(v))) continue;
    worst = std::max(worst, std::abs(u.at(static_cast<int>(v)) - exact(static_cast<int>(v))));
  }
  std::cout << "shell r 8..16 mm, h " << h << " mm, " << shell.size() << " elements: largest interior nodal error " << worst << "\n";
  return worst;
}

TEST(HarmonicField, SphericalShellConvergesToTheClosedForm) {
  const double coarse = shell_error(2.0), fine = shell_error(1.0);
  EXPECT_LT(fine, 0.015);
  EXPECT_GT(coarse / fine, 2.5) << "second order: the error should fall about fourfold";
}

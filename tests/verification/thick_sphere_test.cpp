// Inflation of a thick-walled incompressible neo-Hookean sphere by an internal follower
// pressure, against the closed form. For W = mu/2 (I1 - 3), J = 1, a shell A <= R <= B deforms
// to a <= r <= b with r^3 - R^3 = a^3 - A^3; with the hoop stretch l = r / R the radial balance
// integrates to
//   P = mu [2/l + 1/(2 l^4)] evaluated from l_a to l_b
//     = mu (2/l_b + 1/(2 l_b^4) - 2/l_a - 1/(2 l_a^4)).
// The mesh is one octant (three structured blocks, symmetry supports on the coordinate planes).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/time_stepper.h"
#include "solve_helpers.h"
#include "structured_mesh.h"

using namespace pneuma;
using namespace pneuma::mechanics;

namespace {

constexpr double kInner = 10, kOuter = 20, kMu = 0.05;  // mm, mm, MPa

double closed_form_pressure(double stretch_inner) {
  const double la = stretch_inner;
  const double lb = std::cbrt(1 + (la * la * la - 1) * std::pow(kInner / kOuter, 3));
  auto g = [](double l) { return 2 / l + 1 / (2 * std::pow(l, 4)); };
  return kMu * (g(lb) - g(la));
}

// the inner stretch for a pressure, by bisection on the monotone branch below the limit point
double closed_form_inner_stretch(double pressure) {
  double lo = 1, hi = 1.4;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (closed_form_pressure(mid) < pressure ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

struct OctantMesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tets;
  std::vector<std::array<int, 3>> inner_faces;  // normals out of the body, into the cavity
  std::vector<int> inner_nodes;
};

// The octant's surface split at its centre direction into three quadrilateral patches, each a
// structured block (radius x two surface coordinates); coincident nodes merged.
OctantMesh octant_mesh(int n_radial, int n_surface) {
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX(), ey = Eigen::Vector3d::UnitY(), ez = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d c = Eigen::Vector3d::Ones().normalized();
  const std::array<std::array<Eigen::Vector3d, 4>, 3> patches = {{
      {ex, (ex + ey).normalized(), c, (ex + ez).normalized()},
      {ey, (ey + ez).normalized(), c, (ey + ex).normalized()},
      {ez, (ez + ex).normalized(), c, (ez + ey).normalized()},
  }};
  OctantMesh out;
  std::map<std::array<long, 3>, int> merged;
  auto key = [](const Eigen::Vector3d& p) {
    return std::array<long, 3>{std::lround(p.x() * 1e6), std::lround(p.y() * 1e6), std::lround(p.z() * 1e6)};
  };
  for (const auto& q : patches) {
    const auto block = test::structured_mesh(n_radial, n_surface, n_surface, [&](const Eigen::Vector3d& u) {
      const Eigen::Vector3d d = ((1 - u.y()) * (1 - u.z()) * q[0] + u.y() * (1 - u.z()) * q[1] + u.y() * u.z() * q[2] +
                                 (1 - u.y()) * u.z() * q[3])
                                    .normalized();
      return Eigen::Vector3d((kInner + (kOuter - kInner) * u.x()) * d);
    });
    std::vector<int> id(block.points.size());
    for (std::size_t v = 0; v < block.points.size(); ++v) {
      const auto [it, fresh] = merged.emplace(key(block.points[v]), static_cast<int>(out.points.size()));
      if (fresh) out.points.push_back(block.points[v]);
      id[v] = it->second;
    }
    for (const auto& t : block.tets) out.tets.push_back({id[static_cast<std::size_t>(t[0])], id[static_cast<std::size_t>(t[1])], id[static_cast<std::size_t>(t[2])], id[static_cast<std::size_t>(t[3])]});
    for (const auto& f : block.faces_on(0, 0)) out.inner_faces.push_back({id[static_cast<std::size_t>(f[0])], id[static_cast<std::size_t>(f[1])], id[static_cast<std::size_t>(f[2])]});
    for (int v : block.nodes_on(0, 0)) out.inner_nodes.push_back(id[static_cast<std::size_t>(v)]);
  }
  return out;
}

struct Inflation {
  double inner_stretch = 0;   // mean deformed inner radius / A
  double spread = 0;          // max - min deformed inner radius / A
};

Inflation inflate(int n_radial, int n_surface, double pressure) {
  const OctantMesh mesh = octant_mesh(n_radial, n_surface);
  ElementLaw law;
  law.neo_hookean = {kMu, 0};
  law.volumetric = Volumetric::Mixed;
  FeModel m = test::single_law_model(mesh.points, mesh.tets, law, "shell");
  test::add_symmetry_supports(m);
  m.pressures.push_back({"inflation", mesh.inner_faces, pressure, Curve::ramp(0, 1, 0, 1)});
  MechanicsProblem pb(std::move(m));
  MechanicsState s = pb.initial_state();
  const SolveRun run = test::solve_in_steps(pb, s, 5, 1e-10);
  EXPECT_TRUE(run.completed) << run.failure;
  Inflation out;
  double lo = 1e9, hi = 0, sum = 0;
  for (int v : mesh.inner_nodes) {
    const Eigen::Vector3d x = mesh.points[static_cast<std::size_t>(v)] + s.u.segment<3>(3 * v);
    lo = std::min(lo, x.norm()), hi = std::max(hi, x.norm()), sum += x.norm();
  }
  out.inner_stretch = sum / static_cast<double>(mesh.inner_nodes.size()) / kInner;
  out.spread = (hi - lo) / kInner;
  return out;
}

}  // namespace

TEST(ThickWalledSphere, InflationMatchesTheClosedForm) {
  const double pressure = closed_form_pressure(1.25);  // a 25 % hoop stretch at the cavity
  const double exact = closed_form_inner_stretch(pressure);
  ASSERT_NEAR(exact, 1.25, 1e-10) << "the bisection inverts the closed form";
  std::map<int, double> stretch, error;
  for (int n : {2, 4, 8}) {
    const Inflation r = inflate(n, n, pressure);
    stretch[n] = r.inner_stretch;
    error[n] = std::abs(r.inner_stretch - exact) / (exact - 1);
    std::cout << "thick sphere, " << n << " radial x " << n << " x " << n << " per patch: inner stretch " << r.inner_stretch
              << " (closed form " << exact << "), relative error of the radial displacement " << error[n]
              << ", spread " << r.spread << "\n";
    if (n >= 4) {
      EXPECT_LT(r.spread, 0.02) << "the cavity stays spherical";
    }
  }
  // P1 on a faceted cavity: the error is O(h^2) (measured 0.146, 0.041, 0.0108), so the
  // closed form is checked where the discretisation error is gone: the Richardson extrapolation
  // of the two finer meshes, within 0.2 % of the radial displacement.
  const double order = std::log2(error[4] / error[8]);
  EXPECT_GT(order, 1.7) << "second-order convergence of the cavity radius";
  EXPECT_LT(order, 2.3);
  EXPECT_LT(error[8], 0.015) << "the finest mesh itself within 1.5 %";
  const double extrapolated = (4 * stretch[8] - stretch[4]) / 3;
  std::cout << "Richardson extrapolation: inner stretch " << extrapolated << "\n";
  EXPECT_NEAR(extrapolated, exact, 0.002 * (exact - 1)) << "the converged cavity radius is the closed form's";
}

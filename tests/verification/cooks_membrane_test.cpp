// Cook's membrane, plane strain, incompressible (the muscle matrix, c [exp(b (I1bar - 3)) - 1]):
// the evidence for the mixed element. The stabilised P1-P1 (u, p) tetrahedron converges under
// refinement from coarse meshes; the displacement-only tetrahedron with a volumetric penalty
// (bulk modulus 1000 times the shear modulus, Poisson's ratio 0.4995) locks: far too stiff on
// the same meshes. Reference: the mixed element on a 32 x 32 mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/time_stepper.h"
#include "cooks_membrane_model.h"
#include "solve_helpers.h"

using namespace pneuma;
using namespace pneuma::mechanics;

namespace {

// vertical displacement of the top right corner (48, 60)
double cooks_tip_displacement(int n, Volumetric volumetric, double beta = ElementLaw{}.stabilisation) {
  auto c = test::cooks_membrane(n, volumetric, beta);
  MechanicsProblem pb(std::move(c.model));
  MechanicsState s = pb.initial_state();
  const SolveRun run = test::solve_in_steps(pb, s, 4, 1e-9);
  EXPECT_TRUE(run.completed) << run.failure;
  return s.u(3 * c.tip_node + 1);
}

}  // namespace

TEST(CooksMembrane, MixedElementConvergesAndPenaltyElementLocks) {
  const double reference = cooks_tip_displacement(64, Volumetric::Mixed);
  std::map<int, std::pair<double, double>> tip;
  for (int n : {4, 8, 16, 32}) tip[n] = {cooks_tip_displacement(n, Volumetric::Mixed), cooks_tip_displacement(n, Volumetric::Penalty)};
  std::cout << "Cook's membrane, tip displacement (mm); mixed 64 x 64: " << reference << "\n";
  for (const auto& [n, d] : tip) std::cout << "  " << n << " x " << n << ": mixed " << d.first << ", penalty " << d.second << "\n";
  EXPECT_GT(reference, 5) << "a large deformation";
  EXPECT_NEAR(tip[8].first, reference, 0.08 * reference) << "mixed, 8 x 8";
  EXPECT_NEAR(tip[16].first, reference, 0.03 * reference) << "mixed, 16 x 16";
  for (int n : {4, 8}) {
    const double e = std::abs(tip[n].first - reference), e2 = std::abs(tip[2 * n].first - reference);
    EXPECT_GT(e / e2, 1.8) << "mixed: the error at least nearly halves from " << n << " to " << 2 * n;
  }
  EXPECT_LT(tip[16].second, 0.5 * reference) << "penalty, 16 x 16: locked";
  EXPECT_LT(tip[32].second, 0.6 * reference) << "penalty, 32 x 32: still locked";
}

// The stabilisation parameter beta in tau = beta h^2 / mu: too small and the element is still
// stiff on coarse meshes, too large and it overshoots (an artificial compressibility). The
// default 0.3 was chosen from this sweep (docs/solve.md).
TEST(CooksMembrane, StabilisationSweep) {
  const double reference = cooks_tip_displacement(32, Volumetric::Mixed);
  for (double beta : {0.03, 0.1, 0.3, 1.0}) {
    std::cout << "beta " << beta << ":";
    for (int n : {4, 8, 16}) std::cout << " " << n << " x " << n << " " << cooks_tip_displacement(n, Volumetric::Mixed, beta);
    std::cout << "\n";
  }
  // with the default, 8 x 8 is closer to the fine mesh than with a tenth of it
  EXPECT_LT(std::abs(cooks_tip_displacement(8, Volumetric::Mixed) - reference),
            std::abs(cooks_tip_displacement(8, Volumetric::Mixed, 0.1 * ElementLaw{}.stabilisation) - reference));
}

// Linear-elastic bending against a closed form: a slender cantilever (48 x 4 x 1 mm, E = 1,
// nu = 1/3), clamped at one end, a shear force at the other; the tip deflection tends to
// Timoshenko's P L^3 / (3 E I) + P L / (kappa G A), kappa = 5/6. The compressible neo-Hookean
// law under a millionth of the load is linear elastic with the same E and nu. P1 tetrahedra are
// stiff in bending and converge from below at second order; the Richardson extrapolation of the
// two finer meshes is checked (the clamp also holds u_z, so slightly stiffer than the beam).
TEST(LinearElasticBending, SlenderCantileverTendsToTimoshenko) {
  const double L = 48, H = 4, t = 1, E = 1, nu = 1.0 / 3, load_scale = 1e-6;
  const double I = t * H * H * H / 12, G = E / (2 * (1 + nu));
  const double timoshenko = L * L * L / (3 * E * I) + L / (5.0 / 6 * G * H * t);
  std::map<int, double> tip;
  for (int n : {12, 24, 48}) {
    const int nx = 4 * n, ny = n / 4;
    const auto mesh = test::structured_mesh(nx, ny, 1, [&](const Eigen::Vector3d& u) { return Eigen::Vector3d(L * u.x(), H * u.y(), t * u.z()); });
    FeModel m = test::single_law_model(mesh.points, mesh.tets, test::linear_elastic_law(E, nu));
    m.supports.push_back({"clamped", mesh.nodes_on(0, 0), {true, true, true}});
    m.tractions.push_back({"shear", mesh.faces_on(0, 1), Eigen::Vector3d(0, load_scale / (H * t), 0), Curve::constant(1)});
    MechanicsProblem pb(std::move(m));
    MechanicsState s = pb.initial_state();
    ASSERT_TRUE(test::solve_in_steps(pb, s, 1, 1e-10).completed);
    double sum = 0;
    for (int j = 0; j <= ny; ++j)
      for (int k = 0; k <= 1; ++k) sum += s.u(3 * mesh.node(nx, j, k) + 1);
    tip[n] = sum / (2 * (ny + 1)) / load_scale;
    std::cout << "cantilever " << nx << " x " << ny << ": tip " << tip[n] << " (Timoshenko " << timoshenko << ")\n";
    EXPECT_LT(tip[n], timoshenko) << "a conforming displacement element is stiffer than the beam";
  }
  const double ratio = (tip[24] - tip[12]) / (tip[48] - tip[24]);
  EXPECT_GT(ratio, 2.5) << "second-order convergence (ratio 4 in the limit)";
  const double extrapolated = tip[48] + (tip[48] - tip[24]) / (ratio - 1);
  std::cout << "cantilever: extrapolated " << extrapolated << "\n";
  EXPECT_NEAR(extrapolated, timoshenko, 0.01 * timoshenko);
}

// Cook's membrane in linear elasticity (E = 1, nu = 1/3, a total shear force of 1, plane stress
// as a thin slab with free faces). The published 23.96 (Cook et al. 1989; Belytschko et al.
// 2014; FinEtools' converged 23.97) is the vertical displacement at the MIDDLE of the loaded edge,
// (48, 52), not at the top corner (48, 60): the corner, where the edge's shear traction meets the
// free top edge, converges to about 25.1 and slowly (the independent CST code,
// scripts/reference/cooks_membrane_cst.py, gives 24.79 there at 64 x 64 and 23.77 at mid-edge).
// Asserted: monotone convergence at both points, the Richardson extrapolation of the mid-edge
// value within 1 % of 23.96, and the corner's 64 x 64 value within 1 % of the CST code's.
TEST(CooksMembrane, LinearLimitConvergesToThePublishedMidEdgeDisplacement) {
  const double load_scale = 1e-3, thickness = 1, published = 23.96;
  std::map<int, double> corner, mid_edge;
  for (int n : {8, 16, 32, 64}) {
    const auto mesh = test::cooks_membrane_mesh(n, thickness);
    FeModel m = test::single_law_model(mesh.points, mesh.tets, test::linear_elastic_law(1, 1.0 / 3));
    m.supports.push_back({"clamped", mesh.nodes_on(0, 0), {true, true, true}});
    m.tractions.push_back({"shear", mesh.faces_on(0, 1), Eigen::Vector3d(0, load_scale / (16 * thickness), 0), Curve::constant(1)});
    MechanicsProblem pb(std::move(m));
    MechanicsState s = pb.initial_state();
    ASSERT_TRUE(test::solve_in_steps(pb, s, 1, 1e-10).completed);
    const auto uy = [&](int j) { return 0.5 * (s.u(3 * mesh.node(n, j, 0) + 1) + s.u(3 * mesh.node(n, j, 1) + 1)) / load_scale; };
    corner[n] = uy(n);
    mid_edge[n] = uy(n / 2);
    std::cout << "Cook's membrane, linear, plane stress, " << n << " x " << n << ": mid-edge " << mid_edge[n] << ", corner " << corner[n] << "\n";
  }
  for (auto* tip : {&corner, &mid_edge})
    for (int n : {8, 16}) {
      EXPECT_GT((*tip)[2 * n], (*tip)[n]);
      EXPECT_GT(((*tip)[2 * n] - (*tip)[n]) / ((*tip)[4 * n] - (*tip)[2 * n]), 2.0) << "the increments shrink from " << n;
    }
  const double ratio = (mid_edge[32] - mid_edge[16]) / (mid_edge[64] - mid_edge[32]);
  const double extrapolated = mid_edge[64] + (mid_edge[64] - mid_edge[32]) / (ratio - 1);
  std::cout << "Cook's membrane, linear, plane stress: mid-edge extrapolated " << extrapolated << " (published " << published << ")\n";
  EXPECT_NEAR(extrapolated, published, 0.01 * published);
  EXPECT_NEAR(corner[64], 24.79, 0.01 * 24.79) << "the independent CST value at the corner, 64 x 64 (different element, same limit)";
}

// Cook's membrane nearly incompressible, in plane strain, the linear limit of Krysl's benchmark
// (FinEtools; Krysl, "Mean-strain eight-node hexahedron with optimized energy-sampling
// stabilization", 2016): Lame lambda = 7500, G = 0.375 (nu = 0.49997), a total shear force of 1
// per unit thickness; the mid-edge (48, 52) displacement converges to 16.4326 (NICE-T6 with
// Richardson extrapolation). The mixed P1-P1 element, with the bulk modulus
// kappa = lambda + 2 G / 3, converges to it from three meshes; the displacement-only tetrahedron
// with the same moduli locks (29 % of the answer at 16 x 16).
TEST(CooksMembrane, NearlyIncompressibleConvergesToThePublishedValueWithoutLocking) {
  const double lambda = 0.75e4, G = 0.375, published = 16.432584376299037, load_scale = 1e-4;
  const auto tip_displacement = [&](int n, Volumetric volumetric) {
    const double thickness = 44.0 / n;  // plane strain: one layer, the faces held in z
    const auto mesh = test::cooks_membrane_mesh(n, thickness);
    ElementLaw law;
    law.neo_hookean = {G, lambda};
    law.volumetric = volumetric;
    if (volumetric == Volumetric::Mixed) law.bulk_modulus = lambda + 2 * G / 3;
    FeModel m = test::single_law_model(mesh.points, mesh.tets, law);
    std::vector<int> all(mesh.points.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    m.supports.push_back({"plane_strain", all, {false, false, true}});
    m.supports.push_back({"clamped", mesh.nodes_on(0, 0), {true, true, true}});
    m.tractions.push_back({"shear", mesh.faces_on(0, 1), Eigen::Vector3d(0, load_scale / 16, 0), Curve::constant(1)});
    MechanicsProblem pb(std::move(m));
    MechanicsState s = pb.initial_state();
    // the displacement-only system is ill-conditioned (kappa / G = 2e4): its residual stagnates
    // at 1.6e-6 of the first, so it stops at 1e-5 of it (still 1e-5 of the applied force)
    const SolveRun run = test::solve_in_steps(pb, s, 1, volumetric == Volumetric::Mixed ? 1e-10 : 1e-5);
    EXPECT_TRUE(run.completed) << run.failure;
    return s.u(3 * mesh.node(n, n / 2, 0) + 1) / load_scale;
  };
  std::map<int, double> mixed;
  for (int n : {8, 16, 32}) {
    mixed[n] = tip_displacement(n, Volumetric::Mixed);
    std::cout << "Cook's membrane, nu = 0.49997, plane strain, " << n << " x " << n << ": mixed " << mixed[n] << " (published " << published << ")\n";
  }
  const double locked16 = tip_displacement(16, Volumetric::Compressible), locked32 = tip_displacement(32, Volumetric::Compressible);
  std::cout << "  displacement-only: 16 x 16 " << locked16 << ", 32 x 32 " << locked32 << "\n";
  EXPECT_LT(std::abs(mixed[16] - published), std::abs(mixed[8] - published));
  EXPECT_LT(std::abs(mixed[32] - published), std::abs(mixed[16] - published));
  EXPECT_NEAR(mixed[32], published, 0.01 * published) << "32 x 32 within 1 %";
  const double ratio = (mixed[16] - mixed[8]) / (mixed[32] - mixed[16]);
  const double extrapolated = mixed[32] + (mixed[32] - mixed[16]) / (ratio - 1);
  std::cout << "  mixed, extrapolated: " << extrapolated << " (convergence ratio " << ratio << ")\n";
  EXPECT_NEAR(extrapolated, published, 0.003 * published) << "the Richardson extrapolation within 0.3 %";
  EXPECT_LT(locked16, 0.4 * published) << "the displacement-only element locks";
  EXPECT_LT(locked32, 0.5 * published) << "and refinement barely frees it";
}

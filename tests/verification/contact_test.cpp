// Frictionless penalty contact (node to triangle) on a block sliding on a block, non-matching
// meshes: the upper block (6 x 6 x 4 mm, 3 x 3 x 2 cells) is pressed onto the lower one
// (10 x 10 x 5 mm, 4 x 4 x 2 cells, its bottom fixed) by a traction P on its top while its top
// is moved 1 mm sideways. Poisson's ratio 0, so the upper block is in uniaxial stress whatever
// its lateral supports; the lower block is 1000 times stiffer, so its top stays flat (on a
// dished master surface the normals tilt, and a frictionless contact then does carry a
// sideways component: 2e-4 of the load with equal stiffnesses). Checks: force balance (the contact force and the lower block's support
// reaction are P times the upper block's area), frictionless (no sideways force is needed to
// slide it), the penetration is the penalty law's P / penalty and within the tolerance, and the
// slave surface slid the full millimetre.

#include <gtest/gtest.h>

#include "mechanics/assembly/mechanics_problem.h"
#include "mechanics/solver/time_stepper.h"
#include "solve_helpers.h"
#include "structured_mesh.h"

using namespace pneuma;
using namespace pneuma::mechanics;

TEST(Contact, BlockSlidingOnABlockIsFrictionlessInBalanceAndDoesNotPenetrate) {
  const double P = 0.01, penalty = 10, slide = 1.0;  // MPa, MPa/mm, mm: penetration P / penalty = 1e-3 mm
  const test::StructuredMesh lower = test::structured_mesh(4, 4, 2, [](const Eigen::Vector3d& u) { return Eigen::Vector3d(10 * u.x(), 10 * u.y(), 5 * u.z()); });
  const test::StructuredMesh upper =
      test::structured_mesh(3, 3, 2, [](const Eigen::Vector3d& u) { return Eigen::Vector3d(2 + 6 * u.x(), 2 + 6 * u.y(), 5 + 4 * u.z()); });
  const test::TwoBodies both = test::two_bodies(lower, upper);
  const int offset = both.offset;
  FeModel m = test::single_law_model(both.points, both.tets, test::linear_elastic_law(10, 0), "upper");
  m.laws.push_back(test::linear_elastic_law(1e4, 0));
  m.law_names.push_back("lower");
  for (std::size_t e = 0; e < lower.tets.size(); ++e) m.law_of[e] = 1;
  FixedSupport bottom;
  bottom.name = "lower_bottom";
  bottom.nodes = lower.nodes_on(2, 0);
  m.supports.push_back(bottom);
  FixedSupport top;
  top.name = "upper_top";
  top.nodes = both.second(upper.nodes_on(2, 1));
  top.components = {true, true, false};
  top.displacement = Eigen::Vector3d(slide, 0, 0);
  top.scale = Curve::ramp(0, 1, 0, 1);
  m.supports.push_back(top);
  SurfaceTraction load;
  load.name = "press";
  load.triangles = both.second(upper.faces_on(2, 1));
  load.traction = Eigen::Vector3d(0, 0, -P);
  load.scale = Curve::ramp(0, 1, 0, 1);
  m.tractions.push_back(load);
  ContactPair c;
  c.name = "upper_on_lower";
  c.slave_faces = both.second(upper.faces_on(2, 0));
  c.master_faces = lower.faces_on(2, 1);  // normals out of the lower block (+z)
  c.penalty = penalty;
  c.search_radius = 5;
  m.contacts.push_back(c);
  const MechanicsProblem pb(m);
  MechanicsState s = pb.initial_state();
  const SolveRun run = test::solve_in_steps(pb, s, 5, 1e-10);
  ASSERT_TRUE(run.completed) << run.failure;

  const double area = 36, total = P * area;
  const MechanicsProblem::ContactState cs = pb.contact_state(s, 0);
  const Eigen::Vector3d reaction_bottom = pb.support_reaction(s, 1, "lower_bottom");
  const Eigen::Vector3d reaction_top = pb.support_reaction(s, 1, "upper_top");
  std::printf("contact: %d slave nodes active, max penetration %.3e mm (P/penalty %.3e), force on the lower block (%.3e, %.3e, %.4f) N (P A = %.4f), "
              "sideways force to slide %.2e N\n",
              cs.active, cs.max_penetration, P / penalty, cs.force_on_master.x(), cs.force_on_master.y(), cs.force_on_master.z(), total, reaction_top.x());
  EXPECT_EQ(cs.active, 16);  // every node of the upper block's bottom
  EXPECT_NEAR(cs.force_on_master.z(), -total, 1e-6 * total);
  EXPECT_NEAR(reaction_bottom.z(), total, 1e-6 * total);  // the support pushes the lower block up
  EXPECT_LT(std::abs(cs.force_on_master.x()) + std::abs(cs.force_on_master.y()), 1e-6 * total);
  EXPECT_LT(std::abs(reaction_top.x()), 1e-6 * total);  // frictionless: sliding takes no force
  EXPECT_NEAR(cs.max_penetration, P / penalty, 0.02 * P / penalty);
  EXPECT_LT(cs.max_penetration, 1.1e-3);  // the tolerance the penalty was chosen for
  for (int v : upper.nodes_on(2, 0)) EXPECT_NEAR(s.u(3 * (v + offset)), slide, 1e-6);
}

// A node on both surfaces of a pair (the tied border of a split interface, docs/breathing.md)
// is joined to both sides and cannot separate: it is no slave node. Here the master surface
// folds under itself, as a voxel-derived interface can at a step: node D, a corner of master
// face G and of slave face H, lies 0.2 mm behind master face F, inside its outline. As a slave
// node it would be pressed out through F at rest (on the anatomy, such nodes wrecked the first
// step: the solve of docs/breathing.md failed at every cut-back).
TEST(Contact, ANodeOnBothSurfacesIsNoSlaveNode) {
  // lower tet (A, B, C, E) under face F = ABC; a second lower tet (D, P, Q, R) with face G = DPQ;
  // an upper tet (D, S, T, V) with face H = DST
  const std::vector<Eigen::Vector3d> X = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, -4},        // A B C E
                                          {1, 1, -0.2}, {3, 1, -2}, {1, 3, -2}, {1, 1, -3},    // D P Q R
                                          {3, 1, 2}, {1, 3, 2}, {1, 1, 3}};                    // S T V
  enum { A, B, C, E, D, P, Q, R, S, T, V };
  std::vector<std::array<int, 4>> tets = {{A, B, C, E}, {D, P, Q, R}, {D, S, T, V}};
  for (auto& t : tets) {  // positively oriented
    if ((X[static_cast<std::size_t>(t[1])] - X[static_cast<std::size_t>(t[0])]).cross(X[static_cast<std::size_t>(t[2])] - X[static_cast<std::size_t>(t[0])]).dot(X[static_cast<std::size_t>(t[3])] - X[static_cast<std::size_t>(t[0])]) < 0)
      std::swap(t[1], t[2]);
  }
  FeModel m = test::single_law_model(X, tets, test::linear_elastic_law(10, 0.3), "solid");
  FixedSupport all_but_D;
  all_but_D.name = "all_but_D";
  for (int v = 0; v < static_cast<int>(X.size()); ++v)
    if (v != D) all_but_D.nodes.push_back(v);
  m.supports.push_back(all_but_D);
  ContactPair c;
  c.name = "folded";
  c.master_faces = {{A, B, C}, {D, P, Q}};  // F: normal +z, out of the lower tet
  c.slave_faces = {{D, S, T}};              // H
  c.penalty = 10;
  c.search_radius = 5;
  m.contacts.push_back(c);
  const MechanicsProblem pb(m);
  MechanicsState s = pb.initial_state();
  EXPECT_EQ(pb.contact_state(s, 0).active, 0) << "D is behind F by 0.2 mm, but it is no slave node";
  Eigen::VectorXd residual;
  pb.assemble(s, StepTime(0.0), residual, nullptr);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12) << "no force on D at rest";
}

#pragma once
// Cook's membrane (a tapered plate, clamped on its short edge, sheared on the far edge), plane
// strain, in the incompressible muscle matrix c [exp(b (I1bar - 3)) - 1]: the model shared by
// the locking test (cooks_membrane_test.cpp) and the wall-time benchmark (bench/cooks_membrane.cpp).
#include "mechanics/assembly/fe_model.h"
#include "solve_helpers.h"
#include "structured_mesh.h"

namespace pneuma::test {

struct CooksMembrane {
  mechanics::FeModel model;
  int tip_node = -1;  // the top right corner (48, 60)
};

// The tapered plate (0, 0), (48, 44), (48, 60), (0, 44), n x n cells, one layer of the given
// thickness; the far edge is the unit plane x = 1, the clamped edge x = 0.
inline StructuredMesh cooks_membrane_mesh(int n, double thickness) {
  return structured_mesh(n, n, 1, [&](const Eigen::Vector3d& u) {
    const double x = 48 * u.x();
    const double y_low = 44 * u.x(), y_high = 44 + 16 * u.x();
    return Eigen::Vector3d(x, y_low + (y_high - y_low) * u.y(), thickness * u.z());
  });
}

inline CooksMembrane cooks_membrane(int n, mechanics::Volumetric volumetric, double beta = mechanics::ElementLaw{}.stabilisation) {
  using namespace mechanics;
  // one layer through the thickness, as thick as an element is wide: plane strain does not
  // depend on the thickness, and flat tetrahedra would (traction per area, force scales with it)
  const auto mesh = cooks_membrane_mesh(n, 44.0 / n);
  ElementLaw law;
  law.kind = LawKind::Muscle;
  law.volumetric = volumetric;
  law.stabilisation = beta;
  if (volumetric == Volumetric::Penalty) law.bulk_modulus = 1000 * initial_shear_modulus(law.muscle);
  CooksMembrane c;
  c.model = single_law_model(mesh.points, mesh.tets, law, "membrane");
  FeModel& m = c.model;
  m.fibre.assign(mesh.tets.size(), Eigen::Vector3d::UnitZ());  // out of plane: the fibre never stretches
  std::vector<int> all(mesh.points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  m.supports.push_back({"plane_strain", all, {false, false, true}});
  m.supports.push_back({"clamped", mesh.nodes_on(0, 0), {true, true, true}});
  m.tractions.push_back({"shear", mesh.faces_on(0, 1), Eigen::Vector3d(0, 0.002, 0), Curve::ramp(0, 1, 0, 1)});
  c.tip_node = mesh.node(n, n, 0);
  return c;
}

}  // namespace pneuma::test

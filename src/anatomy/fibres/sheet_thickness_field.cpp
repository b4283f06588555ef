#include "anatomy/fibres/sheet_thickness_field.h"

#include <map>

#include "mechanics/elements/laplace_p1.h"
#include "meshing/mesh_topology.h"

namespace pneuma::fibres {

std::optional<std::vector<Eigen::Vector3d>> sheet_thickness_gradients(const MeshContext& ctx, const std::vector<std::array<int, 4>>& tets,
                                                                      const std::function<SheetFace(std::size_t, int)>& face_side) {
  std::map<int, int> bits_of;  // node -> bit 1 Low, bit 2 High
  for (std::size_t i = 0; i < tets.size(); ++i)
    for (int f = 0; f < 4; ++f) {
      const SheetFace side = face_side(i, f);
      if (side == SheetFace::None) continue;
      for (int v : meshing::outward_face(tets[i], f)) bits_of[v] |= side == SheetFace::Low ? 1 : 2;
    }
  std::map<int, double> fixed;
  bool has_low = false, has_high = false;
  for (const auto& [v, bits] : bits_of)
    if (bits == 1) fixed[v] = 0, has_low = true;
    else if (bits == 2) fixed[v] = 1, has_high = true;
  if (!has_low || !has_high) return std::nullopt;
  const auto u = mechanics::solve_harmonic(ctx.mesh.points, tets, fixed);
  std::vector<Eigen::Vector3d> gradient(tets.size());
  for (std::size_t i = 0; i < tets.size(); ++i) gradient[i] = mechanics::harmonic_gradient(u, ctx.mesh.points, tets[i]);
  return gradient;
}

}  // namespace pneuma::fibres

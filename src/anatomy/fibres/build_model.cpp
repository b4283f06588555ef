#include "anatomy/fibres/build_model.h"

#include <algorithm>

#include "anatomy/fibres/diaphragm_fibres.h"
#include "anatomy/fibres/fragments.h"
#include "anatomy/fibres/intercostal_fibres.h"
#include "anatomy/fibres/landmarks.h"
#include "anatomy/fibres/mesh_context.h"
#include "anatomy/fibres/muscle_identity.h"
#include "anatomy/label_schema.h"

namespace pneuma::fibres {

namespace {

// Parasternal position between the sternum (0) and the ribs' bone (1): d_s / (d_s + d_r) from
// the element's centroid to the nearest sternum node and the nearest rib node.
void sternal_positions(const MeshContext& ctx, FibreModel& model) {
  const auto& m = ctx.mesh;
  model.sternal_position.assign(m.tets.size(), 0);
  const auto sternum = ctx.nodes_of([](int l) { return l == schema::kSternum; });
  const auto ribs = ctx.nodes_of([](int l) { return schema::is_rib(static_cast<std::uint8_t>(l)); });
  if (sternum.empty() || ribs.empty()) {
    if (std::find(model.muscle.begin(), model.muscle.end(), Muscle::Parasternal) != model.muscle.end())
      model.notes.push_back("parasternal: no sternum or no rib; sternal position left at 0");
    return;
  }
  auto nearest = [&](const Eigen::Vector3d& c, const std::vector<int>& nodes) {
    double d = 1e300;
    for (int v : nodes) d = std::min(d, (m.points[static_cast<std::size_t>(v)] - c).squaredNorm());
    return std::sqrt(d);
  };
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    if (model.muscle[t] != Muscle::Parasternal) continue;
    const double ds = nearest(ctx.centroid[t], sternum), dr = nearest(ctx.centroid[t], ribs);
    model.sternal_position[t] = ds + dr > 0 ? ds / (ds + dr) : 0;
  }
}

}  // namespace

FibreModel build_fibre_model(const meshing::TetMesh& mesh, const FibreParams& params, const std::vector<ActivationRule>& rules,
                             const LabelVolume* tissue) {
  FibreModel model;
  const MeshContext ctx(mesh);
  if (!ctx.axis.from_vertebrae) model.notes.push_back("no vertebrae: the body axis is the middle of the mesh");
  assign_identity(mesh, model);
  intercostal_fibres(ctx, params, model);
  diaphragm_fibres(ctx, model);
  assign_fragments(ctx, params, model);
  sternal_positions(ctx, model);
  apply_activation(rules, model);
  model.landmarks = find_landmarks(ctx, params, tissue);
  return model;
}

}  // namespace pneuma::fibres

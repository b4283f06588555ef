#pragma once
// The reference-state geometry of the metrics, from the model the fibres stage made
// (model.vtu's tetrahedra and labels, landmarks.json) and, for image motions, from the
// tissue labels on the displacement field's own grid.
#include <vector>

#include <nlohmann/json.hpp>

#include "core/volume.h"
#include "measure/motion_metrics.h"
#include "meshing/tet_mesh.h"

namespace pneuma::measure {

// Ribs from landmarks.json's rib node sets; L1-L3 where their lines (landmarks.json
// "diaphragm.lines") leave the top of the diaphragm (costal, crural, central tendon) of the
// model; the right dome apex; point a. Missing pieces are left out, with a note.
MeasureReference reference_from_model(const meshing::TetMesh& model, const nlohmann::json& landmarks);

// Each rib's points as the centres of the field grid's voxels that lie in that rib of `tissue`
// (nearest tissue voxel): a displacement field is then read at its own samples, not
// interpolated across the bone's edge. Ribs with fewer than `min_points` voxels are left out.
std::vector<MeasureReference::Rib> rib_voxel_points(const LabelVolume& tissue, const Grid& field_grid, std::size_t min_points = 10);

}  // namespace pneuma::measure

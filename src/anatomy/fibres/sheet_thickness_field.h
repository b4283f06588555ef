#pragma once
// A muscle sheet's normal in each of its elements, from a harmonic field through its thickness:
// 0 on the nodes of its faces on one side, 1 on those of the other (a node on both, or on
// neither, is free). Its gradient follows the sheet also where it wraps round a rib or folds and
// face averages tilt. The intercostal and the diaphragm fibres use it to keep fibres in the sheet.
#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "anatomy/fibres/mesh_context.h"

namespace pneuma::fibres {

enum class SheetFace { None, Low, High };  // decides nothing; the field's 0 side; its 1 side

// `face_side(i, f)`: the side of face f (meshing::outward_face numbering) of the sheet's element
// i. Each element's gradient, not normalised; nothing when the sheet has no Low or no High face.
std::optional<std::vector<Eigen::Vector3d>> sheet_thickness_gradients(const MeshContext& ctx, const std::vector<std::array<int, 4>>& tets,
                                                                      const std::function<SheetFace(std::size_t, int)>& face_side);

}  // namespace pneuma::fibres

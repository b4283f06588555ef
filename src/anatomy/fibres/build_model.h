#pragma once
// All fibre rules in order on one mesh (interface triangles present: rebuild them after reading).
#include <vector>

#include "anatomy/fibres/activation_rules.h"
#include "anatomy/fibres/fibre_model.h"

namespace pneuma::fibres {

// `tissue` (optional): the labelled volume the mesh was made from (rib neck axes from voxels).
FibreModel build_fibre_model(const meshing::TetMesh& mesh, const FibreParams& params, const std::vector<ActivationRule>& rules,
                             const LabelVolume* tissue = nullptr);

}  // namespace pneuma::fibres

#pragma once
// Which muscle each element is (from its tissue label), its side and its interspace.
#include "anatomy/fibres/fibre_model.h"

namespace pneuma::fibres {

void assign_identity(const meshing::TetMesh& mesh, FibreModel& model);

}  // namespace pneuma::fibres

#pragma once
// Fragments (thesis §2.2.3, Figs. 2-11, 2-12): each intercostal layer of each side is split by
// its angle about the body axis into `fragments` equal sectors between its dorsal and ventral
// extremes (8 of about 20 deg on the thesis's model), numbered 1 (dorsal) to 8 (ventral). The
// parasternal layer is the internal layer's ventral part. Also fills the normalised positions the
// activation rules use: `ventral` (0..1 across the layer's angles) and `interspace_position`
// (0 at the layer's highest interspace, 1 at its lowest).
#include "anatomy/fibres/fibre_model.h"
#include "anatomy/fibres/mesh_context.h"

namespace pneuma::fibres {

void assign_fragments(const MeshContext& ctx, const FibreParams& params, FibreModel& model);

}  // namespace pneuma::fibres

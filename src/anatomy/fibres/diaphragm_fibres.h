#pragma once
// Diaphragm fibres (thesis §3.1; ANATOMY.md "Diaphragm"): radial, from the central tendon to the
// attachments on the ribs, cartilages, sternum and vertebrae. A Laplace field on the muscular
// diaphragm (costal and crural parts) is 0 where it meets the central tendon and 1 along its
// insertion (where it meets ribs, cartilage, sternum, vertebrae or intercostals and, beyond
// them, the abdomen or soft tissue: its lower border); its gradient, tangent to the sheet by construction (zero
// flux through the free surfaces), is the fibre direction. The tendon itself has no fibres.
#include "anatomy/fibres/fibre_model.h"
#include "anatomy/fibres/mesh_context.h"

namespace pneuma::fibres {

void diaphragm_fibres(const MeshContext& ctx, FibreModel& model);

}  // namespace pneuma::fibres

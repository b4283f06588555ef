#pragma once
// Intercostal fibres from harmonic frames (thesis §2.1.1, Fig. 2; ANATOMY.md "Intercostal
// muscles"). On each interspace sheet (external, internal and parasternal layers of one side
// and interspace) a Laplace field u is 1 on the upper rib (and its cartilage) and 0 on the lower:
// a = grad u / |grad u| runs across the interspace, upwards. The outward chest-wall normal n is
// the area-weighted mean normal of the sheet's faces on the soft tissue and the pleura within
// 6 mm (turned to face away from the body axis), made orthogonal to a, and the along-rib
// direction t = a x n, signed to point towards the ventral end. In the sheet's plane (t, a):
//   external:    f =  cos(b) t - sin(b) a   from the upper rib obliquely down, towards the ventral end
//   internal:    f = -cos(b) t - sin(b) a   down, towards the dorsal end, crossing the external
//   parasternal: f = -cos(b) t - sin(b) a   between the cartilages, down and away from the sternum
// with b the angle between fibre and rib (55 deg by default: 50-60 deg [ANATOMY.md, E]; external
// and internal then cross at 70 deg, "roughly at right angles" but rarely exactly [S]).
#include "anatomy/fibres/fibre_model.h"
#include "anatomy/fibres/mesh_context.h"

namespace pneuma::fibres {

void intercostal_fibres(const MeshContext& ctx, const FibreParams& params, FibreModel& model);

}  // namespace pneuma::fibres

#include "anatomy/fibres/muscle_identity.h"

#include "anatomy/label_schema.h"

namespace pneuma::fibres {

std::string muscle_name(Muscle m) {
  switch (m) {
    case Muscle::External: return "external_intercostal";
    case Muscle::Internal: return "internal_intercostal";
    case Muscle::Parasternal: return "parasternal_intercostal";
    case Muscle::DiaphragmCostal: return "diaphragm_costal";
    case Muscle::DiaphragmCrural: return "diaphragm_crural";
    case Muscle::Tendon: return "central_tendon";
    default: return "none";
  }
}

void assign_identity(const meshing::TetMesh& mesh, FibreModel& model) {
  const std::size_t n = mesh.tets.size();
  model.muscle.assign(n, Muscle::None);
  model.side.assign(n, 0);
  model.interspace.assign(n, 0);
  using T = schema::Tissue;
  for (std::size_t t = 0; t < n; ++t) {
    const auto d = schema::describe(static_cast<std::uint8_t>(mesh.tet_label[t]));
    if (!d) continue;
    model.side[t] = d->side;
    switch (d->tissue) {
      case T::ExternalIntercostal: model.muscle[t] = Muscle::External; model.interspace[t] = d->index; break;
      case T::InternalIntercostal: model.muscle[t] = Muscle::Internal; model.interspace[t] = d->index; break;
      case T::ParasternalIntercostal: model.muscle[t] = Muscle::Parasternal; model.interspace[t] = d->index; break;
      case T::DiaphragmCostal: model.muscle[t] = Muscle::DiaphragmCostal; break;
      case T::DiaphragmCrural: model.muscle[t] = Muscle::DiaphragmCrural; break;
      case T::CentralTendon: model.muscle[t] = Muscle::Tendon; break;
      default: break;
    }
  }
}

}  // namespace pneuma::fibres

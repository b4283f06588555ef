#include "anatomy/label_colours.h"

#include "anatomy/label_schema.h"

namespace pneuma::schema {

using Colour = std::array<std::uint8_t, 3>;

std::array<std::uint8_t, 3> tissue_colour(int id) {
  const auto d = schema::describe(static_cast<std::uint8_t>(id));
  if (!d) return {255, 0, 255};
  using T = schema::Tissue;
  switch (d->tissue) {
    case T::Rib: return d->index % 2 ? Colour{250, 240, 200} : Colour{235, 205, 150};
    case T::Vertebra: return d->index % 2 ? Colour{210, 180, 140} : Colour{190, 150, 110};
    case T::CostalCartilage: return {120, 250, 250};
    case T::Sternum: return {250, 250, 80};
    case T::Lung: return d->side > 0 ? Colour{90, 140, 230} : Colour{120, 180, 250};
    case T::Pleura: return {250, 140, 250};
    case T::Heart: return {220, 40, 40};
    case T::Abdomen: return {170, 100, 60};
    case T::DiaphragmCostal: return {40, 200, 60};
    case T::DiaphragmCrural: return {20, 140, 40};
    case T::CentralTendon: return {240, 240, 240};
    case T::ExternalIntercostal: return d->index % 2 ? Colour{240, 120, 30} : Colour{200, 90, 20};
    case T::InternalIntercostal: return d->index % 2 ? Colour{150, 60, 200} : Colour{110, 40, 160};
    case T::ParasternalIntercostal: return {250, 60, 140};
    case T::SoftTissue: return {120, 110, 100};
    case T::Mediastinum: return {235, 200, 120};
    case T::Endothoracic: return {165, 200, 175};
    default: return {0, 0, 0};
  }
}

}  // namespace pneuma::schema

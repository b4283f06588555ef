#pragma once
// What the lung volume is measured over: the lungs with their pleural layer. The labels stage
// makes the lungs' outer voxel shell the pleural layer, so the anatomical lung of a CT is
// both; in a simulation the layer is incompressible, so including it changes nothing there.
#include <cstdint>

#include "anatomy/label_schema.h"

namespace pneuma::measure {

inline bool counts_as_lung(std::uint8_t id) {
  return schema::is_lung(id) || id == schema::kPleuraLeft || id == schema::kPleuraRight;
}

}  // namespace pneuma::measure

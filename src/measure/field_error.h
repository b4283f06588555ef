#pragma once
// How far an estimated displacement field is from a true one, in a region of the reference
// labels: the registration check against the phantom's ground truth.
#include <cstdint>
#include <functional>

#include <nlohmann/json.hpp>

#include "core/volume.h"

namespace pneuma::measure {

struct FieldError {
  std::size_t voxels = 0;
  double mean_mm = 0, p95_mm = 0, max_mm = 0;  // of |u_estimate - u_true|
  double mean_true_mm = 0;                     // of |u_true|: how much motion there was to find
};

// Over the estimate's voxels whose nearest `tissue` voxel is in the region; the truth is
// sampled trilinearly at them (any grid).
FieldError field_error(const DisplacementField& estimate, const DisplacementField& truth, const LabelVolume& tissue,
                       const std::function<bool(std::uint8_t)>& in_region);

bool in_lungs(std::uint8_t id);       // lungs with their pleural layer
bool in_chest_wall(std::uint8_t id);  // ribs, cartilages, sternum, intercostal muscles

nlohmann::json field_error_json(const FieldError& e);

}  // namespace pneuma::measure

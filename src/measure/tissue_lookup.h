#pragma once
// The tissue label at a point: the nearest voxel of the labels (which may be on another grid
// than the field being measured); nullopt outside them.
#include <cmath>
#include <cstdint>
#include <optional>

#include "core/volume.h"

namespace pneuma::measure {

inline std::optional<std::uint8_t> tissue_at(const LabelVolume& tissue, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = tissue.grid.continuous_index(p);
  const int i = static_cast<int>(std::lround(c.x())), j = static_cast<int>(std::lround(c.y())), k = static_cast<int>(std::lround(c.z()));
  if (!tissue.grid.contains(i, j, k)) return std::nullopt;
  return tissue.at(i, j, k);
}

}  // namespace pneuma::measure

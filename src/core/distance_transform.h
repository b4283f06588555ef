#pragma once
// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher 2012, separable squared
// distance with anisotropic spacing): for every voxel, the distance in mm to the nearest voxel
// where `inside` is true (0 on those voxels).
#include <vector>

#include "core/volume.h"

namespace pneuma {

Volume<float> distance_to(const Grid& grid, const std::vector<char>& inside);

}  // namespace pneuma

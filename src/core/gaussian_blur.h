#pragma once
// Separable Gaussian smoothing of a volume (sigma in mm; borders clamped).
#include "core/volume.h"

namespace pneuma {

void gaussian_blur(Volume<float>& v, double sigma_mm);

}  // namespace pneuma

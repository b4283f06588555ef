#pragma once
// Offscreen 3D pictures through VTK (the VTK adapter: VTK types stop here).
#include <array>
#include <filesystem>
#include <vector>

#include "core/volume.h"
#include "render/label_slices.h"

namespace pneuma::render {

struct SurfaceGroup {
  std::vector<int> labels;  // rendered as one surface per label
  double opacity = 1.0;
};

struct Camera {
  std::array<double, 3> direction{0, -1, 0};  // from the focal point towards the eye (LPS)
  std::array<double, 3> up{0, 0, 1};
};

// Iso-surfaces of the selected labels (discrete marching cubes, smoothed), one PNG per camera.
// Throws Error when no display can be had.
void render_label_surfaces(const LabelVolume& labels, const std::vector<SurfaceGroup>& groups, const Palette& palette,
                           const std::vector<std::pair<Camera, std::filesystem::path>>& views, int width = 800,
                           int height = 800);

}  // namespace pneuma::render

#pragma once
// Shared by the VTK renderers: point the camera at a scene from each view and write PNGs.
#include <filesystem>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "render/surface_render.h"

class vtkRenderer;
class vtkRenderWindow;
class vtkLookupTable;

namespace pneuma::render {

// One colour per label 0..255 from the palette.
void fill_label_table(vtkLookupTable* lut, const Palette& palette);

void snapshot_views(vtkRenderer* renderer, vtkRenderWindow* window, const Eigen::Vector3d& centre,
                    const std::vector<std::pair<Camera, std::filesystem::path>>& views, double zoom = 1.15);

}  // namespace pneuma::render

#pragma once
// D along L1-L3 read off a CT image, as the thesis read it off the 4D-CT (§3.3, Fig. 3-27):
// where a craniocaudal line leaves the aerated lung above the diaphragm for the soft tissue
// below it. A registration's field smooths the steep dorsal dome's descent into the still
// chest wall beside it (docs/measure.md); the outline in each phase image does not.
#include <optional>

#include "core/volume.h"

namespace pneuma::measure {

struct LungFloorSettings {
  double edge_hu = -400;      // halfway between aerated lung (about -800 HU) and soft tissue (about 0)
  double search_mm = 40;      // how far above and below the expected height the floor is looked for
  double blur_mm = 4;         // how far the image's blur and partial volume spread the edge, each side
  double run_mm = 6;          // lung above and tissue below the blur for at least this far
  // Lines averaged over a square of footprint_voxels voxels a side around (x, y), per axis: a
  // flat floor sampled by few sub-samples per voxel (the phantom's two) is quantised in steps of
  // half a voxel in each column; three voxels average that out (docs/measure.md).
  double footprint_voxels = 3;
  int footprint_lines = 6;
};

// The height z (mm, LPS: up is +z) where the vertical line through (x, y) passes downward from
// lung to tissue, nearest z_near (within search_mm), from the lung's share of the voxel layers
// across the edge (so to a small part of a voxel wherever the edge falls between layers);
// averaged over footprint_lines^2 lines on a square around (x, y) (for a planar floor, the
// height at (x, y) itself). nullopt when any of them finds no such floor there.
std::optional<double> lung_floor_on_vertical_line(const Volume<float>& ct, double x, double y, double z_near,
                                                  const LungFloorSettings& settings = {});

}  // namespace pneuma::measure

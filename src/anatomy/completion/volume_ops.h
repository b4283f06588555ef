#pragma once
// Small operations on label volumes used by the completion rules.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/distance_transform.h"
#include "core/volume.h"

namespace pneuma::completion {

inline constexpr int kFaces[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

std::vector<char> mask_where(const LabelVolume& l, const std::function<bool(std::uint8_t)>& pred);
// Distance (mm) to the nearest voxel where pred holds.
Volume<float> distance_to_labels(const LabelVolume& l, const std::function<bool(std::uint8_t)>& pred);

// Index triple of a flat index.
inline std::array<int, 3> voxel_of(const Grid& g, std::size_t v) {
  const std::size_t nx = static_cast<std::size_t>(g.size[0]), ny = static_cast<std::size_t>(g.size[1]);
  return {static_cast<int>(v % nx), static_cast<int>((v / nx) % ny), static_cast<int>(v / (nx * ny))};
}

// 6-connected components of a mask; returns a component id per voxel (-1 outside) and sizes.
std::vector<int> components(const Grid& g, const std::vector<char>& mask, std::vector<std::size_t>& sizes);

// Fills holes in each axial slice (whatever the border of the slice cannot reach).
void fill_holes_axial(const Grid& g, std::vector<char>& mask);

}  // namespace pneuma::completion

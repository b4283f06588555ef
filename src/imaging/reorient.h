#pragma once
// Bringing any image into Pneuma's frame: LPS with identity direction cosines. A direction
// matrix that is a signed permutation (RAS, LAS, ... any axis order) is undone exactly by
// permuting and flipping voxels; an oblique one is resampled (nearest neighbour for labels,
// trilinear for intensities) onto an axis-aligned LPS grid covering the image.
#include <array>
#include <vector>

#include "core/volume.h"

namespace pneuma::imaging {

struct OrientedGrid {
  std::array<int, 3> size{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0};
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major; column a = world direction of index axis a
};

// Three-letter orientation code of a direction matrix ("LPS", "RAS", ..., or "oblique").
std::string orientation_code(const OrientedGrid& g);

template <typename T>
Volume<T> to_lps(const OrientedGrid& g, const std::vector<T>& data, bool interpolate);

// Nearest-neighbour resampling of labels to an isotropic spacing over the same extent
// (no label bleeding: every output voxel takes the label at its centre).
template <typename T>
Volume<T> resample_nearest(const Volume<T>& in, const Eigen::Vector3d& spacing);
template <typename T>
Volume<T> resample_nearest(const Volume<T>& in, double spacing) {
  return resample_nearest(in, Eigen::Vector3d::Constant(spacing));
}

// Trilinear resampling of an intensity image onto another grid (outside: `outside`).
Volume<float> resample_linear(const Volume<float>& in, const Grid& target, float outside);

}  // namespace pneuma::imaging

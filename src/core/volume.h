#pragma once
// A 3D image on a regular grid in physical LPS coordinates (mm), x fastest. Direction
// cosines are the identity: Pneuma works in LPS after import (the labels stage reorients).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace pneuma {

struct Grid {
  std::array<int, 3> size{0, 0, 0};
  Eigen::Vector3d spacing{1, 1, 1};  // mm
  Eigen::Vector3d origin{0, 0, 0};   // centre of voxel (0,0,0), mm, LPS

  std::size_t voxel_count() const {
    return static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]) * static_cast<std::size_t>(size[2]);
  }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(size[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(size[0]) +
           static_cast<std::size_t>(i);
  }
  Eigen::Vector3d point(int i, int j, int k) const {
    return origin + Eigen::Vector3d(i * spacing.x(), j * spacing.y(), k * spacing.z());
  }
  // Continuous index of a physical point.
  Eigen::Vector3d continuous_index(const Eigen::Vector3d& p) const { return (p - origin).cwiseQuotient(spacing); }
  bool contains(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < size[0] && j < size[1] && k < size[2];
  }
  double voxel_volume() const { return spacing.x() * spacing.y() * spacing.z(); }
  bool operator==(const Grid& o) const { return size == o.size && spacing == o.spacing && origin == o.origin; }
};

template <typename T>
struct Volume {
  Grid grid;
  std::vector<T> data;

  Volume() = default;
  explicit Volume(const Grid& g, T fill = T{}) : grid(g), data(g.voxel_count(), fill) {}
  T& at(int i, int j, int k) { return data[grid.index(i, j, k)]; }
  const T& at(int i, int j, int k) const { return data[grid.index(i, j, k)]; }
};

using LabelVolume = Volume<std::uint8_t>;
using Vec3f = Eigen::Vector3f;
using DisplacementField = Volume<Vec3f>;

// Trilinear interpolation of a field at a physical point (clamped to the grid).
Eigen::Vector3d sample_trilinear(const DisplacementField& field, const Eigen::Vector3d& p);

}  // namespace pneuma

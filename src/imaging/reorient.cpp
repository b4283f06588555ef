#include "imaging/reorient.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <Eigen/Dense>

#include "core/error.h"

namespace pneuma::imaging {

namespace {

Eigen::Matrix3d direction_matrix(const OrientedGrid& g) {
  Eigen::Matrix3d D;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) D(r, c) = g.direction[static_cast<std::size_t>(3 * r + c)];
  return D;
}

// For each index axis a: the world axis it runs along and its sign, if D is a signed permutation.
bool signed_permutation(const Eigen::Matrix3d& D, std::array<int, 3>& world_axis, std::array<int, 3>& sign) {
  for (int a = 0; a < 3; ++a) {
    int best = 0;
    for (int w = 1; w < 3; ++w)
      if (std::abs(D(w, a)) > std::abs(D(best, a))) best = w;
    if (std::abs(std::abs(D(best, a)) - 1) > 1e-4) return false;
    world_axis[static_cast<std::size_t>(a)] = best;
    sign[static_cast<std::size_t>(a)] = D(best, a) > 0 ? 1 : -1;
  }
  return world_axis[0] != world_axis[1] && world_axis[1] != world_axis[2] && world_axis[0] != world_axis[2];
}

template <typename T>
T sample(const OrientedGrid& g, const std::vector<T>& data, const Eigen::Vector3d& c, bool interpolate) {
  auto at = [&](int i, int j, int k) {
    return data[(static_cast<std::size_t>(k) * static_cast<std::size_t>(g.size[1]) + static_cast<std::size_t>(j)) *
                    static_cast<std::size_t>(g.size[0]) +
                static_cast<std::size_t>(i)];
  };
  if (!interpolate) {
    const int i = static_cast<int>(std::lround(c.x())), j = static_cast<int>(std::lround(c.y())), k = static_cast<int>(std::lround(c.z()));
    if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2]) return T{};
    return at(i, j, k);
  }
  double acc = 0;
  const int i0 = static_cast<int>(std::floor(c.x())), j0 = static_cast<int>(std::floor(c.y())), k0 = static_cast<int>(std::floor(c.z()));
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const int i = std::clamp(i0 + dx, 0, g.size[0] - 1), j = std::clamp(j0 + dy, 0, g.size[1] - 1),
                  k = std::clamp(k0 + dz, 0, g.size[2] - 1);
        const double w = (dx ? c.x() - i0 : 1 - (c.x() - i0)) * (dy ? c.y() - j0 : 1 - (c.y() - j0)) * (dz ? c.z() - k0 : 1 - (c.z() - k0));
        acc += w * static_cast<double>(at(i, j, k));
      }
  return static_cast<T>(acc);
}

}  // namespace

std::string orientation_code(const OrientedGrid& g) {
  std::array<int, 3> axis{}, sign{};
  if (!signed_permutation(direction_matrix(g), axis, sign)) return "oblique";
  // The letter names where each index axis points to (ITK/DICOM convention: +x L, +y P, +z S).
  const char* pos = "LPS";
  const char* neg = "RAI";
  std::string code;
  for (int a = 0; a < 3; ++a) code += sign[static_cast<std::size_t>(a)] > 0 ? pos[axis[static_cast<std::size_t>(a)]] : neg[axis[static_cast<std::size_t>(a)]];
  return code;
}

template <typename T>
Volume<T> to_lps(const OrientedGrid& g, const std::vector<T>& data, bool interpolate) {
  const Eigen::Matrix3d D = direction_matrix(g);
  const Eigen::Vector3d origin(g.origin[0], g.origin[1], g.origin[2]);
  const Eigen::Vector3d spacing(g.spacing[0], g.spacing[1], g.spacing[2]);
  std::array<int, 3> axis{}, sign{};
  Grid out;
  if (signed_permutation(D, axis, sign)) {
    // Exact: new axis w is old axis a with axis[a] == w.
    std::array<int, 3> old_of{};
    for (int a = 0; a < 3; ++a) old_of[static_cast<std::size_t>(axis[static_cast<std::size_t>(a)])] = a;
    Eigen::Vector3d first_corner = origin;  // world position of the new voxel (0,0,0)
    for (int a = 0; a < 3; ++a)
      if (sign[static_cast<std::size_t>(a)] < 0) first_corner += D.col(a) * spacing[a] * (g.size[static_cast<std::size_t>(a)] - 1);
    for (int w = 0; w < 3; ++w) {
      const int a = old_of[static_cast<std::size_t>(w)];
      out.size[static_cast<std::size_t>(w)] = g.size[static_cast<std::size_t>(a)];
      out.spacing[w] = spacing[a];
    }
    out.origin = first_corner;
    Volume<T> v(out);
    for (int k = 0; k < g.size[2]; ++k)
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i) {
          const int idx[3] = {i, j, k};
          int n[3];
          for (int a = 0; a < 3; ++a) {
            const int w = axis[static_cast<std::size_t>(a)];
            n[w] = sign[static_cast<std::size_t>(a)] > 0 ? idx[a] : g.size[static_cast<std::size_t>(a)] - 1 - idx[a];
          }
          v.at(n[0], n[1], n[2]) = data[(static_cast<std::size_t>(k) * static_cast<std::size_t>(g.size[1]) + static_cast<std::size_t>(j)) *
                                            static_cast<std::size_t>(g.size[0]) +
                                        static_cast<std::size_t>(i)];
        }
    return v;
  }
  // Oblique: resample onto the world bounding box at the finest input spacing.
  const double h = spacing.minCoeff();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = Eigen::Vector3d::Constant(-1e30);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d idx((c & 1) ? g.size[0] - 1 : 0, (c & 2) ? g.size[1] - 1 : 0, (c & 4) ? g.size[2] - 1 : 0);
    const Eigen::Vector3d p = origin + D * idx.cwiseProduct(spacing);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  out.origin = lo;
  out.spacing = Eigen::Vector3d::Constant(h);
  for (int a = 0; a < 3; ++a) out.size[static_cast<std::size_t>(a)] = static_cast<int>(std::floor((hi[a] - lo[a]) / h)) + 1;
  const Eigen::Matrix3d inv = D.inverse();
  Volume<T> v(out);
  for (int k = 0; k < out.size[2]; ++k)
    for (int j = 0; j < out.size[1]; ++j)
      for (int i = 0; i < out.size[0]; ++i) {
        const Eigen::Vector3d c = (inv * (out.point(i, j, k) - origin)).cwiseQuotient(spacing);
        v.at(i, j, k) = sample(g, data, c, interpolate);
      }
  return v;
}

template <typename T>
Volume<T> resample_nearest(const Volume<T>& in, const Eigen::Vector3d& spacing) {
  Grid out;
  out.origin = in.grid.origin;
  out.spacing = spacing;
  for (int a = 0; a < 3; ++a)
    out.size[static_cast<std::size_t>(a)] =
        static_cast<int>(std::floor((in.grid.size[static_cast<std::size_t>(a)] - 1) * in.grid.spacing[a] / spacing[a] + 1e-9)) + 1;
  Volume<T> v(out);
  for (int k = 0; k < out.size[2]; ++k)
    for (int j = 0; j < out.size[1]; ++j)
      for (int i = 0; i < out.size[0]; ++i) {
        const Eigen::Vector3d c = in.grid.continuous_index(out.point(i, j, k));
        const int a = std::clamp(static_cast<int>(std::lround(c.x())), 0, in.grid.size[0] - 1);
        const int b = std::clamp(static_cast<int>(std::lround(c.y())), 0, in.grid.size[1] - 1);
        const int e = std::clamp(static_cast<int>(std::lround(c.z())), 0, in.grid.size[2] - 1);
        v.at(i, j, k) = in.at(a, b, e);
      }
  return v;
}

Volume<float> resample_linear(const Volume<float>& in, const Grid& target, float outside) {
  OrientedGrid g;
  for (std::size_t a = 0; a < 3; ++a) {
    g.size[a] = in.grid.size[a];
    g.spacing[a] = in.grid.spacing[static_cast<Eigen::Index>(a)];
    g.origin[a] = in.grid.origin[static_cast<Eigen::Index>(a)];
  }
  Volume<float> v(target, outside);
  for (int k = 0; k < target.size[2]; ++k)
    for (int j = 0; j < target.size[1]; ++j)
      for (int i = 0; i < target.size[0]; ++i) {
        const Eigen::Vector3d c = in.grid.continuous_index(target.point(i, j, k));
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside &= c[a] >= -0.5 && c[a] <= in.grid.size[static_cast<std::size_t>(a)] - 0.5;
        if (inside) v.at(i, j, k) = sample(g, in.data, c, true);
      }
  return v;
}

template Volume<std::int32_t> to_lps(const OrientedGrid&, const std::vector<std::int32_t>&, bool);
template Volume<float> to_lps(const OrientedGrid&, const std::vector<float>&, bool);
template Volume<std::int32_t> resample_nearest(const Volume<std::int32_t>&, const Eigen::Vector3d&);
template Volume<std::uint8_t> resample_nearest(const Volume<std::uint8_t>&, const Eigen::Vector3d&);

}  // namespace pneuma::imaging

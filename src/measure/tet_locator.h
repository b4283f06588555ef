#pragma once
// Finds the tetrahedron that holds a point, and the point's barycentric coordinates in it, so
// nodal fields (a simulation's displacement) can be read anywhere inside the mesh. A uniform
// grid of buckets over the tetrahedra's bounding boxes keeps each query to a few tests.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace pneuma::measure {

struct TetHit {
  int tet = -1;
  std::array<double, 4> weight{};  // barycentric; sum 1
};

class TetLocator {
 public:
  // `tets` index `points`; only tetrahedra with keep[t] (or all, when keep is empty) are searched.
  TetLocator(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 4>>& tets,
             const std::vector<char>& keep = {});
  // The tetrahedron that holds p (to a tolerance of tolerance_mm outside its faces, for points
  // on the boundary); nullopt when no kept tetrahedron is that close.
  std::optional<TetHit> locate(const Eigen::Vector3d& p, double tolerance_mm = 1e-3) const;

 private:
  std::array<double, 4> barycentric(int tet, const Eigen::Vector3d& p) const;
  std::array<int, 3> cell_of(const Eigen::Vector3d& p) const;

  const std::vector<Eigen::Vector3d>& points_;
  const std::vector<std::array<int, 4>>& tets_;
  Eigen::Vector3d lo_, cell_;
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::vector<int>> bucket_;
};

}  // namespace pneuma::measure

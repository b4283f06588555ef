#pragma once
// What every fibre rule asks of the mesh: which tissues meet at each node, element centroids,
// and the body axis.
#include <array>
#include <functional>
#include <vector>

#include "anatomy/fibres/body_axis.h"
#include "meshing/tet_mesh.h"

namespace pneuma::fibres {

struct MeshContext {
  explicit MeshContext(const meshing::TetMesh& mesh);
  const meshing::TetMesh& mesh;
  std::vector<std::vector<int>> node_labels;  // the labels of the elements around each node
  std::vector<Eigen::Vector3d> centroid;      // per element
  std::vector<std::array<int, 4>> neighbours;  // the element across each face, -1 on the boundary
  BodyAxis axis;
  bool touches(int node, const std::function<bool(int)>& label) const;
  std::vector<int> nodes_of(const std::function<bool(int)>& label) const;  // increasing
};

}  // namespace pneuma::fibres

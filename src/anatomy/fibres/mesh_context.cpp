#include "anatomy/fibres/mesh_context.h"

#include <algorithm>

#include "meshing/mesh_topology.h"

namespace pneuma::fibres {

MeshContext::MeshContext(const meshing::TetMesh& m) : mesh(m), node_labels(m.points.size()), centroid(m.tets.size()), neighbours(meshing::face_neighbours(m)), axis(body_axis(m)) {
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : m.tets[t]) {
      auto& l = node_labels[static_cast<std::size_t>(v)];
      if (std::find(l.begin(), l.end(), m.tet_label[t]) == l.end()) l.push_back(m.tet_label[t]);
      c += m.points[static_cast<std::size_t>(v)];
    }
    centroid[t] = c / 4;
  }
}

bool MeshContext::touches(int node, const std::function<bool(int)>& label) const {
  for (int l : node_labels[static_cast<std::size_t>(node)])
    if (label(l)) return true;
  return false;
}

std::vector<int> MeshContext::nodes_of(const std::function<bool(int)>& label) const {
  std::vector<int> out;
  for (std::size_t v = 0; v < node_labels.size(); ++v)
    if (touches(static_cast<int>(v), label)) out.push_back(static_cast<int>(v));
  return out;
}

}  // namespace pneuma::fibres

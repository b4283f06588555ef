#pragma once
// Adjacency of a tetrahedral mesh, built once and shared by the quality metrics, the sliver
// removal and the label assignment. Faces are numbered by the vertex they omit.
#include <array>
#include <vector>

#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

// Face f of a positively oriented tetrahedron, ordered so its normal points out of it.
std::array<int, 3> outward_face(const std::array<int, 4>& tet, int f);

// The tetrahedron across each face (-1 on the mesh boundary).
std::vector<std::array<int, 4>> face_neighbours(const TetMesh& mesh);

// Tetrahedra around each vertex, in increasing index order (compressed rows).
struct VertexStars {
  std::vector<int> offset;  // size nodes + 1
  std::vector<int> tets;
  int size(int v) const { return offset[static_cast<std::size_t>(v) + 1] - offset[static_cast<std::size_t>(v)]; }
  const int* begin(int v) const { return tets.data() + offset[static_cast<std::size_t>(v)]; }
  const int* end(int v) const { return tets.data() + offset[static_cast<std::size_t>(v) + 1]; }
};
VertexStars vertex_stars(const TetMesh& mesh);

// Replaces mesh.triangles with every face whose two sides differ in label (0 outside), in tet
// order. The owner (first label) is the smaller nonzero label; the normal points out of it.
void rebuild_interface_triangles(TetMesh& mesh, const std::vector<std::array<int, 4>>& neighbours);

// Face-connected components of equal label: a component id per tetrahedron, numbered from 0 in
// order of first tetrahedron.
std::vector<int> label_components(const TetMesh& mesh, const std::vector<std::array<int, 4>>& neighbours, int* count = nullptr);

double tet_volume(const TetMesh& mesh, int t);

// Smallest dihedral angle (deg) of (a, b, c, d); -1 when 6 x its signed volume is at most
// rel_flat x L^3, L the longest edge from a (0: refuse only flat or inverted elements).
double element_quality(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                       double rel_flat);

// The smallest element_quality over v's star with v moved to x (-1 if any element is refused).
double star_quality(const TetMesh& mesh, const VertexStars& stars, int v, const Eigen::Vector3d& x, double rel_flat);

}  // namespace pneuma::meshing

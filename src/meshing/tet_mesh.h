#pragma once
// A conforming multi-material tetrahedral mesh: points in mm (LPS), tetrahedra with the
// label of the tissue they fill, and every boundary or interface triangle with the labels on
// its two sides (0 outside).
#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "core/volume.h"

namespace pneuma::meshing {

struct TetMesh {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 4>> tets;      // positively oriented
  std::vector<int> tet_label;
  std::vector<std::array<int, 3>> triangles;  // boundary and interface facets
  std::vector<std::array<int, 2>> triangle_labels;  // (side the normal points away from, other side)
};

struct MeshCriteria {
  double facet_angle = 25;            // degrees, lower bound
  double facet_size = 4;              // mm, upper bound on surface Delaunay balls
  double facet_distance = 1;          // mm, surface approximation error
  double cell_radius_edge_ratio = 3;  // upper bound
  double cell_size = 8;               // mm, default for every label
  std::map<int, double> cell_size_per_label;  // finer for thin layers and ribs
  double size_scale = 1;              // multiplies every size
  // Labels whose elements are small at their boundary and grow inwards: size at depth d (mm)
  // = min(label size, at_boundary + growth * d). The lungs use it so their outer layer of
  // elements (the pleural layer, tissue_domains.h) is thin while the inside stays coarse.
  struct Graded {
    double at_boundary = 3;  // mm (times size_scale)
    double growth = 0.5;     // mm of size per mm of depth
  };
  std::map<int, Graded> graded_per_label;
  // Sliver optimisation and reproducibility (CGAL 5.5, measured here): refinement with a fixed
  // seed gives byte-identical meshes run to run; exudation does not — its queue breaks ties by
  // cell address, so the result follows the heap layout (identical only with address
  // randomisation off and identical command lines); perturbation varied even then. Both stay
  // off by default; the mesh stage removes slivers deterministically instead (sliver_removal.h).
  bool perturb = false;
  bool exude = false;
  unsigned seed = 1;
};

// CGAL Mesh_3 on the labelled image (one subdomain per label; label 0 is outside).
TetMesh mesh_labelled_image(const LabelVolume& labels, const MeshCriteria& criteria);

// The same domain, criteria and make_mesh_3 call with nothing around it: the number of cells.
// The benchmark's baseline for the stage's own overhead.
std::size_t bare_make_mesh_3(const LabelVolume& labels, const MeshCriteria& criteria);

struct MeshQuality {
  std::size_t nodes = 0, cells = 0, triangles = 0;
  std::size_t inverted = 0;        // volume <= 1e-12 mm^3
  std::size_t unused_nodes = 0;
  std::size_t duplicate_nodes = 0;  // coincident within 1e-9 mm
  double min_dihedral_deg = 180, max_dihedral_deg = 0;
  std::array<std::size_t, 18> dihedral_histogram{};  // 10-degree bins of each tet's smallest angle
  double max_radius_edge = 0, mean_radius_edge = 0;
  std::map<int, std::size_t> cells_per_label;
  std::map<int, double> volume_per_label;   // mm^3
  std::map<int, int> components_per_label;  // face-connected
};
MeshQuality mesh_quality(const TetMesh& mesh);
double dihedral_min_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                        double* max_deg = nullptr);

}  // namespace pneuma::meshing

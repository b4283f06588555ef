#pragma once
// Which tissues CGAL meshes as one subdomain, and how the tetrahedra get their tissue back.
//
// Two kinds of Pneuma label are thinner than any affordable tetrahedron (the labels stage makes
// them one or two voxels thick), and meshed directly they break into many pieces:
// - the pleural layer (the lungs' outer voxel shell) is meshed with its lung, then becomes the
//   lung's outer layer of tetrahedra: every lung tetrahedron with an edge on the lung's boundary.
//   The layer then covers the whole lung and is connected by construction, one element thick
//   (the lung's boundary elements are made small for it: MeshCriteria::graded_per_label).
// - the layers of one interspace (external, internal, parasternal) are meshed as one sheet, then
//   each tetrahedron takes the layer of the voxels at its centroid.
// Then every rib, layer and pleural layer is made one piece: small islands the mesher leaves
// where a structure is thinner than the elements join the neighbour they share most faces with.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/volume.h"
#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

struct MeshingDomains {
  LabelVolume image;                       // the labels CGAL meshes
  std::map<int, std::vector<int>> sheets;  // domain id -> the interspace layers it holds
  std::map<int, int> pleura_of_lung;       // lung id -> its pleural layer id
  std::set<int> one_piece;                 // labels kept in one piece (ribs, layers, pleura)
  int domain_of(int label) const;          // the meshing domain a tissue label was meshed in
};

MeshingDomains thorax_meshing_domains(const LabelVolume& tissue);

// Ribs, intercostal layers and pleural layers: the anatomy has each in one piece.
bool kept_in_one_piece(int id);

struct AssignmentReport {
  std::map<int, std::size_t> islands_joined;  // layer id -> islands given to a neighbour layer
  std::vector<int> layers_lost;               // layer ids with voxels but no tetrahedron left
};

// Gives each tetrahedron of a merged domain its tissue label and rebuilds the interface triangles.
AssignmentReport assign_tissue_labels(TetMesh& mesh, const LabelVolume& tissue, const MeshingDomains& domains);

}  // namespace pneuma::meshing

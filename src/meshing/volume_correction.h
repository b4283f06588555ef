#pragma once
// Restores each tissue's volume to its voxel volume by moving its interfaces along their normals.
//
// CGAL's labelled-image oracle takes, at each point, the label with the largest trilinear weight
// of the eight voxels around it. Where a sheet two or three voxels thick meets two other tissues,
// the others win at its edges: measured on the thorax phantom, the intercostal sheets lose 5-13 %
// of their volume whatever the element size, and small convex bones lose a few per cent to chordal
// error. Each pass computes, for every corrected label L, the offset d_L = (V_voxels - V_mesh) /
// A_L over its boundary area; an interface between A and B moves by d_A - d_B along the normal
// from A to B, averaged at each vertex by area. A move is refused where it would push an element
// below `min_dihedral_floor_deg` (or make it worse, if it was already below); no vertex moves
// more than `max_offset_mm` from where the mesher put it.
#include <cstddef>
#include <functional>
#include <map>

#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

struct VolumeCorrectionOptions {
  double max_offset_mm = 0.75;
  int passes = 8;           // at most; it stops when every label is within `tolerance`
  double tolerance = 0.001;  // of its target volume (labels the offset bound holds back aside)
  double min_dihedral_floor_deg = 10;
};

struct VolumeCorrectionReport {
  std::map<int, double> ratio_before, ratio_after;  // mesh volume / target, per corrected label
  double max_move_mm = 0;
  std::size_t moved_vertices = 0, refused_moves = 0;
};

// Targets are per group; group_of maps a label to its group (identity when empty), and faces
// between labels of one group do not move.
VolumeCorrectionReport correct_volumes(TetMesh& mesh, const std::map<int, double>& target_volume_mm3,
                                       const VolumeCorrectionOptions& options, const std::function<int(int)>& group_of = {});

}  // namespace pneuma::meshing

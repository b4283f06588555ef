#pragma once
// Deterministic sliver removal: same-tissue flips (sliver_flips.h), then vertex relocation. CGAL's perturber and exuder were measured
// to vary run to run (tet_mesh.h) and to leave boundary slivers near 1 deg; this pass instead
// moves the vertices of each poorly shaped tetrahedron, one at a time, by gradient ascent on the
// smallest dihedral angle of its star, in a fixed order (worst tetrahedron first, ties by index),
// so the same mesh always gives the same result.
//
// A vertex inside one tissue may move up to `interior_move_fraction` of its shortest edge. A
// vertex on a boundary or an interface may move at most `surface_move_mm` (keep it below the
// surface approximation error, facet_distance, so the tissue shapes stay within the meshing
// tolerance); the move is free in direction, which is what un-flattens slivers lying in a surface.
#include <cstddef>

#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

struct SliverOptions {
  double target_deg = 12;  // tetrahedra whose smallest dihedral angle is below this are treated
  int max_passes = 8;
  double interior_move_fraction = 0.4;
  double surface_move_mm = 0.5;
};

struct SliverReport {
  double min_dihedral_before = 180, min_dihedral_after = 180;
  std::size_t below_target_before = 0, below_target_after = 0;
  std::size_t moved_vertices = 0;
  std::size_t flips = 0, peeled = 0;
  double max_surface_move_mm = 0;
  int passes = 0;
};

SliverReport remove_slivers(TetMesh& mesh, const SliverOptions& options);

}  // namespace pneuma::meshing

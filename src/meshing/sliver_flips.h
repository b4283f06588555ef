#pragma once
// Topological sliver removal inside one tissue: 2-3 and 3-2 flips between tetrahedra of the
// same label, and peeling of flat tetrahedra that lie on the outer boundary with two or more
// faces. Interfaces between tissues are never flipped, so they stay conforming and unchanged.
// One call is one pass over the tetrahedra below `target_deg`, worst first (ties by index).
#include <cstddef>
#include <vector>

#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

struct FlipCounts {
  std::size_t flips23 = 0, flips32 = 0, peeled = 0;
  std::size_t total() const { return flips23 + flips32 + peeled; }
};

// With `candidates`, only those tetrahedra are examined (the caller's list of bad ones); on
// return it holds the survivors, renumbered, followed by every tetrahedron the flips made.
FlipCounts flip_slivers(TetMesh& mesh, double target_deg, std::vector<int>* candidates = nullptr);

// Drops nodes no tetrahedron uses and renumbers the rest in order.
void drop_unused_nodes(TetMesh& mesh);

}  // namespace pneuma::meshing

#pragma once
// Where a craniocaudal line meets the upper surface of the diaphragm (DESIGN.md: D along L1-L3
// in plane Z). D is how far that crossing moves along the line (Eulerian): the thesis read it
// off the diaphragm's outline in the 4D-CT images at fixed lines (§3.3, Fig. 3-27), and an
// image registration sees a surface's motion across it, not along it (the aperture problem),
// so a material point's displacement would credit the registration with motion it cannot see.
// The same rule serves a simulation, a registered 4D-CT and a ground-truth field: each moves
// the diaphragm's tetrahedra around the line (motion_metrics.h, MeasureReference::LinePatch),
// and the moved surface is crossed with the same line.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace pneuma::measure {

// The highest point at which the vertical line through (x, y) crosses a kept tetrahedron
// (keep[t] != 0): the top of that region along the line. nullopt when the line misses it.
std::optional<Eigen::Vector3d> top_on_vertical_line(const std::vector<Eigen::Vector3d>& points,
                                                    const std::vector<std::array<int, 4>>& tets,
                                                    const std::vector<char>& keep, double x, double y);

}  // namespace pneuma::measure

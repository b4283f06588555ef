#pragma once
// Where a craniocaudal line meets the upper surface of the diaphragm in the reference state
// (DESIGN.md: D along L1-L3 in plane Z). Pneuma measures D as the craniocaudal displacement of
// that surface point (Lagrangian), so the same point serves a simulation, a registered 4D-CT
// and a phantom's ground-truth field.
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

#pragma once
// The convex hull of points in a plane (Andrew's monotone chain) and the test for a point in a
// convex polygon.
#include <vector>

#include <Eigen/Core>

namespace pneuma {

// The hull's corners counter-clockwise, without collinear points; fewer than 3 when the points
// are fewer than 3 or all on one line.
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> points);

// Whether p lies in the counter-clockwise convex polygon or on its border.
bool inside_convex_polygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

}  // namespace pneuma

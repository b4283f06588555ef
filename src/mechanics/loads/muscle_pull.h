#pragma once
// A muscle whose origin lies outside the model, pulling on the nodes of its insertion (the
// scalenes on the first ribs, from the cervical spine above the phantom). Its force F, shared
// equally by the n nodes, pulls each node toward the origin point O, following the node:
//   f_i = (F / n) e_i,  e_i = (O - x_i) / |O - x_i|.
// At a fixed F it is conservative, f_i = -d/dx_i [(F / n) |O - x_i|], so its tangent is
// symmetric: d f_i / d x_i = -(F / n) / |O - x_i| (I - e_i e_i^T) (a pull along a line resists
// the line's turning, as a pendulum's string does, and not its stretching).
#include <Eigen/Core>

namespace pneuma::mechanics {

struct PullOnNode {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();        // N
  Eigen::Matrix3d stiffness = Eigen::Matrix3d::Zero();    // -d force / d x, N/mm (positive semidefinite)
};

// the pull of `newton` (N) on a node at x toward `origin` (mm); throws pneuma::Error when the
// node has reached the origin (the direction is lost)
PullOnNode pull_toward(const Eigen::Vector3d& x, const Eigen::Vector3d& origin, double newton);

}  // namespace pneuma::mechanics

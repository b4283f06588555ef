#include "mechanics/loads/muscle_pull.h"

#include "core/error.h"

namespace pneuma::mechanics {

PullOnNode pull_toward(const Eigen::Vector3d& x, const Eigen::Vector3d& origin, double newton) {
  const Eigen::Vector3d d = origin - x;
  const double length = d.norm();
  if (!(length > 1e-9)) throw Error("muscle pull: a node of the insertion has reached the muscle's origin");
  const Eigen::Vector3d e = d / length;
  PullOnNode out;
  out.force = newton * e;
  out.stiffness = newton / length * (Eigen::Matrix3d::Identity() - e * e.transpose());
  return out;
}

}  // namespace pneuma::mechanics

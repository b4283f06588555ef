#include "measure/rib_rotation.h"

#include <cmath>

#include "core/error.h"
#include "core/rigid_fit.h"

namespace pneuma::measure {

RibRotation rib_rotation(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& displacement,
                         int side) {
  if (reference.size() != displacement.size() || reference.size() < 3)
    throw Error("rib rotation: needs at least three points, each with its displacement");
  std::vector<Eigen::Vector3d> moved(reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i) moved[i] = reference[i] + displacement[i];
  const RigidTransform fit = fit_rigid(reference, moved);
  const Eigen::Vector3d phi = fit.rotation_vector() * (180 / 3.14159265358979323846);
  RibRotation r;
  r.omega_deg = -phi.x();  // +x is left: a positive turn about +x lowers the ventral (-y) end
  r.theta_deg = (side > 0 ? -1 : 1) * phi.y();  // a positive turn about +y lifts the right (-x) side
  r.rotation_deg = phi.norm();
  double sq = 0;
  for (std::size_t i = 0; i < reference.size(); ++i) sq += (fit.apply(reference[i]) - moved[i]).squaredNorm();
  r.fit_rms_mm = std::sqrt(sq / static_cast<double>(reference.size()));
  return r;
}

}  // namespace pneuma::measure

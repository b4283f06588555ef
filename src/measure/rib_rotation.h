#pragma once
// Rib rotation angles as DESIGN.md defines them ("Measurement definitions"): the best-fit
// rigid motion of the rib's points between two states (least squares, core/rigid_fit.h); its
// rotation vector split along the body axes (LPS):
//   pump-handle   omega = component about the left-right axis, positive when the ventral end rises;
//   bucket-handle theta = component about the dorsal-ventral axis, positive when the lateral
//                         part rises (the sign mirrored for the left side).
// The same split as the phantom's ground truth (src/anatomy/phantom/breathing_motion.cpp).
#include <vector>

#include <Eigen/Core>

namespace pneuma::measure {

struct RibRotation {
  double omega_deg = 0;     // pump-handle
  double theta_deg = 0;     // bucket-handle
  double rotation_deg = 0;  // magnitude of the whole rotation
  double fit_rms_mm = 0;    // how rigid the measured motion is: RMS residual of the fit
};

// side: -1 right, +1 left. `displacement[i]` moves `reference[i]`; at least three
// non-collinear points.
RibRotation rib_rotation(const std::vector<Eigen::Vector3d>& reference, const std::vector<Eigen::Vector3d>& displacement,
                         int side);

}  // namespace pneuma::measure

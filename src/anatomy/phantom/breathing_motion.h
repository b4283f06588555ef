#pragma once
// The prescribed breathing motion of the phantom (the 4D-CT ground truth). Reference
// (end-expiration) point X moves to X + u(X, t):
//  - each rib turns rigidly about its neck axis (costovertebral -> costotransverse joint);
//  - the sternum follows the ribs' sternal ends (least-squares rigid fit), the cartilages
//    blend from their rib to the sternum along their length;
//  - the diaphragm's upper surface descends vertically by D(x, y) s(t), more dorsally, and
//    the abdomen follows, decaying with depth;
//  - the spine stays fixed;
//  - everything else (lungs, heart, soft tissue, air) follows a smooth blend of those
//    motions (inverse-distance weights of power 3 on the image grid), so the field is
//    continuous at every structure and invertible.
#include <vector>

#include <Eigen/Geometry>

#include "anatomy/phantom/thorax_model.h"
#include "core/volume.h"

namespace pneuma::phantom {

struct RigidMotion {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vec3 t = Vec3::Zero();  // x' = R x + t
  Vec3 displacement(const Vec3& x) const { return R * x + t - x; }
};

struct RibRotation {
  int side = 1, index = 1;
  double angle_deg = 0;  // about the neck axis, signed so that the ventral end rises
  Vec3 rotation_vector;  // angle (rad) x unit axis
  double theta_deg = 0;  // bucket-handle: about the dorsal-ventral axis, lateral part up (mirrored left)
  double omega_deg = 0;  // pump-handle: about the left-right axis, ventral end up
};

class BreathingMotion {
 public:
  BreathingMotion(const ThoraxModel& model, const Grid& image_grid);

  // Breathing amplitude s(t) = sin^2(pi t / T): 0 at end-expiration, 1 at end-inspiration.
  double amplitude(double t) const;
  // Sets the phase; the coarse blend is recomputed.
  void set_amplitude(double s);

  Vec3 displacement(const Vec3& X) const;         // exact: by structure, blended elsewhere
  Vec3 smooth_displacement(const Vec3& X) const;  // the coarse blend only
  // Reference point X whose image is x (fixed point of X = x - u(X)).
  Vec3 inverse(const Vec3& x) const;

  const std::vector<RibRotation>& rib_rotations() const { return rib_rot_; }
  const RigidMotion& sternum_motion() const { return sternum_; }
  double descent_at(double x, double y) const;  // D(x, y) s, mm (positive down)
  double amplitude_now() const { return s_; }

 private:
  Vec3 source_displacement(int source, const Vec3& X, double cartilage_w) const;
  double nearest_w(int cartilage, const Vec3& X) const;
  int source_of(const Vec3& X, std::uint8_t label) const;
  bool in_free_abdomen(const Vec3& X) const;
  Vec3 rib_displacement(int rib_index, const Vec3& X) const;
  Vec3 cartilage_displacement(int cartilage_index, double w, const Vec3& X) const;
  Vec3 abdomen_displacement(const Vec3& X) const;

  const ThoraxModel& m_;
  double s_ = 0;
  std::vector<double> max_angle_deg_;  // per rib (ribs() order)
  std::vector<RibRotation> rib_rot_;
  std::vector<RigidMotion> rib_motion_;
  RigidMotion sternum_;
  // Sources: ribs [0, nr), cartilages [nr, nr+nc), sternum, spine, abdomen, border.
  int n_ribs_ = 0, n_cart_ = 0, src_sternum_ = 0, src_spine_ = 0, src_abdomen_ = 0, src_border_ = 0, n_src_ = 0;
  std::vector<std::vector<std::pair<Vec3, double>>> cartilage_samples_;  // centreline points and arc fractions
  Grid blend_;
  std::vector<int> source_;    // kKept per blend node
  std::vector<float> weight_;  // normalised
  std::vector<float> aux_;     // cartilage arc fraction of the nearest centreline point
  DisplacementField blend_field_;
};

}  // namespace pneuma::phantom

#pragma once
// The analytic thorax phantom: every structure is a closed-form shape in LPS millimetres, so
// a label can be evaluated at any point (the reference image, and each 4D-CT phase through
// the inverse of the breathing motion).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "anatomy/phantom/phantom_params.h"
#include "anatomy/phantom/swept_tube.h"

namespace pneuma::phantom {

struct Vertebra {
  std::string name;  // "T1" .. "L3"
  std::uint8_t label = 0;
  double z_center = 0, height = 0, half_width = 0, half_depth = 0, y_center = 0;
};

struct Rib {
  int side = 1;   // +1 left, -1 right
  int index = 1;  // 1..12
  Vec3 head;      // costovertebral joint centre
  Vec3 tubercle;  // costotransverse joint centre
  Vec3 neck_axis; // unit, head -> tubercle
  Vec3 ventral_end;   // costochondral junction (end of the bone)
  Vec3 lateral_extreme;  // point of the centreline farthest from the midline
  double arc_length = 0;
  int tube = -1;
  // chest-wall ellipse of this rib (transverse projection)
  double A = 0, B = 0, y_c = 0;
};

struct Cartilage {
  int side = 1, index = 1;
  Vec3 start, end;  // costochondral junction -> sternum (or the cartilage above)
  int joins = 0;    // 0: sternum; k: cartilage k (8-10); -1: free tip (11-12)
  double join_w = 0;  // where on cartilage `joins` it ends
  double length = 0;
  int tube = -1;
};

class ThoraxModel {
 public:
  explicit ThoraxModel(const PhantomParams& p);

  // TotalSegmentator id at a point (0 = none of the labelled structures).
  std::uint8_t label_at(const Vec3& x) const;
  // Inside the body outline (skin).
  bool in_body(const Vec3& x) const;
  // Depth below the skin (mm, approximate), for the fat layer.
  double body_depth(const Vec3& x) const;
  // CT number at a point.
  double hu_at(const Vec3& x) const;
  // The lung vessels' share at reference point x, 0..1 (PhantomParams::lung_vessel_hu).
  double lung_vessel(const Vec3& x) const;
  // Inside the abdominal compartment (below the upper diaphragm surface, inside the wall).
  bool in_abdomen(const Vec3& x) const;

  // 0 at the diaphragm's attachments (chest wall, spine), rising smoothly to 1 within 15 mm.
  double attachment_taper(double x, double y) const;
  // Upper surface of the diaphragm (the lung bases) z at (x, y).
  double diaphragm_z(double x, double y) const;
  Vec3 right_dome_apex() const { return right_apex_; }
  Vec3 left_dome_apex() const { return left_apex_; }
  Vec3 mid_sternum() const { return mid_sternum_; }  // point a of the thesis

  // Bounding box of the body (mm).
  Eigen::Vector3d box_min() const { return box_min_; }
  Eigen::Vector3d box_max() const { return box_max_; }

  const std::vector<Vertebra>& vertebrae() const { return vertebrae_; }
  const std::vector<Rib>& ribs() const { return ribs_; }
  const std::vector<Cartilage>& cartilages() const { return cartilages_; }
  const TubeSet& tubes() const { return tubes_; }
  // The rib or cartilage at a point, as rasterised (see raster_inflation_).
  TubeHit tube_at(const Vec3& x) const;
  const Rib& rib(int side, int index) const;
  // Which rib or cartilage owns a tube id: (kind 0 rib / 1 cartilage, index into the vector).
  std::pair<int, int> tube_owner(int tube) const { return tube_owner_[static_cast<std::size_t>(tube)]; }
  // Sternal attachment point of cartilage k (1..7) on the given side.
  Vec3 sternal_attachment(int side, int k) const;
  double sternum_top_z() const { return sternum_top_; }
  double sternum_bottom_z() const { return sternum_bottom_; }
  double manubrium_bottom_z() const { return manubrium_bottom_; }
  double xiphoid_top_z() const { return xiphoid_top_; }

  // Vertebral canal and body centre line at height z.
  double spine_y(double z) const;
  const PhantomParams& params() const { return p_; }

 private:
  void build_spine();
  void build_sternum_frame();
  void build_ribs();
  void build_sternum_and_cartilages();
  void build_soft_tissue();
  struct Ellipse { double A, B, y_c; };
  Ellipse chest_at(double z) const;   // rib-centreline ellipse interpolated at height z
  std::optional<std::uint8_t> vertebra_label(const Vec3& x, double grow) const;
  bool in_sternum(const Vec3& x, double grow) const;
  bool in_heart(const Vec3& x, double grow) const;
  std::uint8_t lung_label(const Vec3& x, const TubeHit& hit) const;
  std::uint8_t abdominal_label(const Vec3& x) const;
  double sternum_half_width(double z) const;
  double sternum_half_thickness(double z) const;
  double sternum_back_y(double z) const;

  PhantomParams p_;
  double sx_, sy_, sz_;  // scale factors
  std::vector<Vertebra> vertebrae_;
  std::vector<Rib> ribs_;
  std::vector<Cartilage> cartilages_;
  TubeSet tubes_;
  std::vector<std::pair<int, int>> tube_owner_;
  std::vector<std::pair<double, Ellipse>> chest_levels_;  // (z, ellipse), decreasing z
  std::array<std::array<Vec3, 8>, 2> sternal_points_{};  // [side][k]
  double sternum_top_ = 0, sternum_bottom_ = 0, xiphoid_top_ = 0, manubrium_bottom_ = 0;
  std::vector<std::pair<double, double>> sternum_back_;  // (z, y) of the centre line
  std::array<double, 8> notch_z_{};  // sternal notch heights, [1..7]
  double drop7_ = 0;
  double raster_inflation_ = 0;      // mm added to tube cross-sections when rasterising
  double z_dome_base_ = 0, z_margin_front_ = 0, z_margin_back_ = 0, y_front_ = 0, y_back_ = 0;
  Vec3 right_apex_, left_apex_, mid_sternum_;
  Vec3 heart_center_;
  Eigen::Matrix3d heart_axes_;  // columns: unit axes
  Eigen::Vector3d heart_radii_;
  double fissure_z_back_ = 0, fissure_z_front_ = 0, horizontal_fissure_z_ = 0;
  double lung_apex_z_ = 0;
  Eigen::Vector3d box_min_, box_max_;
};

}  // namespace pneuma::phantom

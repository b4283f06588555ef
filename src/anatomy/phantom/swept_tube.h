#pragma once
// A tube with an elliptic cross-section swept along a smooth centreline: the shape of a rib
// or a costal cartilage. Points are classified by the nearest centreline sample.
#include <functional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace pneuma::phantom {

using Vec3 = Eigen::Vector3d;

struct TubeSample {
  Vec3 p;          // centreline point
  Vec3 t, n, b;    // tangent, outward normal (thickness direction), binormal (height direction)
  double half_thickness = 3;  // along n, mm
  double half_height = 6;     // along b, mm
  double w = 0;               // arc-length fraction, 0 at the first control point, 1 at the last
  int tube = -1;              // owner
};

// Centripetal Catmull-Rom spline through the points, resampled every `step` mm of arc.
std::vector<Vec3> catmull_rom(const std::vector<Vec3>& control, double step);
double polyline_length(const std::vector<Vec3>& points);

struct TubeShape {
  std::vector<Vec3> centreline;                       // dense, ordered
  std::function<Vec3(const Vec3& p)> outward;         // thickness direction hint at a point
  std::function<double(double w)> half_thickness;     // mm, by arc fraction
  std::function<double(double w)> half_height;        // mm
};

struct TubeHit {
  int tube = -1;
  double radius = 1e30;  // normalised elliptic radius (<= 1 inside)
  double w = 0;
  double clearance = 1e30;  // approximate distance to the nearest tube surface (mm), 0 inside
};

class TubeSet {
 public:
  explicit TubeSet(double cell = 8.0, double reach = 10.0) : cell_(cell), reach_(reach) {}
  int add(const TubeShape& shape);  // returns the tube id
  // The tube containing p with the smallest radius (tube -1 if none); clearance to the nearest.
  // `inflate` (mm) grows every cross-section, e.g. so that a thin tube stays face-connected
  // when rasterised on a coarse grid.
  TubeHit query(const Vec3& p, double inflate = 0) const;
  const std::vector<TubeSample>& samples() const { return samples_; }
  std::vector<const TubeSample*> samples_of(int tube) const;

 private:
  long long key(int i, int j, int k) const;
  double cell_, reach_;
  int next_id_ = 0;
  std::vector<TubeSample> samples_;
  std::unordered_map<long long, std::vector<int>> cells_;
  std::vector<double> step_;  // per tube, the sample spacing
};

}  // namespace pneuma::phantom

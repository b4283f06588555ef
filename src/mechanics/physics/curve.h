#pragma once
// A load or activation curve: piecewise linear through (time, value) points, constant beyond
// its ends. One point is a constant.
#include <string>
#include <utility>
#include <vector>

namespace pneuma::mechanics {

class Curve {
 public:
  Curve() : points_{{0.0, 1.0}} {}
  // points sorted by strictly increasing time; throws pneuma::Error naming `where` otherwise
  Curve(std::vector<std::pair<double, double>> points, const std::string& where);
  static Curve constant(double value) { return Curve({{0.0, value}}, "constant"); }
  static Curve ramp(double t0, double t1, double v0, double v1) { return Curve({{t0, v0}, {t1, v1}}, "ramp"); }
  double operator()(double t) const;
  const std::vector<std::pair<double, double>>& points() const { return points_; }

 private:
  std::vector<std::pair<double, double>> points_;
};

}  // namespace pneuma::mechanics

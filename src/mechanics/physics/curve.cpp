#include "mechanics/physics/curve.h"

#include <cmath>

#include "core/error.h"

namespace pneuma::mechanics {

Curve::Curve(std::vector<std::pair<double, double>> points, const std::string& where) : points_(std::move(points)) {
  if (points_.empty()) throw Error(where + ": a curve needs at least one (time, value) point");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!std::isfinite(points_[i].first) || !std::isfinite(points_[i].second))
      throw Error(where + ": point " + std::to_string(i + 1) + " of the curve is not a finite number");
    if (i > 0 && !(points_[i].first > points_[i - 1].first))
      throw Error(where + ": the curve's times must increase strictly (point " + std::to_string(i + 1) + ")");
  }
}

double Curve::operator()(double t) const {
  if (t <= points_.front().first) return points_.front().second;
  if (t >= points_.back().first) return points_.back().second;
  std::size_t i = 1;
  while (points_[i].first < t) ++i;
  const auto [t0, v0] = points_[i - 1];
  const auto [t1, v1] = points_[i];
  return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
}

}  // namespace pneuma::mechanics

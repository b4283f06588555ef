#include "mechanics/materials/force_length.h"

#include <algorithm>
#include <cmath>

namespace pneuma::mechanics {

double passive_stress(const PassiveFibreParams& p, double l) {
  if (l <= 1) return 0;
  const double d = l - 1;
  return 2 * p.a * p.A * d * std::exp(p.a * d * d);
}

double passive_stress_slope(const PassiveFibreParams& p, double l) {
  if (l <= 1) return 0;
  const double d = l - 1;
  return 2 * p.a * p.A * std::exp(p.a * d * d) * (1 + 2 * p.a * d * d);
}

double passive_stress_integral(const PassiveFibreParams& p, double l) {
  if (l <= 1) return 0;
  const double d = l - 1;
  return p.A * (std::exp(p.a * d * d) - 1);
}

namespace {
constexpr double kLow = 0.6, kWidth = 0.1;
constexpr int kSegments = 6;
int segment(double l) {
  if (!(l >= kLow) || l >= kLow + kSegments * kWidth) return -1;
  return std::min(kSegments - 1, static_cast<int>(std::floor((l - kLow) / kWidth + 1e-12)));
}
}  // namespace

double ForceLength::value(double l) const {
  const int s = segment(l);
  return s < 0 ? 0 : slope[static_cast<std::size_t>(s)] * l + intercept[static_cast<std::size_t>(s)];
}

double ForceLength::slope_at(double l) const {
  const int s = segment(l);
  return s < 0 ? 0 : slope[static_cast<std::size_t>(s)];
}

double ForceLength::integral(double l) const {
  // the integral of the piecewise linear f from 1 to l, segment by segment
  auto piece = [&](int s, double x0, double x1) {
    const double k = slope[static_cast<std::size_t>(s)], c = intercept[static_cast<std::size_t>(s)];
    return 0.5 * k * (x1 * x1 - x0 * x0) + c * (x1 - x0);
  };
  const double lo = std::min(l, 1.0), hi = std::max(l, 1.0);
  double sum = 0;
  for (int s = 0; s < kSegments; ++s) {
    const double a = std::max(lo, kLow + s * kWidth), b = std::min(hi, kLow + (s + 1) * kWidth);
    if (b > a) sum += piece(s, a, b);
  }
  return l >= 1 ? sum : -sum;
}

const ForceLength& force_length(ForceLengthTable table) {
  // eq. 2.9, intercostal muscles
  static const ForceLength intercostal{{0.85, 2.43, 3.32, 3.10, -2.30, -3.20}, {-0.48, -1.59, -2.30, -2.10, 3.30, 4.29}};
  // eq. 2.10, diaphragm
  static const ForceLength diaphragm{{1.80, 2.37, 1.61, 1.42, -0.55, -2.11}, {-0.80, -1.20, -0.59, -0.42, 1.55, 3.27}};
  return table == ForceLengthTable::Intercostal ? intercostal : diaphragm;
}

}  // namespace pneuma::mechanics

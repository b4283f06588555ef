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

namespace {
// The join at breakpoint k (between segments k - 1 and k): f = L1 + (L2 - L1) S over
// |z| < h, z = lambda - k, S the C1 smoothstep 3t^2 - 2t^3 of t = (z + h) / (2h). Written as
// a correction to the segment's own line: (L2 - L1) (S - [z > 0]).
struct Join {
  double at, gap, ds;  // breakpoint, L2 - L1 there, slope2 - slope1
};
Join join_at(const ForceLength& f, int k) {
  const double x = kLow + k * kWidth;
  const auto K = static_cast<std::size_t>(k);
  return {x, (f.slope[K] - f.slope[K - 1]) * x + f.intercept[K] - f.intercept[K - 1], f.slope[K] - f.slope[K - 1]};
}
}  // namespace

double ForceLength::value(double l) const {
  const int s = segment(l);
  if (s < 0) return 0;
  double f = slope[static_cast<std::size_t>(s)] * l + intercept[static_cast<std::size_t>(s)];
  const double h = smoothing / 2;
  for (int k = 1; k < kSegments && h > 0; ++k) {
    const Join j = join_at(*this, k);
    const double z = l - j.at;
    if (std::abs(z) >= h) continue;
    const double t = (z + h) / (2 * h), S = t * t * (3 - 2 * t);
    f += (j.gap + j.ds * z) * (S - (s >= k ? 1.0 : 0.0));  // the base line is segment s's
  }
  return f;
}

double ForceLength::slope_at(double l) const {
  const int s = segment(l);
  if (s < 0) return 0;
  double d = slope[static_cast<std::size_t>(s)];
  const double h = smoothing / 2;
  for (int k = 1; k < kSegments && h > 0; ++k) {
    const Join j = join_at(*this, k);
    const double z = l - j.at;
    if (std::abs(z) >= h) continue;
    const double t = (z + h) / (2 * h), S = t * t * (3 - 2 * t), dS = 6 * t * (1 - t) / (2 * h);
    d += j.ds * (S - (s >= k ? 1.0 : 0.0)) + (j.gap + j.ds * z) * dS;
  }
  return d;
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
  double F = l >= 1 ? sum : -sum;
  // plus each join's correction, integrated from below the join
  const double h = smoothing / 2;
  auto correction = [&](const Join& j, double x) {
    const double z = std::min(x - j.at, h);
    if (z <= -h) return 0.0;
    const double T = (z + h) / (2 * h);
    const double T3 = T * T * T, T4 = T3 * T, T5 = T4 * T;
    const double smooth = 2 * h * (j.gap * (T3 - T4 / 2) + j.ds * h * (-0.8 * T5 + 2 * T4 - T3));
    return smooth - (z > 0 ? j.gap * z + j.ds * z * z / 2 : 0.0);
  };
  if (h > 0)
    for (int k = 1; k < kSegments; ++k) {
      const Join j = join_at(*this, k);
      F += correction(j, l) - correction(j, 1.0);
    }
  return F;
}

const ForceLength& force_length(ForceLengthTable table) {
  // eq. 2.9, intercostal muscles
  static const ForceLength intercostal{{0.85, 2.43, 3.32, 3.10, -2.30, -3.20}, {-0.48, -1.59, -2.30, -2.10, 3.30, 4.29}};
  // eq. 2.10, diaphragm
  static const ForceLength diaphragm{{1.80, 2.37, 1.61, 1.42, -0.55, -2.11}, {-0.80, -1.20, -0.59, -0.42, 1.55, 3.27}};
  return table == ForceLengthTable::Intercostal ? intercostal : diaphragm;
}

}  // namespace pneuma::mechanics

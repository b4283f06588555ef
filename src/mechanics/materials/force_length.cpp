#include "mechanics/materials/force_length.h"

#include <algorithm>
#include <cmath>
#include <optional>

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
constexpr double kHigh = kLow + kSegments * kWidth;  // the table's upper end, 1.2
int segment(double l) {
  if (!(l >= kLow) || l >= kHigh) return -1;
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

namespace {
// The end ramp beyond one of the table's ends: the cubic Hermite from the end's value and
// slope to 0 with zero slope over a width outward (x0 the end, d = +width above 1.2, -width
// below 0.6). f, f' and the integral from x0, in the local t = (lambda - x0) / d.
struct EndRamp {
  double x0, d, f, s;  // end, signed width, value and slope of the table there
  bool covers(double l) const { return d > 0 ? l >= x0 && l < x0 + d : l < x0 && l > x0 + d; }
  double t(double l) const { return (l - x0) / d; }
  double value(double l) const {
    const double u = t(l);
    return f * (2 * u * u * u - 3 * u * u + 1) + d * s * (u * u * u - 2 * u * u + u);
  }
  double slope(double l) const {
    const double u = t(l);
    return (f * (6 * u * u - 6 * u) + d * s * (3 * u * u - 4 * u + 1)) / d;
  }
  double integral_from_end(double l) const {  // int_x0^l, l clamped to the ramp
    const double u = std::clamp(t(l), 0.0, 1.0);
    const double u2 = u * u, u3 = u2 * u, u4 = u3 * u;
    return d * (f * (u4 / 2 - u3 + u) + d * s * (u4 / 4 - 2 * u3 / 3 + u2 / 2));
  }
};
// Over the width where the end's line reaches 0 (f / |slope|), the Hermite cubic is
// f (1 - t)^2 (1 + t): it leaves the end on the table's line and reaches 0 with zero slope,
// at most 4/3 as steep as that line (at t = 1/3).
EndRamp ramp_at(double x, double f, double s) { return {x, -f / s, f, s}; }
EndRamp low_ramp(const ForceLength& f) { return ramp_at(kLow, f.slope[0] * kLow + f.intercept[0], f.slope[0]); }
EndRamp high_ramp(const ForceLength& f) {
  return ramp_at(kHigh, f.slope[kSegments - 1] * kHigh + f.intercept[kSegments - 1], f.slope[kSegments - 1]);
}
// The ramp that covers a stretch outside the table, if any.
std::optional<EndRamp> ramp_covering(const ForceLength& f, double l) {
  if (!f.end_ramps) return std::nullopt;
  for (const EndRamp& r : {low_ramp(f), high_ramp(f)})
    if (r.covers(l)) return r;
  return std::nullopt;
}
}  // namespace

double ForceLength::value(double l) const {
  const int s = segment(l);
  if (s < 0) {
    const auto r = ramp_covering(*this, l);
    return r ? r->value(l) : 0;
  }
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
  if (s < 0) {
    const auto r = ramp_covering(*this, l);
    return r ? r->slope(l) : 0;
  }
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
  if (end_ramps) {  // beyond the table's ends: the ramps, integrated from the end outwards
    if (l < kLow) F += low_ramp(*this).integral_from_end(l);
    if (l > kHigh) F += high_ramp(*this).integral_from_end(l);
  }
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

#include "anatomy/phantom/swept_tube.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace pneuma::phantom {

double polyline_length(const std::vector<Vec3>& pts) {
  double L = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) L += (pts[i] - pts[i - 1]).norm();
  return L;
}

std::vector<Vec3> catmull_rom(const std::vector<Vec3>& c, double step) {
  if (c.size() < 2) return c;
  // Pad with reflected end points so the curve passes through the first and last points.
  std::vector<Vec3> p;
  p.push_back(2 * c[0] - c[1]);
  p.insert(p.end(), c.begin(), c.end());
  p.push_back(2 * c.back() - c[c.size() - 2]);
  std::vector<Vec3> dense;
  for (std::size_t s = 1; s + 2 < p.size(); ++s) {
    const Vec3 &P0 = p[s - 1], &P1 = p[s], &P2 = p[s + 1], &P3 = p[s + 2];
    auto tj = [](double ti, const Vec3& a, const Vec3& b) { return ti + std::sqrt(std::max((b - a).norm(), 1e-9)); };
    const double t0 = 0, t1 = tj(t0, P0, P1), t2 = tj(t1, P1, P2), t3 = tj(t2, P2, P3);
    const int n = std::max(4, static_cast<int>(std::ceil((P2 - P1).norm() / (0.25 * step))));
    for (int q = 0; q < n; ++q) {
      const double t = t1 + (t2 - t1) * q / n;
      const Vec3 A1 = (t1 - t) / (t1 - t0) * P0 + (t - t0) / (t1 - t0) * P1;
      const Vec3 A2 = (t2 - t) / (t2 - t1) * P1 + (t - t1) / (t2 - t1) * P2;
      const Vec3 A3 = (t3 - t) / (t3 - t2) * P2 + (t - t2) / (t3 - t2) * P3;
      const Vec3 B1 = (t2 - t) / (t2 - t0) * A1 + (t - t0) / (t2 - t0) * A2;
      const Vec3 B2 = (t3 - t) / (t3 - t1) * A2 + (t - t1) / (t3 - t1) * A3;
      dense.push_back((t2 - t) / (t2 - t1) * B1 + (t - t1) / (t2 - t1) * B2);
    }
  }
  dense.push_back(c.back());
  // Resample at equal arc length.
  std::vector<Vec3> out{dense.front()};
  double carry = 0;
  for (std::size_t i = 1; i < dense.size(); ++i) {
    Vec3 a = dense[i - 1];
    const Vec3 b = dense[i];
    double seg = (b - a).norm();
    while (carry + seg >= step) {
      const double f = (step - carry) / seg;
      a = a + f * (b - a);
      out.push_back(a);
      seg = (b - a).norm();
      carry = 0;
    }
    carry += seg;
  }
  if ((out.back() - c.back()).norm() > 0.25 * step) out.push_back(c.back());
  else out.back() = c.back();
  return out;
}

long long TubeSet::key(int i, int j, int k) const {
  return (static_cast<long long>(i) + 100000) * 400000000000LL + (static_cast<long long>(j) + 100000) * 200000LL +
         (static_cast<long long>(k) + 100000);
}

int TubeSet::add(const TubeShape& shape) {
  const int id = next_id_++;
  const auto& c = shape.centreline;
  const double total = polyline_length(c);
  double along = 0;
  double max_step = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i > 0) along += (c[i] - c[i - 1]).norm();
    TubeSample s;
    s.p = c[i];
    const Vec3 fwd = c[std::min(i + 1, c.size() - 1)] - c[i == 0 ? 0 : i - 1];
    s.t = fwd.normalized();
    Vec3 n = shape.outward(c[i]);
    n -= n.dot(s.t) * s.t;
    s.n = n.normalized();
    s.b = s.t.cross(s.n).normalized();
    s.w = total > 0 ? along / total : 0;
    s.half_thickness = shape.half_thickness(s.w);
    s.half_height = shape.half_height(s.w);
    s.tube = id;
    if (i > 0) max_step = std::max(max_step, (c[i] - c[i - 1]).norm());
    samples_.push_back(s);
    const double r = std::max(s.half_thickness, s.half_height) + reach_;
    const int sample_index = static_cast<int>(samples_.size() - 1);
    for (int a = static_cast<int>(std::floor((s.p.x() - r) / cell_)); a <= static_cast<int>(std::floor((s.p.x() + r) / cell_)); ++a)
      for (int b = static_cast<int>(std::floor((s.p.y() - r) / cell_)); b <= static_cast<int>(std::floor((s.p.y() + r) / cell_)); ++b)
        for (int k = static_cast<int>(std::floor((s.p.z() - r) / cell_)); k <= static_cast<int>(std::floor((s.p.z() + r) / cell_)); ++k)
          cells_[key(a, b, k)].push_back(sample_index);
  }
  step_.push_back(max_step);
  return id;
}

TubeHit TubeSet::query(const Vec3& p, double inflate) const {
  TubeHit hit;
  const auto it = cells_.find(key(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                                  static_cast<int>(std::floor(p.z() / cell_))));
  if (it == cells_.end()) return hit;
  for (int idx : it->second) {
    const TubeSample& s = samples_[static_cast<std::size_t>(idx)];
    const Vec3 d = p - s.p;
    const double along = d.dot(s.t);
    if (std::abs(along) > 0.5 * step_[static_cast<std::size_t>(s.tube)] + 1e-9) continue;
    const double a = s.half_thickness + inflate, c = s.half_height + inflate;
    const double u = d.dot(s.n) / a, v = d.dot(s.b) / c;
    const double r = std::sqrt(u * u + v * v);
    const double clearance = std::max(0.0, (r - 1) * std::min(a, c));
    hit.clearance = std::min(hit.clearance, clearance);
    if (r <= 1 && r < hit.radius) {
      hit.radius = r;
      hit.tube = s.tube;
      hit.w = s.w;
    }
  }
  return hit;
}

std::vector<const TubeSample*> TubeSet::samples_of(int tube) const {
  std::vector<const TubeSample*> out;
  for (const auto& s : samples_)
    if (s.tube == tube) out.push_back(&s);
  return out;
}

}  // namespace pneuma::phantom

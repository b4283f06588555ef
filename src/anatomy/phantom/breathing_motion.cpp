#include "anatomy/phantom/breathing_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>


#include "anatomy/totalsegmentator_ids.h"
#include "core/distance_transform.h"
#include "core/rigid_fit.h"
#include "core/parallel.h"

namespace pneuma::phantom {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kKept = 8;                // sources kept per blend node
constexpr double kMaxBlendNodes = 4e6;  // the blend grid coarsens beyond this
constexpr double kInverseTolerance = 0.01;  // mm
constexpr double kAbdomenDecay = 180;  // mm: how fast the abdominal descent fades with depth

}  // namespace

BreathingMotion::BreathingMotion(const ThoraxModel& model, const Grid& image) : m_(model) {
  const auto& p = m_.params();
  n_ribs_ = static_cast<int>(m_.ribs().size());
  n_cart_ = static_cast<int>(m_.cartilages().size());
  src_sternum_ = n_ribs_ + n_cart_;
  src_spine_ = src_sternum_ + 1;
  src_abdomen_ = src_spine_ + 1;
  src_border_ = src_abdomen_ + 1;
  n_src_ = src_border_ + 1;
  for (const auto& r : m_.ribs())
    max_angle_deg_.push_back(p.rib_rotation_upper + (p.rib_rotation_lower - p.rib_rotation_upper) * (r.index - 1) / 11.0);
  for (const auto& c : m_.cartilages()) {
    std::vector<std::pair<Vec3, double>> pts;
    for (const auto* smp : m_.tubes().samples_of(c.tube)) pts.emplace_back(smp->p, smp->w);
    cartilage_samples_.push_back(std::move(pts));
  }

  // The blend lives on the image grid (coarser only for very large images), so that next to
  // each moving structure it equals that structure's motion: the field has no cracks.
  double h = image.spacing.maxCoeff();
  const Vec3 extent((image.size[0] - 1) * image.spacing.x(), (image.size[1] - 1) * image.spacing.y(),
                    (image.size[2] - 1) * image.spacing.z());
  auto count = [&](double step) { return (extent / step + Vec3::Ones()).prod(); };
  while (count(h) > kMaxBlendNodes) h *= 1.25;
  blend_.spacing = Vec3(h, h, h);
  blend_.origin = image.origin;
  for (int a = 0; a < 3; ++a) blend_.size[a] = static_cast<int>(std::ceil(extent[a] / h)) + 1;
  const std::size_t nodes = blend_.voxel_count();

  std::vector<int> node_source(nodes, -1);
  parallel_for(blend_.size[2], [&](int k) {
    for (int j = 0; j < blend_.size[1]; ++j)
      for (int i = 0; i < blend_.size[0]; ++i) {
        const Vec3 X = blend_.point(i, j, k);
        node_source[blend_.index(i, j, k)] = source_of(X, m_.label_at(X));
      }
  });
  // The K nearest sources of every node, by exact distance transforms.
  std::vector<float> best_d(nodes * kKept, std::numeric_limits<float>::infinity());
  source_.assign(nodes * kKept, -1);
  auto insert = [&](std::size_t node, int src, float d) {
    float* bd = &best_d[node * kKept];
    int* bs = &source_[node * kKept];
    if (d >= bd[kKept - 1]) return;
    int q = kKept - 1;
    while (q > 0 && bd[q - 1] > d) {
      bd[q] = bd[q - 1];
      bs[q] = bs[q - 1];
      --q;
    }
    bd[q] = d;
    bs[q] = src;
  };
  std::vector<char> mask(nodes);
  for (int src = 0; src < n_src_; ++src) {
    if (src == src_border_) continue;
    bool any = false;
    for (std::size_t v = 0; v < nodes; ++v) any |= (mask[v] = node_source[v] == src) != 0;
    if (!any) continue;
    const Volume<float> d = distance_to(blend_, mask);
    for (std::size_t v = 0; v < nodes; ++v) insert(v, src, d.data[v]);
  }
  // The far field: the volume border pushed out, so that it anchors without clamping the body.
  const Vec3 lo = blend_.origin - Vec3::Constant(40), hi = blend_.origin + extent + Vec3::Constant(40);
  for (int k = 0; k < blend_.size[2]; ++k)
    for (int j = 0; j < blend_.size[1]; ++j)
      for (int i = 0; i < blend_.size[0]; ++i) {
        const Vec3 X = blend_.point(i, j, k);
        insert(blend_.index(i, j, k), src_border_, static_cast<float>(std::min((X - lo).minCoeff(), (hi - X).minCoeff())));
      }
  // Inverse-distance weights (power 3), small ones dropped; cartilage arc fractions cached.
  weight_.assign(nodes * kKept, 0.f);
  aux_.assign(nodes * kKept, 0.f);
  const double eps = 0.1 * h;
  parallel_for(blend_.size[2], [&](int k) {
    for (int j = 0; j < blend_.size[1]; ++j)
      for (int i = 0; i < blend_.size[0]; ++i) {
        const std::size_t node = blend_.index(i, j, k);
        double w[kKept], total = 0;
        for (int q = 0; q < kKept; ++q) {
          const int src = source_[node * kKept + static_cast<std::size_t>(q)];
          w[q] = src < 0 ? 0.0 : 1.0 / std::pow(best_d[node * kKept + static_cast<std::size_t>(q)] + eps, 3);
          total += w[q];
        }
        double kept = 0;
        for (int q = 0; q < kKept; ++q) {
          if (w[q] < 1e-3 * total) w[q] = 0;
          kept += w[q];
        }
        const Vec3 X = blend_.point(i, j, k);
        for (int q = 0; q < kKept; ++q) {
          const std::size_t slot = node * kKept + static_cast<std::size_t>(q);
          weight_[slot] = static_cast<float>(w[q] / kept);
          const int src = source_[slot];
          if (w[q] > 0 && src >= n_ribs_ && src < n_ribs_ + n_cart_) aux_[slot] = static_cast<float>(nearest_w(src - n_ribs_, X));
        }
      }
  });
  blend_field_ = DisplacementField(blend_, Vec3f::Zero());
  set_amplitude(0);
}

double BreathingMotion::nearest_w(int cartilage, const Vec3& X) const {
  double best = 1e30, w = 0;
  for (const auto& [pt, pw] : cartilage_samples_[static_cast<std::size_t>(cartilage)]) {
    const double d = (pt - X).squaredNorm();
    if (d < best) {
      best = d;
      w = pw;
    }
  }
  return w;
}

double BreathingMotion::amplitude(double t) const {
  const double x = std::sin(kPi * t / m_.params().period);
  return x * x;
}

void BreathingMotion::set_amplitude(double s) {
  s_ = s;
  rib_rot_.clear();
  rib_motion_.clear();
  const auto& ribs = m_.ribs();
  for (std::size_t r = 0; r < ribs.size(); ++r) {
    const Rib& rib = ribs[r];
    // Sign: the ventral end must rise in inspiration.
    const Eigen::Matrix3d probe = Eigen::AngleAxisd(0.01, rib.neck_axis).toRotationMatrix();
    const double rise = (rib.head + probe * (rib.ventral_end - rib.head)).z() - rib.ventral_end.z();
    const double sign = rise >= 0 ? 1 : -1;
    const double angle = sign * max_angle_deg_[r] * s * kPi / 180;
    RigidMotion m;
    m.R = Eigen::AngleAxisd(angle, rib.neck_axis).toRotationMatrix();
    m.t = rib.head - m.R * rib.head;
    rib_motion_.push_back(m);
    RibRotation rr;
    rr.side = rib.side;
    rr.index = rib.index;
    rr.angle_deg = max_angle_deg_[r] * s;
    rr.rotation_vector = angle * rib.neck_axis;
    rr.omega_deg = -rr.rotation_vector.x() * 180 / kPi;
    rr.theta_deg = (rib.side > 0 ? -1 : 1) * rr.rotation_vector.y() * 180 / kPi;
    rib_rot_.push_back(rr);
  }
  // Sternum: the rigid motion that best carries the sternal ends of cartilages 1-7.
  std::vector<Vec3> from, to;
  for (int side : {-1, 1})
    for (int k = 1; k <= 7; ++k) {
      const Vec3 a = m_.sternal_attachment(side, k);
      int idx = 0;
      for (std::size_t r = 0; r < ribs.size(); ++r)
        if (ribs[r].side == side && ribs[r].index == k) idx = static_cast<int>(r);
      from.push_back(a);
      to.push_back(a + rib_motion_[static_cast<std::size_t>(idx)].displacement(a));
    }
  const RigidTransform fit = fit_rigid(from, to);
  sternum_.R = fit.R;
  sternum_.t = fit.t;
  // The blend.
  parallel_for(blend_.size[2], [&](int k) {
    for (int j = 0; j < blend_.size[1]; ++j)
      for (int i = 0; i < blend_.size[0]; ++i) {
        const std::size_t node = blend_.index(i, j, k);
        const Vec3 X = blend_.point(i, j, k);
        Vec3 u = Vec3::Zero();
        for (int q = 0; q < kKept; ++q) {
          const std::size_t slot = node * kKept + static_cast<std::size_t>(q);
          if (weight_[slot] <= 0.f) continue;
          u += weight_[slot] * source_displacement(source_[slot], X, aux_[slot]);
        }
        blend_field_.data[node] = u.cast<float>();
      }
  });
}

double BreathingMotion::descent_at(double x, double y) const {
  const auto& p = m_.params();
  const Vec3 apex = m_.right_dome_apex();
  const Rib& r8 = m_.rib(-1, 8);
  const double gain = std::clamp(1 + p.dorsal_descent_gain * (y - apex.y()) / r8.B, 0.3, 1.8);
  // The descent fades to zero towards the chest wall and the spine, where the diaphragm is
  // attached: no tissue is pushed into the bones that hold it.
  const double taper = m_.attachment_taper(x, y);
  return p.diaphragm_descent * gain * taper * s_;
}

Vec3 BreathingMotion::rib_displacement(int r, const Vec3& X) const {
  return rib_motion_[static_cast<std::size_t>(r)].displacement(X);
}

Vec3 BreathingMotion::cartilage_displacement(int c, double w, const Vec3& X) const {
  const Cartilage& cart = m_.cartilages()[static_cast<std::size_t>(c)];
  int rib_idx = 0;
  for (std::size_t r = 0; r < m_.ribs().size(); ++r)
    if (m_.ribs()[r].side == cart.side && m_.ribs()[r].index == cart.index) rib_idx = static_cast<int>(r);
  const Vec3 from_rib = rib_displacement(rib_idx, X);
  if (cart.joins < 0) return from_rib;
  Vec3 at_end;
  if (cart.joins == 0) {
    at_end = sternum_.displacement(X);
  } else {
    int above = 0;
    for (std::size_t q = 0; q < m_.cartilages().size(); ++q)
      if (m_.cartilages()[q].side == cart.side && m_.cartilages()[q].index == cart.joins) above = static_cast<int>(q);
    at_end = cartilage_displacement(above, cart.join_w, X);
  }
  return (1 - w) * from_rib + w * at_end;
}

Vec3 BreathingMotion::abdomen_displacement(const Vec3& X) const {
  const double depth = std::max(0.0, m_.diaphragm_z(X.x(), X.y()) - X.z());
  return Vec3(0, 0, -descent_at(X.x(), X.y()) * std::exp(-depth / kAbdomenDecay));
}

// The abdomen moves exactly by the prescribed descent only away from the diaphragm's
// attachments; near the chest wall and spine it is blended with them, which keeps the field
// smooth there.
bool BreathingMotion::in_free_abdomen(const Vec3& X) const {
  return m_.in_abdomen(X) && m_.attachment_taper(X.x(), X.y()) >= 0.999;
}

int BreathingMotion::source_of(const Vec3& X, std::uint8_t label) const {
  if (ts::is_vertebra(label)) return src_spine_;
  if (ts::is_rib(label) || label == ts::kCostalCartilages) {
    const TubeHit hit = m_.tube_at(X);
    if (hit.tube < 0) return -1;
    const auto [kind, idx] = m_.tube_owner(hit.tube);
    return kind == 0 ? idx : n_ribs_ + idx;
  }
  if (label == ts::kSternum) return src_sternum_;
  if (in_free_abdomen(X)) return src_abdomen_;
  return -1;
}

Vec3 BreathingMotion::source_displacement(int s, const Vec3& X, double cartilage_w) const {
  if (s < n_ribs_) return rib_displacement(s, X);
  if (s < n_ribs_ + n_cart_) return cartilage_displacement(s - n_ribs_, cartilage_w, X);
  if (s == src_sternum_) return sternum_.displacement(X);
  if (s == src_abdomen_) return abdomen_displacement(X);
  return Vec3::Zero();  // spine, border
}

Vec3 BreathingMotion::smooth_displacement(const Vec3& X) const { return sample_trilinear(blend_field_, X); }

Vec3 BreathingMotion::displacement(const Vec3& X) const {
  const std::uint8_t label = m_.label_at(X);
  if (ts::is_vertebra(label)) return Vec3::Zero();
  if (ts::is_rib(label) || label == ts::kCostalCartilages) {
    const TubeHit hit = m_.tube_at(X);
    if (hit.tube >= 0) {
      const auto [kind, idx] = m_.tube_owner(hit.tube);
      return kind == 0 ? rib_displacement(idx, X) : cartilage_displacement(idx, hit.w, X);
    }
  }
  if (label == ts::kSternum) return sternum_.displacement(X);
  if (in_free_abdomen(X)) return abdomen_displacement(X);
  return smooth_displacement(X);
}

Vec3 BreathingMotion::inverse(const Vec3& x) const {
  // Fixed-point iteration on the smooth blend, then on the exact motion; where the tissue is
  // stretched strongly (|grad u| near 1, e.g. above the descending diaphragm) that does not
  // converge, so Newton steps with a finite-difference Jacobian finish the job.
  Vec3 X = x - smooth_displacement(x);
  for (int it = 0; it < 3; ++it) X = x - smooth_displacement(X);
  Vec3 r = X + displacement(X) - x;
  Vec3 best = X;
  double best_r = r.norm();
  for (int it = 0; it < 12 && best_r > kInverseTolerance; ++it) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    const double h = 0.25;
    for (int a = 0; a < 3; ++a) {
      Vec3 e = Vec3::Zero();
      e[a] = h;
      F.col(a) += (displacement(X + e) - displacement(X - e)) / (2 * h);
    }
    const double det = F.determinant();
    const Vec3 step = std::abs(det) > 1e-6 ? Vec3(F.inverse() * r) : r;
    X -= step;
    r = X + displacement(X) - x;
    if (r.norm() < best_r) {
      best_r = r.norm();
      best = X;
    }
  }
  return best;
}

}  // namespace pneuma::phantom
